// Formation of a simulated team of 7 to 11 robots (division A, eleven a side): the
// kick-off spots and the zones where the supporters get open. Drawn, like team_controller's
// six-a-side tables, on a 9 x 6 m field for a team attacking +x; callers scale them to the
// field. Robot 0 keeps goal.
#pragma once

#include <cstdint>

namespace skillscope::sim {

struct FormationZone {
  double x0, y0, x1, y1;
};

// Robots of the largest team (division A's eleven).
constexpr int kElevenASide = 11;

// Kick-off spot of robot `id` (0..10): own half, outside the centre circle and, but for the
// keeper, outside the own defence area of division A (1.8 x 3.6 m, 1.35 x 2.4 m here).
void eleven_home(std::uint32_t id, double& x, double& y);

// The zone robot `id` (1..10) gets open in: three forwards, three midfielders (two wide,
// one central), two backs wide and two in front of the own defence area.
FormationZone eleven_zone(std::uint32_t id);

}  // namespace skillscope::sim
