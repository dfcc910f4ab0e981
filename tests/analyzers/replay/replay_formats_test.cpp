// The replay reads every log the CLI reads: 2010-era vision and tracker packets too.
#include <gtest/gtest.h>

#include "analyzers/replay/replay_session.h"
#include "tests/analyzers/replay/replay_test_support.h"
#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/temp_dir.h"

namespace skillscope::replay {
namespace {

constexpr std::int64_t kT0 = 1'600'000'000'000'000'000;

std::unique_ptr<ReplaySession> run(const std::string& path, ReplayOptions o) {
  auto s = ReplaySession::open(path, std::move(o));
  EXPECT_TRUE(s.ok());
  if (!s) return nullptr;
  (*s)->start();
  (*s)->wait();
  return std::move(s.value());
}

TEST(ReplayFormats, LegacyVisionLogsReplayOnThe2015Field) {
  testing::TempDir dir;
  testing::LogBuilder b;
  b.record(kT0, log::MessageType::kVision2010, testing::make_legacy_geometry(9000, 6000));
  for (std::uint32_t i = 0; i < 30; ++i) {
    const double t = 0.0166 * i;
    auto f =
        testing::make_detection_frame(0, i, t, {{100.0 + 10 * i, 50.0}}, {{3, -500.0, 200.0, 0.3}});
    b.record(kT0 + static_cast<std::int64_t>(t * 1e9) + 1'000'000, log::MessageType::kVision2010,
             testing::make_legacy_vision(f));
  }
  auto s = run(b.write_gzip(dir.file("old.log.gz")), testing::default_options());
  ASSERT_TRUE(s);
  ASSERT_GT(s->frame_count(), 20u);
  world::WorldFrame f;
  ASSERT_TRUE(s->frame(s->frame_count() - 1, f));
  ASSERT_TRUE(f.ball);
  ASSERT_EQ(f.robots.size(), 1u);
  EXPECT_NEAR(f.robots[0].pos.x(), -0.5, 0.02);
  EXPECT_EQ(f.field.origin, world::FieldGeometry::Origin::kLegacyPacket);
}

TEST(ReplayFormats, TrackerPacketsReplayWhenTheTrackedWorldIsChosen) {
  testing::TempDir dir;
  testing::LogBuilder b;
  for (std::uint32_t i = 0; i < 25; ++i) {
    auto t = testing::make_tracker("u1", "autoref", i, 1.0 + i * 0.01);
    auto* r = t.mutable_tracked_frame()->add_robots();
    r->mutable_robot_id()->set_id(4);
    r->mutable_robot_id()->set_team(YELLOW);
    r->mutable_pos()->set_x(1.25f);
    r->mutable_pos()->set_y(-0.5f);
    r->set_orientation(0.5f);
    b.record(kT0 + i * 10'000'000, log::MessageType::kVisionTracker2020, t);
  }
  ReplayOptions o = testing::default_options();
  ASSERT_TRUE(world::parse_world_source("tracked", o.world));
  auto s = run(b.write(dir.file("tracked.log")), o);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->frame_count(), 25u);
  world::WorldFrame f;
  ASSERT_TRUE(s->frame(10, f));
  ASSERT_EQ(f.robots.size(), 1u);
  EXPECT_FLOAT_EQ(static_cast<float>(f.robots[0].pos.x()), 1.25f);
  EXPECT_NEAR(s->t_rel(10), 0.1, 1e-9);
}

}  // namespace
}  // namespace skillscope::replay
