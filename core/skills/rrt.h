// ERRT (Bruce and Veloso 2002, the paper's reference [5]) for D_M: a tree grown from the
// robot toward the goal, a random cached waypoint or a uniform point; every other robot
// a disc; robot centres kept inside the field.
#pragma once

#include <cstdint>
#include <vector>

#include "core/skills/geometry.h"
#include "core/skills/rng.h"
#include "core/skills/skills_config.h"
#include "core/world/world_frame.h"

namespace skillscope::skills {

struct Disc {
  Vec2 center = Vec2::Zero();
  double radius = 0;
};

struct RrtProblem {
  Vec2 start = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  std::vector<Disc> obstacles;
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();  // box the robot centre stays in

  bool in_bounds(const Vec2& p) const {
    return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
  }
  // Free of every obstacle (bounds are checked on the nodes; the box is convex).
  bool segment_free(const Vec2& a, const Vec2& b) const;
};

struct RrtResult {
  std::vector<Vec2> path;  // waypoints after the start; the last is the goal when reached
  bool reached = false;
  std::uint32_t nodes = 0;  // tree size (1 for the direct line)
};

// The problem for rho driving to `goal`: every other robot is a disc of two robot radii
// plus the margin; a disc that already holds rho is dropped (rho is in contact with it
// and must be able to leave); the goal is clamped into the box and pushed out of any disc.
RrtProblem make_rrt_problem(const world::WorldFrame& frame, const world::RobotState& rho,
                            const Vec2& goal, const SkillsConfig& cfg);

// Plans from start to goal. The direct line is tried first. A failed search returns the
// path to the node nearest the goal. Waypoints of a successful path refresh random slots
// of `cache` (ERRT's waypoint cache, carried between frames by the caller).
RrtResult plan_rrt(const RrtProblem& problem, const SkillsConfig& cfg, std::vector<Vec2>& cache,
                   Rng& rng);

}  // namespace skillscope::skills
