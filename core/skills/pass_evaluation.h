// E(pt): the success probability of a pass or shot, after the paper's reference [2]:
// open angle x interception margin x distance, each a sigmoid in [0, 1] (docs/skills.md).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/skills/geometry.h"
#include "core/skills/skills_config.h"
#include "core/world/world_frame.h"

namespace skillscope::skills {

struct OpenAngle {
  double width = 0;   // rad, the widest free cone inside the window
  double center = 0;  // rad, absolute direction of that cone's bisector
};

// Widest cone from `from` inside [center - half_window, center + half_window] that no disc
// of `blocker_radius` around a blocker nearer than `max_distance` covers: each blocker
// blocks [angle(o) - asin(w/|o|), angle(o) + asin(w/|o|)]; the endpoints are swept in order.
OpenAngle widest_open_angle(const Vec2& from, double center, double half_window,
                            double max_distance, const std::vector<Vec2>& blockers,
                            double blocker_radius);

struct PassEvaluation {
  double e = 0;  // f_angle * f_intercept * f_distance
  double f_angle = 0, f_intercept = 0, f_distance = 0;
  double open_angle = 0;  // rad
  double distance = 0;    // ball to aim point, m
  double kick_speed = 0;  // m/s
  // min over opponents of (t_opponent - t_ball) at their best point of the lane, s;
  // nullopt without opponents.
  std::optional<double> intercept_margin;
  std::optional<std::uint32_t> interceptor;
  Vec2 aim_point = Vec2::Zero();
};

// Time for an opponent at (p0, v0) to get to `point`: the smaller of the bang-bang time
// to rest there (motion::time_to_reach) and the time to pass through it along the straight
// line, accelerating from the velocity component toward it (an interceptor need not stop;
// the sideways component is ignored, which favours the opponent).
double interception_time(const Vec2& p0, const Vec2& v0, const Vec2& point,
                         const motion::Limits& limits);

// A pass from `ball` to `target` by a robot of `team`.
PassEvaluation evaluate_pass(const world::WorldFrame& frame, world::TeamColor team,
                             const Vec2& ball, const Vec2& target, const SkillsConfig& cfg);

// A shot on the goal `team` attacks, aimed at the centre of the widest open cone.
PassEvaluation evaluate_shot(const world::WorldFrame& frame, world::TeamColor team,
                             const Vec2& ball, const SkillsConfig& cfg);

// +1 when `team` attacks the goal at positive x, else -1: from the referee's
// blue_on_positive_half when known, else the half its goalkeeper (referee) stands in,
// else the half its robots' mean x lies in.
int attacked_goal_side(const world::WorldFrame& frame, world::TeamColor team);

// True when p lies in the mouth of the goal on `side` (+-1), beyond or on its line.
bool in_goal_mouth(const world::FieldGeometry& field, int side, const Vec2& p);

}  // namespace skillscope::skills
