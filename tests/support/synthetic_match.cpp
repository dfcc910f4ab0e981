#include "tests/support/synthetic_match.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/common/angles.h"
#include "core/log/log_format.h"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "tests/support/messages.h"

namespace skillscope::testing {
namespace {

constexpr double kLength = 12.0, kWidth = 9.0, kOverlap = 0.3;

class Noise {
 public:
  explicit Noise(std::uint64_t seed) : rng_(seed) {}
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  double gauss() {  // Box-Muller on our own uniform draws (portable across libraries)
    const double u1 = std::max(uniform(), 1e-300), u2 = uniform();
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
  }

 private:
  std::mt19937_64 rng_;
};

struct Pose {
  double x, y, theta;
};

// Smooth Lissajous paths inside the field, one per object.
Pose object_pose(int k, double t) {
  const double fx = 0.031 + 0.007 * k, fy = 0.023 + 0.005 * k, ph = 0.7 * k;
  return {0.45 * kLength * std::sin(2 * kPi * fx * t + ph),
          0.45 * kWidth * std::sin(2 * kPi * fy * t + 2 * ph),
          std::fmod(0.5 * t + ph, 2 * kPi) - kPi};
}

double wrap(double a) { return std::remainder(a, 2 * kPi); }

// The ball plays between the robots: held on a robot's dribbler for a while (the robot
// turning to face its receiver), then kicked along that heading at a realistic speed to
// where the receiver, facing the ball, will be on arrival; held there, and so on.
// Everything comes from a schedule made up front, so any time can be asked.
class BallScript {
 public:
  BallScript(int robots_per_team, double duration) {
    const int n = 2 * robots_per_team;
    auto robot_k = [robots_per_team](int i) {
      return (i / robots_per_team) * 16 + i % robots_per_team;
    };
    double t = 0;
    int holder = 0;
    double heading_in = object_pose(robot_k(0), 0).theta;
    for (int i = 0; t < duration + 10; ++i) {
      const double hold = 1.0 + 0.5 * (i % 4);          // 1 to 2.5 s on the dribbler
      const int next = (holder + 1 + 4 * (i % 3)) % n;  // teammates and opponents alike
      const double speed = 2.5 + 0.5 * (i % 5);         // 2.5 to 4.5 m/s
      const int k = robot_k(holder), r = robot_k(next);
      Hold h{t, t + hold, k, heading_in, heading_in};
      Pass p{t + hold, t + hold + 0.5, r, {}, {}};
      for (int it = 0; it < 6; ++it) {  // release point, heading and travel time agree
        p.from = ball_on(h, h.t1);
        const Pose rp = object_pose(r, p.t1);
        const double dx = p.from.x - rp.x, dy = p.from.y - rp.y,
                     d = std::max(1e-9, std::hypot(dx, dy));
        p.to = {rp.x + kReach * dx / d, rp.y + kReach * dy / d, std::atan2(dy, dx)};
        h.heading_out = std::atan2(p.to.y - p.from.y, p.to.x - p.from.x);
        p.t1 = p.t0 + std::max(0.05, std::hypot(p.to.x - p.from.x, p.to.y - p.from.y) / speed);
      }
      holds_.push_back(h);
      passes_.push_back(p);
      t = p.t1;
      holder = next;
      heading_in = p.to.theta;  // the receiver faces where the ball came from
    }
  }

  // Where the ball is at t.
  Pose ball(double t) const {
    seek(t);
    const Hold& h = holds_[cursor_];
    if (t < h.t1) return ball_on(h, t);
    const Pass& p = passes_[cursor_];
    const double u = std::clamp((t - p.t0) / (p.t1 - p.t0), 0.0, 1.0);
    return {p.from.x + u * (p.to.x - p.from.x), p.from.y + u * (p.to.y - p.from.y), 0};
  }

