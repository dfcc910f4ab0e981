// The recorder: a simulated episode as an SSL log (cameras, geometry, referee) and its
// ground-truth JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/log/log_format.h"
#include "core/log/log_reader.h"
#include "core/sim/kick_policy.h"
#include "core/sim/sim_recorder.h"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "tests/support/temp_dir.h"

namespace skillscope::sim {
namespace {

struct Recorded {
  EpisodeResult result;
  std::string log, truth;
};

Recorded record_episode(const std::string& dir, const EpisodeSpec& spec) {
  const ExperimentParams p;
  KickPolicy rho(p.sim);
  Recorded r;
  r.log = dir + "/" + episode_log_name(spec, rho.name());
  SimRecorder rec(r.log);
  r.result = run_episode(spec, rho, p, &rec);
  EXPECT_TRUE(rec.status().ok()) << rec.status().error().to_string();
  r.truth = rec.truth_path();
  return r;
}

struct LogStats {
  std::map<std::uint32_t, std::vector<double>> captures;  // per camera
  std::map<std::uint32_t, std::uint32_t> last_frame;
  int geometry = 0, referee = 0, stop_commands = 0, frames = 0;
  bool ordered = true, frame_numbers_ok = true;
  double first_ts = 0, last_ts = 0;
  std::vector<double> ball_x;  // ball detections near the start (mm), for the noise
  double rho_truth_x_mm = 0;
};

LogStats read_log(const std::string& path) {
  LogStats s;
  auto reader = log::LogReader::open(path);
  EXPECT_TRUE(reader.ok());
  std::int64_t prev = 0;
  while (auto rec = reader->next()) {
    s.ordered = s.ordered && rec->timestamp.ns() >= prev;
    prev = rec->timestamp.ns();
    if (s.first_ts == 0) s.first_ts = rec->timestamp.to_seconds();
    s.last_ts = rec->timestamp.to_seconds();
    if (rec->type == static_cast<int>(log::MessageType::kVision2014)) {
      SSL_WrapperPacket w;
      EXPECT_TRUE(w.ParseFromArray(rec->payload.data(), static_cast<int>(rec->payload.size())));
      if (w.has_geometry()) ++s.geometry;
      if (w.has_detection()) {
        const auto& d = w.detection();
        ++s.frames;
        const bool seen = s.captures.count(d.camera_id()) > 0;
        if (seen && d.frame_number() != s.last_frame[d.camera_id()] + 1) {
          s.frame_numbers_ok = false;
        }
        s.last_frame[d.camera_id()] = d.frame_number();
        s.captures[d.camera_id()].push_back(d.t_capture());
        if (d.t_capture() - s.first_ts < 0.1) {
          for (const auto& b : d.balls()) s.ball_x.push_back(b.x());
        }
      }
    } else if (rec->type == static_cast<int>(log::MessageType::kRefbox2013)) {
      Referee r;
      EXPECT_TRUE(r.ParseFromArray(rec->payload.data(), static_cast<int>(rec->payload.size())));
      ++s.referee;
      if (r.command() == Referee::STOP) ++s.stop_commands;
    }
  }
  EXPECT_FALSE(reader->problem().has_value());
  return s;
}

TEST(SimRecorder, WritesFourCamerasAtTheirOwnRatesWithGeometryAndReferee) {
  testing::TempDir dir;
  const Recorded r =
      record_episode(dir.path(), {Experiment::kExp1, TakerMode::kClearBall, 0.26, 1, 2});
  const LogStats s = read_log(r.log);
  EXPECT_TRUE(s.ordered);
  EXPECT_TRUE(s.frame_numbers_ok);
  ASSERT_EQ(s.captures.size(), 4u);
  const RecorderParams defaults;
  for (const auto& [cam, t] : s.captures) {
    ASSERT_GT(t.size(), 10u);
    const double rate = static_cast<double>(t.size() - 1) / (t.back() - t.front());
    EXPECT_NEAR(rate, defaults.cameras.rates[cam], 0.5) << "camera " << cam;
  }
  EXPECT_GE(s.geometry, 1);
  EXPECT_EQ(s.geometry, 1 + static_cast<int>(r.result.duration / defaults.geometry_period));
  EXPECT_NEAR(s.referee, r.result.duration * 10, 3);
  EXPECT_EQ(s.stop_commands, 1);
}

TEST(SimRecorder, BallDetectionsAreNoisyAroundTheTruth) {
  testing::TempDir dir;
  const Recorded r =
      record_episode(dir.path(), {Experiment::kExp2, TakerMode::kClearBall, 0.69, 1, 0});
  const LogStats s = read_log(r.log);
  ASSERT_GT(s.ball_x.size(), 8u);
  double mean = 0;
  for (double x : s.ball_x) mean += x;
  mean /= static_cast<double>(s.ball_x.size());
  double var = 0;
  for (double x : s.ball_x) var += (x - mean) * (x - mean);
  const double sigma = std::sqrt(var / static_cast<double>(s.ball_x.size() - 1));
  EXPECT_GT(sigma, 1.0);  // mm: not noise-free
  EXPECT_LT(sigma, 8.0);  // about 3 mm (the ball barely moves in the first 0.1 s)
  EXPECT_NEAR(mean, -1000.0, 15.0);
}

TEST(SimRecorder, GroundTruthNamesTheOutcomeKicksAndActions) {
  testing::TempDir dir;
  const Recorded r =
      record_episode(dir.path(), {Experiment::kExp1, TakerMode::kDriveToBall, -2.5, 1, 0});
  std::ifstream in(r.truth);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["outcome"], outcome_name(r.result.outcome));
  EXPECT_EQ(j["experiment"], "exp1");
  EXPECT_EQ(j["episode"], 0);
  ASSERT_FALSE(j["kicks"].empty());
  EXPECT_EQ(j["kicks"][0]["role"], "rho");
  if (r.result.outcome == Outcome::kSuccess) {
    EXPECT_EQ(j["reception"]["receiver"]["id"], 1);
  }
  ASSERT_FALSE(j["actions"].empty());
  bool rho_labelled = false;
  for (const auto& a : j["actions"]) {
    rho_labelled = rho_labelled || (a["role"] == "rho" && a["skill"] == "kick");
  }
  EXPECT_TRUE(rho_labelled);
}

TEST(SimRecorder, SameEpisodeGivesTheSameLogBytes) {
  testing::TempDir a, b;
  const EpisodeSpec spec{Experiment::kExp1, TakerMode::kDriveToBall, 0.36, 9, 1};
  const Recorded ra = record_episode(a.path(), spec), rb = record_episode(b.path(), spec);
  std::ifstream fa(ra.log, std::ios::binary), fb(rb.log, std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(fa)), {});
  const std::string sb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_GT(sa.size(), 1000u);
  EXPECT_EQ(sa, sb);
}

TEST(SimRecorder, RecordsAnyWorldRunOutsideEpisodes) {
  testing::TempDir dir;
  SimWorld w;
  w.add_robot(kRho, {0, 0}, 0);
  w.place_ball({1.0, 0.0}, {-1.0, 0.2});
  SimRecorder rec(dir.file("free.log"));
  ASSERT_TRUE(rec.begin(w, 5, 0).ok());
  for (int i = 0; i < 200; ++i) {
    w.step();
    ASSERT_TRUE(rec.step(w, w.take_events()).ok());
  }
  ASSERT_TRUE(rec.finish(w, nullptr).ok());
  const LogStats s = read_log(rec.log_path());
  EXPECT_TRUE(s.ordered);
  EXPECT_EQ(s.captures.size(), 4u);
  EXPECT_EQ(s.referee, 0);  // no referee state was set: none is invented
  std::ifstream in(rec.truth_path());
  const auto j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["outcome"].is_null());
  EXPECT_NEAR(j["duration_s"].get<double>(), 1.0, 1e-9);
}

}  // namespace
}  // namespace skillscope::sim
