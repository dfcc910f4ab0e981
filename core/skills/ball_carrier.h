// The robot the SDA runs for (the paper's rho), one per team: the one rule for the whole
// project (`decisions`, the threat tracker, the GUI).
//
// A team's carrier is its robot closest to the ball, when that robot holds the ball (its
// centre within carrier_max_distance, however fast the ball) or is going for a ball its
// team can claim (within carrier_reach of a ball slower than carrier_claim_ball_speed).
// The team's carrier of the previous frame keeps the role while it still qualifies and no
// teammate is closer to the ball by more than carrier_hysteresis. While the referee has
// the ball placed (BALL_PLACEMENT_*) nobody carries it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "core/skills/skills_config.h"
#include "core/world/world_frame.h"

namespace skillscope::skills {

// How a carrier relates to the ball.
enum class CarrierClaim : std::uint8_t {
  kHolds,       // within carrier_max_distance: in possession
  kApproaches,  // within reach of a slow ball: going for it
};
const char* carrier_claim_name(CarrierClaim c);  // "holds", "approaches"

struct Carrier {
  const world::RobotState* robot = nullptr;
  CarrierClaim claim = CarrierClaim::kHolds;
  double distance = 0;  // m, centre to ball
};

// The carrier of `team` in `frame`, given the id of the team's carrier in the frame
// before (nullopt: none). Of robots at the same distance, the last in id order.
std::optional<Carrier> find_ball_carrier(const world::WorldFrame& frame, const SkillsConfig& cfg,
                                         world::TeamColor team,
                                         std::optional<std::uint32_t> previous = std::nullopt);

// Both teams' carriers frame by frame, with the hysteresis state. The state is dropped at
// every frame index that is a multiple of chunk_frames (as run_decisions drops its skill
// states there), so a stream read from anywhere gives the same carriers from such a frame
// on, whatever the thread count.
class CarrierTracker {
 public:
  explicit CarrierTracker(const SkillsConfig& cfg) : cfg_(cfg) {}
  // The carriers of this frame, indexed by team (yellow 0, blue 1).
  std::array<std::optional<Carrier>, 2> update(const world::WorldFrame& frame);

 private:
  SkillsConfig cfg_;
  std::optional<std::uint64_t> chunk_;
  std::array<std::optional<std::uint32_t>, 2> previous_;
};

}  // namespace skillscope::skills
