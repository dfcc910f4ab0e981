// WorldStream end to end: log kinds, referee on frames, tracked mode, windows, determinism.
#include "core/world/world_stream.h"

#include <gtest/gtest.h>

#include <cstring>

#include "tests/support/world_test_util.h"
#include "tests/support/messages.h"
#include "tests/support/temp_dir.h"

namespace skillscope::world {
namespace {

constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;
constexpr std::int64_t kFrameNs = 16'666'667;

SSL_DetectionFrame frame_at(std::uint32_t i) {
  const double t = 2.0 + i / 60.0;
  return testing::make_detection_frame(0, i, t, {{500.0 + 1000.0 * (t - 2.0), 300}},
                                       {{1, -1000, 0, 0.5}}, {{2, 1000, 0, -2.5}});
}

TEST(WorldStream, LegacyLogWithoutGeometryUsesThe2015Field) {
  testing::TempDir dir;
  testing::LogBuilder b;
  for (std::uint32_t i = 0; i < 60; ++i) {
    b.record(kT0 + i * kFrameNs, log::MessageType::kVision2010,
             testing::make_legacy_vision(frame_at(i)));
  }
  auto run = testing::run_world(b.write(dir.file("legacy.log")));
  ASSERT_EQ(run.frames.size(), 60u);
  const WorldFrame& last = run.frames.back();
  EXPECT_FALSE(last.field.from_packet);
  EXPECT_EQ(last.field.defense_shape, FieldGeometry::DefenseShape::kQuarterCircles);
  EXPECT_DOUBLE_EQ(last.field.length, 9.0);
  ASSERT_TRUE(last.ball.has_value());
  EXPECT_NEAR(last.ball->pos.x(), 0.5 + 59 / 60.0, 0.006);
  EXPECT_NEAR(last.ball->vel.x(), 1.0, 0.1);
  ASSERT_EQ(last.robots.size(), 2u);
  EXPECT_EQ(last.robots[0].team, TeamColor::kYellow);
  EXPECT_NEAR(last.robots[1].heading, -2.5, 1e-3);
  EXPECT_TRUE(run.problems.empty());
}

TEST(WorldStream, LegacyGeometryPacketSetsTheField) {
  testing::TempDir dir;
  testing::LogBuilder b;
  b.record(kT0, log::MessageType::kVision2010, testing::make_legacy_geometry(8090, 6050));
  for (std::uint32_t i = 0; i < 10; ++i) {
    b.record(kT0 + (i + 1) * kFrameNs, log::MessageType::kVision2010,
             testing::make_legacy_vision(frame_at(i)));
  }
  auto run = testing::run_world(b.write(dir.file("legacy_geo.log")));
  ASSERT_FALSE(run.frames.empty());
  EXPECT_TRUE(run.frames[0].field.from_packet);
  EXPECT_DOUBLE_EQ(run.frames[0].field.length, 8.09);
  EXPECT_EQ(run.frames[0].field.origin, FieldGeometry::Origin::kLegacyPacket);
}

TEST(WorldStream, CurrentLogWithoutGeometryUsesDivisionAUnlessTold) {
  testing::TempDir dir;
  testing::LogBuilder b;
  for (std::uint32_t i = 0; i < 5; ++i) {
    b.record(kT0 + i * kFrameNs, log::MessageType::kVision2014, testing::make_vision(frame_at(i)));
  }
  const auto path = b.write(dir.file("nogeo.log"));
  EXPECT_DOUBLE_EQ(testing::run_world(path).frames.back().field.length, 12.0);
  WorldOptions o;
  o.default_field = FieldGeometry::division_b();
  EXPECT_DOUBLE_EQ(testing::run_world(path, o).frames.back().field.length, 9.0);
}

TEST(WorldStream, RefereeChangesReachTheNextFrameAndEventsAppearOnce) {
  testing::TempDir dir;
  testing::LogBuilder b;
  auto ref = [](std::uint32_t counter, Referee::Command c) {
    Referee r = testing::make_referee(1, Referee::NORMAL_FIRST_HALF, c, counter, "Y", "B", 0, 1);
    if (c == Referee::STOP) {
      auto* e = r.add_game_events();
      e->set_type(GameEvent::BALL_LEFT_FIELD_TOUCH_LINE);
      e->mutable_ball_left_field_touch_line()->set_by_team(BLUE);
    }
    return r;
  };
  for (std::uint32_t i = 0; i < 60; ++i) {
    const std::int64_t ts = kT0 + i * kFrameNs;
    b.record(ts, log::MessageType::kVision2014, testing::make_vision(frame_at(i)));
    // The referee repeats its state every 5 frames; the command changes at frames 10 and 30.
    if (i % 5 == 0) {
      const bool stopped = i >= 30;
      const bool started = i >= 10;
      const Referee r = stopped   ? ref(3, Referee::STOP)
                        : started ? ref(2, Referee::FORCE_START)
                                  : ref(1, Referee::HALT);
      b.record(ts + 1000, log::MessageType::kRefbox2013, r);
    }
  }
  auto run = testing::run_world(b.write(dir.file("ref.log")));
  ASSERT_EQ(run.frames.size(), 60u);
  int events = 0;
  for (const auto& f : run.frames) {
    // A message that arrives after packet i (the last of frame i) belongs to frame i + 1.
    const std::uint64_t i = f.index;
    EXPECT_EQ(f.referee.known, i >= 1) << i;
    if (i >= 1 && i < 11) {
      EXPECT_EQ(f.referee.command, Command::kHalt) << i;
    }
    if (i >= 11 && i < 30) {
      EXPECT_EQ(f.referee.command, Command::kForceStart) << i;
      EXPECT_TRUE(f.referee.running);
    }
    if (i >= 31) {
      EXPECT_EQ(f.referee.command, Command::kStop) << i;
      EXPECT_FALSE(f.referee.running);
    }
    for (const auto& e : f.referee.new_events) {
      ++events;
      EXPECT_EQ(e.type, game_event::kBallLeftFieldTouchLine);
      EXPECT_EQ(e.by_team, 2);
      EXPECT_EQ(i, 31u);
    }
    if (f.referee.known) {
      EXPECT_EQ(f.referee.blue.score, 1u);
    }
  }
  EXPECT_EQ(events, 1);
}

TrackerWrapperPacket tracked(const std::string& uuid, const std::string& name, std::uint32_t n,
                             double x) {
  TrackerWrapperPacket t = testing::make_tracker(uuid, name, n, 10.0 + n / 100.0);
  auto* b = t.mutable_tracked_frame()->add_balls();
  b->mutable_pos()->set_x(static_cast<float>(x));
  b->mutable_pos()->set_y(0.5f);
  b->mutable_pos()->set_z(0.0f);
  auto* v = b->mutable_vel();
  v->set_x(1.0f);
  v->set_y(0.0f);
  v->set_z(0.0f);
  auto* r = t.mutable_tracked_frame()->add_robots();
  r->mutable_robot_id()->set_id(3);
  r->mutable_robot_id()->set_team(BLUE);
  r->mutable_pos()->set_x(static_cast<float>(-x));
  r->mutable_pos()->set_y(0.0f);
  r->set_orientation(1.0f);
  return t;
}

std::string two_tracker_log(const testing::TempDir& dir) {
  testing::LogBuilder b;
  for (std::uint32_t i = 0; i < 20; ++i) {
    const std::int64_t ts = kT0 + i * 10'000'000;
    b.record(ts, log::MessageType::kVision2014, testing::make_vision(frame_at(i)));
    b.record(ts + 1, log::MessageType::kVisionTracker2020,
             tracked("uuid-a", "TIGERs AutoRef", i, 1.0));
    b.record(ts + 2, log::MessageType::kVisionTracker2020, tracked("uuid-b", "ER-Force", i, 2.0));
  }
  return b.write(dir.file("tracked.log"));
}

TEST(WorldStream, TrackedModeFollowsTheFirstTrackerByDefault) {
  testing::TempDir dir;
  WorldOptions o;
  ASSERT_TRUE(parse_world_source("tracked", o).ok());
  auto run = testing::run_world(two_tracker_log(dir), o);
  ASSERT_EQ(run.frames.size(), 20u);
  EXPECT_EQ(run.stats.tracker_frames_skipped, 20u);
  ASSERT_TRUE(run.frames[0].ball.has_value());
  EXPECT_NEAR(run.frames[0].ball->pos.x(), 1.0, 1e-6);
  EXPECT_NEAR(run.frames[0].ball->vel.x(), 1.0, 1e-6);
  EXPECT_NEAR(run.frames[5].t_capture, 10.05, 1e-9);
  ASSERT_EQ(run.frames[0].robots.size(), 1u);
  EXPECT_EQ(run.frames[0].robots[0].team, TeamColor::kBlue);
  ASSERT_EQ(run.problems.size(), 1u);  // the other tracker, named once
  EXPECT_NE(run.problems[0].message.find("ER-Force"), std::string::npos);
}

TEST(WorldStream, TrackedModeSelectsBySourceNameOrUuid) {
  testing::TempDir dir;
  const auto path = two_tracker_log(dir);
  for (const char* spec : {"tracked:ER-Force", "tracked:uuid-b"}) {
    WorldOptions o;
    ASSERT_TRUE(parse_world_source(spec, o).ok());
    auto run = testing::run_world(path, o);
    ASSERT_EQ(run.frames.size(), 20u) << spec;
    EXPECT_NEAR(run.frames[3].ball->pos.x(), 2.0, 1e-6) << spec;
  }
  WorldOptions o;
  ASSERT_TRUE(parse_world_source("tracked:nobody", o).ok());
  auto run = testing::run_world(path, o);
  EXPECT_TRUE(run.frames.empty());
  ASSERT_FALSE(run.problems.empty());
  EXPECT_EQ(run.problems.back().severity, Severity::kError);
  EXPECT_NE(run.problems.back().message.find("nobody"), std::string::npos);
}

TEST(WorldStream, ParseWorldSourceRejectsUnknownModes) {
  WorldOptions o;
  EXPECT_FALSE(parse_world_source("kalman", o).ok());
  EXPECT_FALSE(parse_world_source("trackedX", o).ok());
  ASSERT_TRUE(parse_world_source("fused", o).ok());
  EXPECT_EQ(o.source, WorldSource::kFused);
}

TEST(WorldStream, DamagedRecordIsReportedAndTheStreamGoesOn) {
  testing::TempDir dir;
  testing::LogBuilder b;
  for (std::uint32_t i = 0; i < 30; ++i) {
    b.record(kT0 + i * kFrameNs, log::MessageType::kVision2014, testing::make_vision(frame_at(i)));
    if (i == 10) b.record(kT0 + i * kFrameNs + 1, 4, std::string("\xff\xff\xff garbage", 11));
  }
  b.record_header(kT0 + 31 * kFrameNs, 4, 5000);  // truncated at the end
  auto run = testing::run_world(b.write(dir.file("damaged.log")));
  EXPECT_EQ(run.frames.size(), 30u);
  EXPECT_EQ(run.stats.decode_errors, 1u);
  ASSERT_GE(run.problems.size(), 2u);
  EXPECT_TRUE(run.problems[0].offset.has_value());
  EXPECT_NE(run.problems[0].source.find("damaged.log"), std::string::npos);
}

TEST(WorldStream, OpenFailsOnAMissingFile) {
  auto s = WorldStream::open("/nonexistent/x.log", {});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().to_string().find("/nonexistent/x.log"), std::string::npos);
}

TEST(WorldStream, TimeWindowLimitsTheFrames) {
  testing::TempDir dir;
  testing::LogBuilder b;
  for (std::uint32_t i = 0; i < 120; ++i) {
    b.record(kT0 + i * kFrameNs, log::MessageType::kVision2014, testing::make_vision(frame_at(i)));
  }
  WorldOptions o;
  o.from_s = 0.5;
  o.to_s = 1.0;
  auto run = testing::run_world(b.write(dir.file("window.log")), o);
  ASSERT_FALSE(run.frames.empty());
  EXPECT_GE((run.frames.front().time - Timestamp::from_ns(kT0)).to_seconds(), 0.5);
  EXPECT_LE((run.frames.back().time - Timestamp::from_ns(kT0)).to_seconds(), 1.0);
  EXPECT_NEAR(static_cast<double>(run.frames.size()), 30.0, 1.0);
  EXPECT_GT(run.frames.front().index, 20u);  // indices count from the start of the log
}

// Every number of every frame, bit for bit.
std::string fingerprint(const std::vector<WorldFrame>& frames) {
  std::string out;
  auto put = [&](double v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); };
  for (const auto& f : frames) {
    put(f.t_capture);
    put(static_cast<double>(f.time.ns()));
    if (f.ball) {
      put(f.ball->pos.x());
      put(f.ball->pos.y());
      put(f.ball->vel.x());
      put(f.ball->vel.y());
    }
    for (const auto& r : f.robots) {
      put(r.id);
      put(r.pos.x());
      put(r.pos.y());
      put(r.heading);
      put(r.vel.x());
      put(r.omega);
    }
  }
  return out;
}

TEST(WorldStream, TwoRunsGiveBitIdenticalFrames) {
  testing::TempDir dir;
  testing::LogBuilder b;
  testing::VisionSimOptions o;
  o.seed = 5;
  o.duration = 3.0;
  o.false_ball_probability = 0.2;
  o.ball_drop_probability = 0.05;
  o.camera_phase_s = 0.003;
  testing::add_vision(b, testing::match_like_scene(), o);
  const auto path = b.write(dir.file("det.log"));
  const auto a = testing::run_world(path), c = testing::run_world(path);
  ASSERT_GT(a.frames.size(), 100u);
  EXPECT_EQ(fingerprint(a.frames), fingerprint(c.frames));
}

}  // namespace
}  // namespace skillscope::world
