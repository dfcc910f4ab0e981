#include "analyzers/replay/playlist.h"

#include <gtest/gtest.h>

namespace skillscope::replay {
namespace {

TEST(Playlist, ClipsRunFromLeadInBeforeToLeadOutAfterAndStayInsideTheLog) {
  auto clips = make_clips({{1.0, 1.0}, {10.0, 12.0}, {29.5, 29.5}}, 3.0, 1.0, 30.0);
  ASSERT_EQ(clips.size(), 3u);
  EXPECT_DOUBLE_EQ(clips[0].t0, 0.0);
  EXPECT_DOUBLE_EQ(clips[0].t1, 2.0);
  EXPECT_DOUBLE_EQ(clips[1].t0, 7.0);
  EXPECT_DOUBLE_EQ(clips[1].t1, 13.0);
  EXPECT_DOUBLE_EQ(clips[2].t1, 30.0);
  EXPECT_DOUBLE_EQ(clips[2].event_t, 29.5);
}

TEST(Playlist, AdvancingThroughEachClipsEndJumpsToTheNextStartThenFinishes) {
  PlaylistCursor c(make_clips({{10, 10}, {20, 20}, {5, 5}}, 3, 1, 60));
  EXPECT_EQ(c.start(), 7.0);
  EXPECT_FALSE(c.advance(9).seek);
  auto s = c.advance(11.0);
  EXPECT_EQ(s.seek, 17.0);
  EXPECT_FALSE(s.finished);
  s = c.advance(21.0);
  EXPECT_EQ(s.seek, 2.0);  // the given order, not time order
  s = c.advance(6.0);
  EXPECT_FALSE(s.seek);
  EXPECT_TRUE(s.finished);
  EXPECT_FALSE(c.current());
}

TEST(Playlist, NextAndPreviousStepBetweenClipsAndStopAtTheEnds) {
  PlaylistCursor c(make_clips({{10, 10}, {20, 20}}, 3, 1, 60));
  EXPECT_EQ(c.next(), 7.0);
  EXPECT_EQ(c.next(), 17.0);
  EXPECT_FALSE(c.next());
  EXPECT_EQ(c.previous(), 7.0);
  EXPECT_EQ(c.previous(), 7.0);
}

TEST(Playlist, AnEmptyPlaylistHasNothingToPlay) {
  PlaylistCursor c({});
  EXPECT_FALSE(c.start());
  EXPECT_FALSE(c.next());
  EXPECT_FALSE(c.previous());
  EXPECT_TRUE(c.advance(1).finished);
}

}  // namespace
}  // namespace skillscope::replay
