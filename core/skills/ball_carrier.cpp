#include "core/skills/ball_carrier.h"

namespace skillscope::skills {
namespace {

std::optional<CarrierClaim> claim_of(double distance, double ball_speed, const SkillsConfig& cfg) {
  if (distance <= cfg.carrier_max_distance) return CarrierClaim::kHolds;
  if (distance <= cfg.carrier_reach && ball_speed < cfg.carrier_claim_ball_speed)
    return CarrierClaim::kApproaches;
  return std::nullopt;
}

}  // namespace

const char* carrier_claim_name(CarrierClaim c) {
  return c == CarrierClaim::kHolds ? "holds" : "approaches";
}

std::optional<Carrier> find_ball_carrier(const world::WorldFrame& frame, const SkillsConfig& cfg,
                                         world::TeamColor team,
                                         std::optional<std::uint32_t> previous) {
  if (!frame.ball) return std::nullopt;
  // A ball placement: the robot carrying the ball to the designated position obeys the
  // referee, it chooses no skill.
  if (frame.referee.known && (frame.referee.command == world::Command::kBallPlacementYellow ||
                              frame.referee.command == world::Command::kBallPlacementBlue))
    return std::nullopt;
  const Eigen::Vector2d ball = frame.ball->pos;
  const double speed = frame.ball->vel.norm();
  const world::RobotState* best = nullptr;
  double best_d = 0;
  std::optional<Carrier> kept;
  for (const auto& r : frame.robots) {
    if (r.team != team) continue;
    const double d = (r.pos - ball).norm();
    if (!best || d <= best_d) {
      best = &r;
      best_d = d;
    }
    if (previous && r.id == *previous) {
      if (auto c = claim_of(d, speed, cfg)) kept = Carrier{&r, *c, d};
    }
  }
  if (!best) return std::nullopt;
  if (kept && kept->distance <= best_d + cfg.carrier_hysteresis) return kept;
  if (auto c = claim_of(best_d, speed, cfg)) return Carrier{best, *c, best_d};
  return std::nullopt;
}

std::array<std::optional<Carrier>, 2> CarrierTracker::update(const world::WorldFrame& frame) {
  const std::uint64_t chunk = cfg_.chunk_frames ? frame.index / cfg_.chunk_frames : 0;
  if (chunk_ != chunk) previous_ = {};
  chunk_ = chunk;
  std::array<std::optional<Carrier>, 2> out;
  for (auto team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    const auto t = static_cast<std::size_t>(team);
    out[t] = find_ball_carrier(frame, cfg_, team, previous_[t]);
    previous_[t] = out[t] ? std::optional<std::uint32_t>(out[t]->robot->id) : std::nullopt;
  }
  return out;
}

}  // namespace skillscope::skills
