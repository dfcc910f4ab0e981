#include "core/sim/match/formation_eleven.h"

namespace skillscope::sim {
namespace {

// 9 x 6 m frame, attacking +x. Division A's defence area, scaled in: x < -3.15, |y| < 1.2.
constexpr double kHome[kElevenASide][2] = {{-4.2, 0.0}, {-0.9, 0.0},  {-1.2, 1.6}, {-1.2, -1.6},
                                           {-2.6, 0.9}, {-2.6, -0.9}, {-0.7, 2.5}, {-0.7, -2.5},
                                           {-3.4, 1.9}, {-3.4, -1.9}, {-1.9, 0.0}};

constexpr FormationZone kZones[kElevenASide - 1] = {
    {0.5, 0.4, 3.2, 2.6},      // 1: forward, left
    {0.5, -2.6, 3.2, -0.4},    // 2: forward, right
    {-1.5, -1.2, 1.0, 1.2},    // 3: middle
    {-3.0, 0.5, -0.8, 2.6},    // 4: back, left
    {-3.0, -2.6, -0.8, -0.5},  // 5: back, right
    {1.5, -0.9, 3.6, 0.9},     // 6: forward, centre
    {-0.5, 1.6, 2.0, 2.8},     // 7: wide, left
    {-0.5, -2.8, 2.0, -1.6},   // 8: wide, right
    {-3.1, -1.4, -2.2, 1.4},   // 9: in front of the own defence area
    {-2.2, -1.0, -1.2, 1.0}};  // 10: deep in the middle

}  // namespace

void eleven_home(std::uint32_t id, double& x, double& y) {
  const auto& h = kHome[id % kElevenASide];
  x = h[0];
  y = h[1];
}

FormationZone eleven_zone(std::uint32_t id) {
  return kZones[(id + kElevenASide - 2) % (kElevenASide - 1)];
}

}  // namespace skillscope::sim
