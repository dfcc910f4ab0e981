#include "core/skills/rrt.h"

#include <limits>

namespace skillscope::skills {
namespace {

struct Node {
  Vec2 p;
  std::int32_t parent;
};

Vec2 clamp_to(const RrtProblem& pr, const Vec2& p) {
  return {std::clamp(p.x(), pr.lo.x(), pr.hi.x()), std::clamp(p.y(), pr.lo.y(), pr.hi.y())};
}

// The farthest later waypoint reachable in a straight line, repeatedly.
std::vector<Vec2> shorten(const RrtProblem& pr, const Vec2& start, const std::vector<Vec2>& path) {
  std::vector<Vec2> out;
  Vec2 from = start;
  std::size_t i = 0;
  while (i < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i && !pr.segment_free(from, path[j])) --j;
    out.push_back(path[j]);
    from = path[j];
    i = j + 1;
  }
  return out;
}

}  // namespace

bool RrtProblem::segment_free(const Vec2& a, const Vec2& b) const {
  for (const Disc& d : obstacles) {
    if ((closest_on_segment(a, b, d.center) - d.center).squaredNorm() < d.radius * d.radius) {
      return false;
    }
  }
  return true;
}

RrtProblem make_rrt_problem(const world::WorldFrame& frame, const world::RobotState& rho,
                            const Vec2& goal, const SkillsConfig& cfg) {
  RrtProblem pr;
  pr.start = rho.pos;
  const double m = cfg.rrt_field_margin;
  pr.lo = {-frame.field.length / 2 + m, -frame.field.width / 2 + m};
  pr.hi = {frame.field.length / 2 - m, frame.field.width / 2 - m};
  const double radius = 2 * cfg.robot_radius + cfg.rrt_obstacle_margin;
  for (const auto& r : frame.robots) {
    if (r.team == rho.team && r.id == rho.id) continue;
    if ((r.pos - rho.pos).norm() < radius) continue;
    pr.obstacles.push_back({r.pos, radius});
  }
  Vec2 g = clamp_to(pr, goal);
  for (const Disc& d : pr.obstacles) {
    const Vec2 off = g - d.center;
    if (off.norm() < d.radius) {
      g = d.center + unit_or(off, unit_or(pr.start - d.center, Vec2(1, 0))) * (d.radius + 1e-3);
    }
  }
  pr.goal = clamp_to(pr, g);
  return pr;
}

RrtResult plan_rrt(const RrtProblem& pr, const SkillsConfig& cfg, std::vector<Vec2>& cache,
                   Rng& rng) {
  RrtResult res;
  // A robot outside the box first steps straight into it.
  const Vec2 root = clamp_to(pr, pr.start);
  const bool outside = (root - pr.start).squaredNorm() > 0;
  if (pr.segment_free(root, pr.goal)) {
    if (outside) res.path.push_back(root);
    res.path.push_back(pr.goal);
    res.reached = true;
    res.nodes = 1;
    return res;
  }
  std::vector<Node> tree;
  tree.reserve(cfg.rrt_max_nodes + 1);
  tree.push_back({root, -1});
  std::int32_t end = -1;
  const std::uint32_t max_attempts = 4 * cfg.rrt_max_nodes;
  for (std::uint32_t attempt = 0; attempt < max_attempts && tree.size() < cfg.rrt_max_nodes;
       ++attempt) {
    const double r = rng.uniform();
    Vec2 aim;
    if (r < cfg.rrt_goal_bias) {
      aim = pr.goal;
    } else if (r < cfg.rrt_goal_bias + cfg.rrt_waypoint_bias && !cache.empty()) {
      aim = cache[rng.below(static_cast<std::uint32_t>(cache.size()))];
    } else {
      aim = {rng.uniform(pr.lo.x(), pr.hi.x()), rng.uniform(pr.lo.y(), pr.hi.y())};
    }
    std::size_t near = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < tree.size(); ++i) {
      const double d2 = (tree[i].p - aim).squaredNorm();
      if (d2 < best) {
        best = d2;
        near = i;
      }
    }
    const Vec2 from = tree[near].p;
    const double dist = std::sqrt(best);
    if (dist < 1e-9) continue;
    const Vec2 next =
        dist <= cfg.rrt_step ? aim : Vec2(from + (aim - from) * (cfg.rrt_step / dist));
    if (!pr.in_bounds(next) || !pr.segment_free(from, next)) continue;
    tree.push_back({next, static_cast<std::int32_t>(near)});
    // Done when the goal is within tolerance or in a free straight line: the final
    // segment may be longer than a step (the path is a list of waypoints anyway).
    if ((pr.goal - next).norm() <= cfg.rrt_goal_tolerance || pr.segment_free(next, pr.goal)) {
      tree.push_back({pr.goal, static_cast<std::int32_t>(tree.size() - 1)});
      end = static_cast<std::int32_t>(tree.size() - 1);
      res.reached = true;
      break;
    }
  }
  if (end < 0) {  // the node nearest the goal
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < tree.size(); ++i) {
      const double d2 = (tree[i].p - pr.goal).squaredNorm();
      if (d2 < best) {
        best = d2;
        end = static_cast<std::int32_t>(i);
      }
    }
  }
  std::vector<Vec2> raw;
  for (std::int32_t i = end; i > 0; i = tree[i].parent) raw.push_back(tree[i].p);
  std::reverse(raw.begin(), raw.end());
  res.path = shorten(pr, root, raw);
  if (outside) res.path.insert(res.path.begin(), root);
  res.nodes = static_cast<std::uint32_t>(tree.size());
  if (res.reached && cfg.rrt_cache_size > 0) {
    for (const Vec2& p : res.path) {
      if (cache.size() < cfg.rrt_cache_size) {
        cache.push_back(p);
      } else {
        cache[rng.below(cfg.rrt_cache_size)] = p;
      }
    }
  }
  return res;
}

}  // namespace skillscope::skills