  // The heading the script gives robot k at t (holding, or waiting for a pass), if any.
  std::optional<double> heading(int k, double t) const {
    seek(t);
    const Hold& h = holds_[cursor_];
    if (t < h.t1) return h.k == k ? std::optional<double>(heading_at(h, t)) : std::nullopt;
    const Pass& p = passes_[cursor_];
    if (p.receiver == k) return p.to.theta;
    if (h.k == k) return h.heading_out;
    return std::nullopt;
  }

 private:
  static constexpr double kReach = 0.0965;  // robot centre to a ball on its dribbler
  static constexpr double kTurn = 0.5;      // s to turn from the receiving to the kicking heading
  struct Hold {
    double t0, t1;
    int k;
    double heading_in, heading_out;
  };
  struct Pass {
    double t0, t1;
    int receiver;
    Pose from, to;  // to.theta: the receiver's heading, toward the ball
  };
  static double heading_at(const Hold& h, double t) {
    const double u = std::clamp((t - h.t0) / kTurn, 0.0, 1.0);
    const double s = u * u * (3 - 2 * u);
    return wrap(h.heading_in + s * wrap(h.heading_out - h.heading_in));
  }
  static Pose ball_on(const Hold& h, double t) {
    const Pose r = object_pose(h.k, t);
    const double a = heading_at(h, t);
    return {r.x + kReach * std::cos(a), r.y + kReach * std::sin(a), 0};
  }
  // Holds and passes alternate: hold i, then pass i.
  void seek(double t) const {
    while (cursor_ + 1 < holds_.size() && passes_[cursor_].t1 <= t) ++cursor_;
    while (cursor_ > 0 && holds_[cursor_].t0 > t) --cursor_;
  }
  std::vector<Hold> holds_;
  std::vector<Pass> passes_;
  mutable std::size_t cursor_ = 0;
};

bool camera_sees(int cam, int cameras, double x, double y) {
  if (cameras == 1) return true;
  const bool right = cam % 2 == 1, top = (cam / 2) % 2 == 1;
  const bool in_x = right ? x >= -kOverlap : x <= kOverlap;
  const bool in_y = cameras == 2 ? true : (top ? y >= -kOverlap : y <= kOverlap);
  return in_x && in_y;
}

}  // namespace

Result<SyntheticMatchStats> write_synthetic_match(log::LogWriter& w,
                                                  const SyntheticMatchOptions& o) {
  Noise noise(o.seed);
  const BallScript ball_script(o.robots_per_team, o.duration_s);
  SyntheticMatchStats stats;
  const double period = 1.0 / o.camera_rate_hz;
  const double ref_period = 1.0 / o.referee_rate_hz;
  double next_ref = 0;
  std::uint32_t counter = 0;
  Referee::Command command = Referee::HALT;
  std::string buf;
  SSL_WrapperPacket packet;
  const auto geometry = make_geometry(12000, 9000, 1800).SerializeAsString();
  const auto frames = static_cast<std::uint64_t>(o.duration_s * o.camera_rate_hz);
  for (std::uint64_t f = 0; f < frames; ++f) {
    for (int cam = 0; cam < o.cameras; ++cam) {
      // Cameras run at the same rate with their own phase.
      const double t = static_cast<double>(f) * period + cam * period / o.cameras;
      const auto ts = Timestamp::from_ns(o.start_ns) + Duration::seconds(t + 0.004);
      while (next_ref <= t) {
        const int minute = static_cast<int>(next_ref / 60);
        const Referee::Command want = minute % 5 == 4 ? Referee::STOP : Referee::FORCE_START;
        if (want != command) {
          command = want;
          ++counter;
        }
        const auto r = make_referee(
            static_cast<std::uint64_t>(o.start_ns / 1000) +
                static_cast<std::uint64_t>(next_ref * 1e6),
            next_ref < o.duration_s / 2 ? Referee::NORMAL_FIRST_HALF : Referee::NORMAL_SECOND_HALF,
            command, counter, o.yellow_name, o.blue_name,
            static_cast<std::uint32_t>(next_ref / 600), static_cast<std::uint32_t>(next_ref / 900));
        r.SerializeToString(&buf);
        if (auto s = w.write(Timestamp::from_ns(o.start_ns) + Duration::seconds(next_ref + 0.001),
                             static_cast<std::int32_t>(log::MessageType::kRefbox2013),
                             {reinterpret_cast<const std::uint8_t*>(buf.data()), buf.size()});
            !s) {
          return s.error();
        }
        ++stats.referee_records;
        next_ref += ref_period;
      }
      packet.Clear();
      auto* d = packet.mutable_detection();
      d->set_frame_number(static_cast<std::uint32_t>(f));
      d->set_t_capture(t);
      d->set_t_sent(t + 0.003);
      d->set_camera_id(static_cast<std::uint32_t>(cam));
      const Pose ball = ball_script.ball(t);
      if (camera_sees(cam, o.cameras, ball.x, ball.y)) {
        auto* b = d->add_balls();
        b->set_confidence(0.93f);
        b->set_area(80);
        b->set_x(static_cast<float>((ball.x + o.noise_m * noise.gauss()) * 1000));
        b->set_y(static_cast<float>((ball.y + o.noise_m * noise.gauss()) * 1000));
        b->set_z(0);
        b->set_pixel_x(static_cast<float>(320 + ball.x * 50));
        b->set_pixel_y(static_cast<float>(240 + ball.y * 50));
      }
      for (int team = 0; team < 2; ++team) {
        for (int id = 0; id < o.robots_per_team; ++id) {
          Pose p = object_pose(team * 16 + id, t);
          if (auto h = ball_script.heading(team * 16 + id, t)) p.theta = *h;
          if (!camera_sees(cam, o.cameras, p.x, p.y)) continue;
          auto* r = team == 0 ? d->add_robots_yellow() : d->add_robots_blue();
          r->set_confidence(0.9f);
          r->set_robot_id(static_cast<std::uint32_t>(id));
          r->set_x(static_cast<float>((p.x + o.noise_m * noise.gauss()) * 1000));
          r->set_y(static_cast<float>((p.y + o.noise_m * noise.gauss()) * 1000));
          r->set_orientation(static_cast<float>(p.theta + 0.02 * noise.gauss()));
          r->set_pixel_x(static_cast<float>(320 + p.x * 50));
          r->set_pixel_y(static_cast<float>(240 + p.y * 50));
          r->set_height(150);
        }
      }
      packet.SerializeToString(&buf);
      const auto type = static_cast<std::int32_t>(log::MessageType::kVision2014);
      if (auto s =
              w.write(ts, type, {reinterpret_cast<const std::uint8_t*>(buf.data()), buf.size()});
          !s) {
        return s.error();
      }
      ++stats.vision_records;
      // SSL-Vision sends geometry every few seconds from each camera.
      if (f % static_cast<std::uint64_t>(3 * o.camera_rate_hz) == 0) {
        if (auto s =
                w.write(ts, type,
                        {reinterpret_cast<const std::uint8_t*>(geometry.data()), geometry.size()});
            !s) {
          return s.error();
        }
        ++stats.vision_records;
      }
    }
  }
  return stats;
}

Status write_synthetic_match_file(const std::string& path, double seconds, std::uint64_t seed) {
  auto w = log::LogWriter::create(path, log::Compression::kGzip, 1);
  if (!w) return w.error();
  SyntheticMatchOptions o;
  o.duration_s = seconds;
  o.seed = seed;
  if (auto st = write_synthetic_match(*w, o); !st) return st.error();
  return w->close();
}

Status write_synthetic_match_file(const std::string& path, const SyntheticMatchOptions& options) {
  auto w = log::LogWriter::create(path, log::Compression::kGzip, 1);
  if (!w) return w.error();
  if (auto st = write_synthetic_match(*w, options); !st) return st.error();
  return w->close();
}

}  // namespace skillscope::testing
