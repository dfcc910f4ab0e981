// Writes a simulator run as an SSL log (vision type 4 from four virtual cameras, referee
// type 3) plus a ground-truth JSON beside it: who touched, kicked and received the ball
// and when, steals, the outcome, and what each robot's actor was doing at every step.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/common/time.h"
#include "core/sim/episode_runner.h"
#include "core/sim/vision_cameras.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

struct RecorderParams {
  // Defaults: config::RecorderConfig (proto/skillscope_sim.proto), their single source.
  static const config::RecorderConfig& proto_defaults() {
    return config::RecorderConfig::default_instance();
  }
  CameraParams cameras;
  // s between geometry packets (and one at the start)
  double geometry_period = proto_defaults().geometry_period();
  // s: 10 Hz, plus one at once on every change
  double referee_period = proto_defaults().referee_period();
  // Receiver clock of run time 0 (2026-01-01T00:00:00Z); every episode starts here.
  Timestamp start = Timestamp::from_seconds(proto_defaults().start_unix_s());
  bool gzip = false;
  // Off for runs that write their own ground truth (matches).
  bool write_ground_truth = true;
};

// Records one run. As an EpisodeObserver it records a whole episode; for any other
// SimWorld run call begin(), step() after every physics step, and finish().
class SimRecorder : public EpisodeObserver {
 public:
  // `log_path` gets the log; the ground truth goes to log_path with ".json" appended.
  SimRecorder(std::string log_path, const RecorderParams& p = {});
  ~SimRecorder() override;

  Status begin(const SimWorld& world, std::uint64_t seed, std::uint64_t episode);
  Status step(const SimWorld& world, const std::vector<BallEvent>& events);
  // What the actors commanded this control step (labels feed "actions" in the JSON).
  void commands(const SimWorld& world, const std::vector<std::pair<RobotId, RobotCommand>>& c);
  // Writes the last records and the ground truth; `result` may be null outside episodes.
  Status finish(const SimWorld& world, const EpisodeResult* result);

  // The first error met while recording, if any (observer hooks cannot return one).
  const Status& status() const { return status_; }
  const std::string& log_path() const { return log_path_; }
  std::string truth_path() const { return log_path_ + ".json"; }

  void on_start(const SimWorld& w, const EpisodeSpec& spec) override;
  void on_control(const SimWorld& w,
                  const std::vector<std::pair<RobotId, RobotCommand>>& c) override {
    commands(w, c);
  }
  void on_step(const SimWorld& w, const std::vector<BallEvent>& events) override;
  void on_end(const SimWorld& w, const EpisodeResult& r) override;

 private:
  struct State;
  std::string log_path_;
  RecorderParams p_;
  std::unique_ptr<State> s_;
  Status status_;
};

// Log file name for one episode of a cell, e.g. "exp1_drive_to_ball_dT260_kick_ep007.log".
std::string episode_log_name(const EpisodeSpec& spec, std::string_view policy);

}  // namespace skillscope::sim
