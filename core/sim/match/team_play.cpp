#include "core/sim/match/team_play.h"

#include <limits>

namespace skillscope::sim {

std::optional<const world::RobotState*> opponent_holder(const world::WorldFrame& f,
                                                        world::TeamColor team,
                                                        const TeamPlay& play) {
  if (!f.ball) return std::nullopt;
  const world::RobotState* best = nullptr;
  double best_d = play.holder_distance, ours = std::numeric_limits<double>::infinity();
  for (const auto& r : f.robots) {
    const double d = (r.pos - f.ball->pos).norm();
    if (r.team == team) {
      ours = std::min(ours, d);
    } else if (d <= best_d) {
      best = &r;
      best_d = d;
    }
  }
  if (!best || ours <= best_d) return std::nullopt;
  return best;
}

Eigen::Vector2d block_spot(const Eigen::Vector2d& ball, const Eigen::Vector2d& own_goal,
                           const TeamPlay& play) {
  const Eigen::Vector2d to_goal = own_goal - ball;
  if (to_goal.norm() <= play.block_distance) return ball + 0.5 * to_goal;
  return ball + to_goal.normalized() * play.block_distance;
}

Eigen::Vector2d press_spot(const Eigen::Vector2d& ball, const Eigen::Vector2d& holder,
                           const TeamPlay& play) {
  const Eigen::Vector2d ahead = ball - holder;
  const Eigen::Vector2d dir = ahead.norm() > 1e-6 ? ahead.normalized() : Eigen::Vector2d(1, 0);
  return ball + dir * play.press_distance;
}

std::vector<std::pair<std::uint32_t, Eigen::Vector2d>> marking_spots(
    const world::WorldFrame& f, world::TeamColor team, const std::vector<std::uint32_t>& markers,
    std::optional<std::uint32_t> holder, const TeamPlay& play, std::uint32_t opponent_keeper) {
  std::vector<std::pair<std::uint32_t, Eigen::Vector2d>> out;
  if (!f.ball) return out;
  std::vector<const world::RobotState*> free;
  for (const auto& r : f.robots) {
    if (r.team == team || r.id == opponent_keeper || (holder && r.id == *holder)) continue;
    free.push_back(&r);
  }
  for (std::uint32_t id : markers) {
    const auto me = f.robot(team, id);
    if (!me || free.empty()) continue;
    std::size_t pick = 0;
    for (std::size_t i = 1; i < free.size(); ++i) {
      if (((*me)->pos - free[i]->pos).norm() < ((*me)->pos - free[pick]->pos).norm()) pick = i;
    }
    const Eigen::Vector2d to_ball = f.ball->pos - free[pick]->pos;
    const double d = std::min(play.mark_distance, 0.5 * to_ball.norm());
    const Eigen::Vector2d dir =
        to_ball.norm() > 1e-6 ? to_ball.normalized() : Eigen::Vector2d(1, 0);
    out.emplace_back(id, free[pick]->pos + dir * d);
    free.erase(free.begin() + static_cast<std::ptrdiff_t>(pick));
  }
  return out;
}

}  // namespace skillscope::sim
