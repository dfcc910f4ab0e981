#include "core/skills/pass_evaluation.h"

#include <cmath>
#include <limits>

#include "core/world/field_sides.h"

namespace skillscope::skills {
namespace {

// 1D: cover distance d from speed v (toward the point) without stopping at the end.
double pass_through_time(double d, double v, const motion::Limits& lim) {
  const double a = lim.a_max, vm = lim.v_max;
  double t = 0;
  if (v < 0) {  // moving away: stop first, which adds the distance drifted away
    t = -v / a;
    d += v * v / (2 * a);
    v = 0;
  }
  v = std::min(v, vm);
  const double d_acc = (vm * vm - v * v) / (2 * a);
  if (d <= d_acc) return t + (-v + std::sqrt(v * v + 2 * a * d)) / a;
  return t + (vm - v) / a + (d - d_acc) / vm;
}

std::vector<Vec2> opponents_of(const world::WorldFrame& frame, world::TeamColor team) {
  std::vector<Vec2> out;
  const world::TeamColor them = world::opponent(team);
  for (const auto& r : frame.robots) {
    if (r.team == them) out.push_back(r.pos);
  }
  return out;
}

// Fills the interception factor: every opponent runs (bang-bang, from its velocity) to the
// point where its body first touches the lane; the ball's time to that point comes from
// the two-phase model.
void score_interception(const world::WorldFrame& frame, world::TeamColor team, const Vec2& ball,
                        const SkillsConfig& cfg, PassEvaluation& ev) {
  const double reach = cfg.robot_radius + cfg.ball_radius;
  const world::TeamColor them = world::opponent(team);
  for (const auto& r : frame.robots) {
    if (r.team != them) continue;
    const Vec2 q = closest_on_segment(ball, ev.aim_point, r.pos);
    const Vec2 off = r.pos - q;
    const double gap = off.norm();
    const double t_opp = gap <= reach ? 0.0
                                      : interception_time(r.pos, r.vel, q + off * (reach / gap),
                                                          cfg.opponent_limits);
    const double s = (q - ball).norm();
    const auto t_travel = cfg.ball_model.time_to_distance(ev.kick_speed, s);
    const double t_ball =
        cfg.kick_delay + (t_travel ? *t_travel : std::numeric_limits<double>::infinity());
    const double margin = t_opp - t_ball;
    if (!ev.intercept_margin || margin < *ev.intercept_margin) {
      ev.intercept_margin = margin;
      ev.interceptor = r.id;
    }
  }
  ev.f_intercept =
      ev.intercept_margin
          ? sigmoid((*ev.intercept_margin - cfg.intercept_margin_mid) / cfg.intercept_margin_scale)
          : 1.0;
}

}  // namespace

double interception_time(const Vec2& p0, const Vec2& v0, const Vec2& point,
                         const motion::Limits& limits) {
  const Vec2 d = point - p0;
  const double dist = d.norm();
  if (dist < 1e-12) return 0.0;
  const Vec2 u = d / dist;
  const double v_par = v0.dot(u), v_perp = std::abs(cross(u, v0));
  // Along the line: accelerate through the point. Across it: the sideways drift must be
  // undone by the time of arrival, x(T) = v T - a T^2 / 2 = 0, so T >= 2 |v_perp| / a.
  return std::max(pass_through_time(dist, v_par, limits), 2 * v_perp / limits.a_max);
}

OpenAngle widest_open_angle(const Vec2& from, double center, double half_window,
                            double max_distance, const std::vector<Vec2>& blockers,
                            double blocker_radius) {
  // Intervals relative to `center`, clipped to the window.
  struct Interval {
    double lo, hi;
  };
  std::vector<Interval> blocked;
  blocked.reserve(blockers.size());
  for (const Vec2& b : blockers) {
    const Vec2 o = b - from;
    const double dist = o.norm();
    if (dist >= max_distance) continue;
    if (dist <= blocker_radius) return {0.0, center};  // a blocker on the ball covers all
    const double mid = wrap_angle(angle_of(o) - center);
    const double half = std::asin(blocker_radius / dist);
    const double lo = std::max(mid - half, -half_window), hi = std::min(mid + half, half_window);
    if (lo < hi) blocked.push_back({lo, hi});
  }
  std::sort(blocked.begin(), blocked.end(), [](const Interval& a, const Interval& b) {
    return a.lo < b.lo || (a.lo == b.lo && a.hi < b.hi);
  });
  OpenAngle best{0.0, center};
  double free_from = -half_window;
  auto consider = [&](double lo, double hi) {
    if (hi - lo > best.width) best = {hi - lo, wrap_angle(center + 0.5 * (lo + hi))};
  };
  for (const Interval& iv : blocked) {
    if (iv.lo > free_from) consider(free_from, iv.lo);
    free_from = std::max(free_from, iv.hi);
  }
  if (half_window > free_from) consider(free_from, half_window);
  return best;
}

PassEvaluation evaluate_pass(const world::WorldFrame& frame, world::TeamColor team,
                             const Vec2& ball, const Vec2& target, const SkillsConfig& cfg) {
  PassEvaluation ev;
  ev.aim_point = target;
  ev.distance = (target - ball).norm();
  const double half_window = std::atan2(cfg.receive_radius, ev.distance);
  ev.open_angle = widest_open_angle(ball, angle_of(target - ball), half_window, ev.distance,
                                    opponents_of(frame, team), cfg.robot_radius + cfg.ball_radius)
                      .width;
  ev.f_angle = sigmoid((ev.open_angle - cfg.angle_mid) / cfg.angle_scale);
  ev.f_distance = sigmoid((ev.distance - cfg.pass_short) / cfg.distance_scale) *
                  sigmoid((cfg.pass_long - ev.distance) / cfg.distance_scale);
  ev.kick_speed = cfg.ball_model.kick_speed_for(ev.distance, cfg.receive_speed, cfg.max_kick_speed);
  score_interception(frame, team, ball, cfg, ev);
  ev.e = ev.f_angle * ev.f_intercept * ev.f_distance;
  return ev;
}

PassEvaluation evaluate_shot(const world::WorldFrame& frame, world::TeamColor team,
                             const Vec2& ball, const SkillsConfig& cfg) {
  PassEvaluation ev;
  const world::FieldGeometry& f = frame.field;
  const int side = attacked_goal_side(frame, team);
  const double gx = side * f.length / 2;
  const Vec2 goal(gx, 0.0);
  const double center = angle_of(goal - ball);
  const double a1 = wrap_angle(angle_of(Vec2(gx, f.goal_width / 2) - ball) - center);
  const double a2 = wrap_angle(angle_of(Vec2(gx, -f.goal_width / 2) - ball) - center);
  // The window is the goal mouth seen from the ball; shrunk by a ball radius on each side.
  const double d_goal = (goal - ball).norm();
  const double shrink = std::atan2(cfg.ball_radius, std::max(d_goal, 1e-6));
  const double lo = std::min(a1, a2) + shrink, hi = std::max(a1, a2) - shrink;
  const double mid = 0.5 * (lo + hi), half = std::max(0.0, 0.5 * (hi - lo));
  const OpenAngle open =
      widest_open_angle(ball, wrap_angle(center + mid), half, d_goal + f.goal_depth,
                        opponents_of(frame, team), cfg.robot_radius + cfg.ball_radius);
  ev.open_angle = open.width;
  // Aim where the open cone's bisector crosses the goal line.
  const Vec2 dir = unit_vector(open.center);
  const double t = std::abs(dir.x()) > 1e-9 ? (gx - ball.x()) / dir.x() : d_goal;
  ev.aim_point = t > 0 ? Vec2(ball + dir * t) : goal;
  ev.distance = (ev.aim_point - ball).norm();
  ev.f_angle = sigmoid((ev.open_angle - cfg.angle_mid) / cfg.angle_scale);
  ev.f_distance = sigmoid((cfg.shot_long - ev.distance) / cfg.distance_scale);
  ev.kick_speed = cfg.max_kick_speed;
  score_interception(frame, team, ball, cfg, ev);
  ev.e = ev.f_angle * ev.f_intercept * ev.f_distance;
  return ev;
}

int attacked_goal_side(const world::WorldFrame& frame, world::TeamColor team) {
  if (frame.referee.blue_on_positive_half) {
    return -world::defended_side_given(*frame.referee.blue_on_positive_half, team);
  }
  if (auto keeper = world::defended_side_by_keeper(frame, team)) return -*keeper;
  double sum = 0;
  int n = 0;
  for (const auto& r : frame.robots) {
    if (r.team == team) {
      sum += r.pos.x();
      ++n;
    }
  }
  return n > 0 && sum / n > 0 ? -1 : 1;
}

bool in_goal_mouth(const world::FieldGeometry& field, int side, const Vec2& p) {
  return side * p.x() >= field.length / 2 - 1e-9 && std::abs(p.y()) <= field.goal_width / 2 &&
         side * p.x() <= field.length / 2 + field.goal_depth + 0.5;
}

}  // namespace skillscope::skills
