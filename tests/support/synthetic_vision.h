// Noisy camera packets of known trajectories (ball, robots) for tests and benchmarks.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include "core/world/world_frame.h"
#include "ssl_vision_wrapper.pb.h"

namespace skillscope::testing {

// Portable seeded draws: std::mt19937_64 with our own bits-to-double map and Box-Muller.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}
  double uniform();  // [0, 1) from the top 53 bits
  double gaussian();

 private:
  std::mt19937_64 gen_;
};

struct BallTruth {
  Eigen::Vector2d pos = Eigen::Vector2d::Zero(), vel = Eigen::Vector2d::Zero();
  bool visible = true;
};
struct RobotTruth {
  world::TeamColor team = world::TeamColor::kYellow;
  std::uint32_t id = 0;
  Eigen::Vector2d pos = Eigen::Vector2d::Zero(), vel = Eigen::Vector2d::Zero();
  double heading = 0, omega = 0;  // heading wrapped to (-pi, pi]
  bool visible = true;
};

struct SyntheticScene {
  std::function<std::optional<BallTruth>(double t)> ball;  // empty or nullopt: no ball
  std::vector<std::function<RobotTruth(double t)>> robots;
  std::vector<Eigen::Vector2d> static_false_balls;  // always detected (reflections)...
  double static_false_from = 0;                     // ... from this capture time on
};

// A ball kicked at t0 from p0 with velocity v0 that slides at acc_slide until its speed is
// k_switch |v0|, then rolls at acc_roll to rest (the two-phase model); at rest before t0.
struct TwoPhaseKick {
  double t0 = 0;
  Eigen::Vector2d p0 = Eigen::Vector2d::Zero(), v0 = Eigen::Vector2d::Zero();
  double acc_slide = 3.0, acc_roll = 0.3, k_switch = 0.64;  // magnitudes, m/s^2
  BallTruth at(double t) const;
  // Time after t0 at which the rolling phase starts.
  double switch_time() const;
};

// A robot driving a circle of `radius` about `center` at `angular_speed` (rad/s), facing
// its direction of travel plus `heading_offset`.
RobotTruth circle_robot(world::TeamColor team, std::uint32_t id, const Eigen::Vector2d& center,
                        double radius, double angular_speed, double phase, double heading_offset,
                        double t);

struct VisionSimOptions {
  std::uint64_t seed = 1;
  double rate_hz = 60;
  double t_start = 1.0, duration = 5.0;  // capture clock, s
  std::int64_t receive_t0_ns = 1'700'000'000'000'000'000;
  double receive_clock_ratio = 1.0;  // receive seconds per capture second
  double field_length = 9.0, field_width = 6.0, boundary = 0.3;
  double overlap = 0.4;               // quadrant cameras overlap this much, m
  double camera_phase_s = 0.0;        // camera k captures k * phase later
  bool shared_frame_number = false;   // all cameras count together (grSim)
  double noise_sigma = 0.003;         // m
  double camera_bias = 0;             // camera k is off by this much (calibration), m
  double heading_sigma = 0.01;        // rad
  double ball_drop_probability = 0;   // per camera packet
  double false_ball_probability = 0;  // per packet: one random ball candidate
  bool geometry_first = true;         // one geometry packet before the vision
};

// Calls sink(receive_ns, packet) for every packet in receive order (capture order, cameras
// in id order); packets are built one at a time, so a long log needs no memory.
void generate_vision(const SyntheticScene& scene, const VisionSimOptions& options,
                     const std::function<void(std::int64_t, const SSL_WrapperPacket&)>& sink);

// A match-like scene for long runs: 12 robots on circles, the ball kicked every few seconds.
SyntheticScene match_like_scene();

}  // namespace skillscope::testing
