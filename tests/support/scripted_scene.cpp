#include "tests/support/scripted_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace skillscope::testing {

ScriptedScene::ScriptedScene(double rate_hz) : dt_(1.0 / rate_hz) {
  frame_.time = Timestamp::from_seconds(1'700'000'000.0);
  frame_.t_capture = 100.0;
  frame_.field = world::FieldGeometry::division_b();
  frame_.ball = world::BallState{};
  frame_.referee.known = true;
  frame_.referee.running = true;
  frame_.referee.command = world::Command::kForceStart;
  frame_.referee.stage = world::Stage::kNormalFirstHalf;
  frame_.referee.blue_on_positive_half = false;
}

world::RobotState& ScriptedScene::add(world::TeamColor team, std::uint32_t id, Eigen::Vector2d pos,
                                      double heading) {
  world::RobotState r;
  r.team = team;
  r.id = id;
  r.pos = pos;
  r.heading = heading;
  frame_.robots.push_back(r);
  std::sort(frame_.robots.begin(), frame_.robots.end(), [](const auto& a, const auto& b) {
    return std::pair(a.team, a.id) < std::pair(b.team, b.id);
  });
  return robot(team, id);
}

world::RobotState& ScriptedScene::robot(world::TeamColor team, std::uint32_t id) {
  for (auto& r : frame_.robots)
    if (r.team == team && r.id == id) return r;
  throw std::out_of_range("no such robot in the scene");
}

void ScriptedScene::attach(world::TeamColor team, std::uint32_t id) {
  holder_ = std::pair(team, id);
  place_held_ball();
}

void ScriptedScene::place_held_ball() {
  const auto& r = robot(holder_->first, holder_->second);
  const Eigen::Vector2d dir(std::cos(r.heading), std::sin(r.heading));
  frame_.ball->pos = r.pos + dribbler_offset * dir;
  frame_.ball->vel = r.vel;
}

void ScriptedScene::kick(double speed) {
  if (!holder_) throw std::logic_error("kick without a holder");
  const auto& r = robot(holder_->first, holder_->second);
  frame_.ball->vel = speed * Eigen::Vector2d(std::cos(r.heading), std::sin(r.heading));
  last_kicker_ = holder_;
  since_kick_ = 0;
  holder_.reset();
}

void ScriptedScene::set_catcher(world::TeamColor team, std::uint32_t id, bool catches) {
  auto key = std::pair(team, id);
  std::erase(catchers_, key);
  if (catches) catchers_.push_back(key);
}

void ScriptedScene::step() {
  frame_.time += Duration::seconds(dt_);
  frame_.t_capture += dt_;
  frame_.referee.new_events.clear();
  ++frame_.index;
  for (auto& r : frame_.robots) {
    r.pos += r.vel * dt_;
    r.heading = std::remainder(r.heading + r.omega * dt_, 2 * 3.14159265358979323846);
  }
  since_kick_ += dt_;
  if (holder_) {
    place_held_ball();
    return;
  }
  auto& b = *frame_.ball;
  const double v = b.vel.norm();
  if (v > 0) {
    const double nv = std::max(0.0, v - rolling_deceleration * dt_);
    b.pos += b.vel * dt_;
    b.vel *= nv / v;
  }
  for (const auto& key : catchers_) {
    if (last_kicker_ && key == *last_kicker_ && since_kick_ < 0.5) continue;
    const auto& r = robot(key.first, key.second);
    const Eigen::Vector2d front =
        r.pos + dribbler_offset * Eigen::Vector2d(std::cos(r.heading), std::sin(r.heading));
    if ((front - b.pos).norm() < 0.06) {
      holder_ = key;
      place_held_ball();
      return;
    }
  }
}

void ScriptedScene::run(double seconds, std::vector<world::WorldFrame>& out,
                        const std::function<void(ScriptedScene&, double)>& each) {
  const int n = static_cast<int>(std::lround(seconds / dt_));
  for (int i = 0; i < n; ++i) {
    if (each) each(*this, i * dt_);
    step();
    out.push_back(frame_);
  }
}

}  // namespace skillscope::testing
