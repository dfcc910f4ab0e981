#include "analyzers/replay/clip_export.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/analyzers/replay/replay_test_support.h"
#include "tests/support/temp_dir.h"

namespace skillscope::replay {
namespace {

TEST(ClipExport, PathsNumberEachClipBeforeTheExtensions) {
  EXPECT_EQ(clip_paths("/a.b/clips.log.gz", 1), (std::vector<std::string>{"/a.b/clips.log.gz"}));
  EXPECT_EQ(clip_paths("/a.b/clips.log.gz", 2),
            (std::vector<std::string>{"/a.b/clips_01.log.gz", "/a.b/clips_02.log.gz"}));
  EXPECT_EQ(clip_paths("out", 2), (std::vector<std::string>{"out_01", "out_02"}));
}

TEST(ClipExport, EachClipIsALogOfItsOwnSpanStartingWithItsContext) {
  testing::TempDir dir;
  const auto clips = make_clips({{10, 12}, {30, 30}}, 3, 1, 60);
  auto r = export_clips(testing::sample_log(), clips, dir.file("clip.log.gz"));
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  ASSERT_EQ(r->size(), 2u);
  const auto paths = clip_paths(dir.file("clip.log.gz"), 2);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT((*r)[i].records_written, 0u);
    EXPECT_GT((*r)[i].context_records, 0u);
    Timestamp origin;
    const auto frames = testing::linear_pass(paths[i], &origin);
    ASSERT_FALSE(frames.empty());
    const double span = (frames.back().time - frames.front().time).to_seconds();
    EXPECT_LE(span, clips[i].t1 - clips[i].t0 + 0.05);
    EXPECT_GE(span, clips[i].t1 - clips[i].t0 - 0.1);
  }
}

TEST(ClipExport, NoClipsOrAMissingLogIsAnError) {
  testing::TempDir dir;
  EXPECT_FALSE(export_clips(testing::sample_log(), {}, dir.file("c.log")).ok());
  auto r = export_clips(dir.file("missing.log"), make_clips({{1, 1}}, 1, 1, 10), dir.file("c.log"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("clip 1"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.file("c.log")));
}

}  // namespace
}  // namespace skillscope::replay
