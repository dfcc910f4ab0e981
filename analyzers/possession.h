// Ball possession per team with hysteresis (field-notes method), its changes, and steals.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "analyzers/analyzer_config.h"
#include "analyzers/events.h"
#include "core/world/world_frame.h"

namespace skillscope::analyzers {

class PossessionTracker {
 public:
  struct Closest {
    std::optional<RobotId> robot;
    double distance = std::numeric_limits<double>::infinity();  // centre to ball, m
  };

  explicit PossessionTracker(const PossessionConfig& config) : cfg_(config) {}

  // `pass_in_flight` keeps possession from lapsing to nobody while a kicked ball travels.
  void update(const world::WorldFrame& frame, bool pass_in_flight);

  std::optional<world::TeamColor> team() const { return team_; }
  // The holding team's closest robot.
  std::optional<RobotId> holder() const;
  bool contested() const { return contested_; }
  const Closest& closest(world::TeamColor c) const { return side(c).closest; }

  // Events since the last call.
  std::vector<PossessionChange> take_changes() { return std::exchange(changes_, {}); }
  std::vector<StealEvent> take_steals() { return std::exchange(steals_, {}); }

 private:
  struct Side {
    Closest closest;
    bool near = false;
    std::optional<Timestamp> near_since, far_since, steal_since;
    std::optional<world::TeamColor> steal_victim;  // who held the ball when the stretch began
    bool steal_reported = false;
  };
  Side& side(world::TeamColor c) { return sides_[static_cast<int>(c)]; }
  const Side& side(world::TeamColor c) const { return sides_[static_cast<int>(c)]; }
  void set_team(std::optional<world::TeamColor> t, Timestamp now);
  void update_steal(world::TeamColor c, Timestamp now);

  PossessionConfig cfg_;
  std::array<Side, 2> sides_;
  std::optional<world::TeamColor> team_;
  bool contested_ = false;
  std::vector<PossessionChange> changes_;
  std::vector<StealEvent> steals_;
};

}  // namespace skillscope::analyzers
