// Who a robot is: its team colour and its id. The one identity type of the engine; maps,
// sets and seeds key on it.
#pragma once

#include <compare>
#include <cstdint>

namespace skillscope {

enum class TeamColor : std::uint8_t { kYellow = 0, kBlue = 1 };
inline TeamColor opponent(TeamColor c) {
  return c == TeamColor::kYellow ? TeamColor::kBlue : TeamColor::kYellow;
}
inline const char* team_name(TeamColor c) { return c == TeamColor::kYellow ? "yellow" : "blue"; }

struct RobotId {
  TeamColor team = TeamColor::kYellow;
  std::uint32_t id = 0;
  // Ordered by team (yellow first), then id: the order of WorldFrame::robots.
  auto operator<=>(const RobotId&) const = default;
  // Team in the high 32 bits, id in the low: a single integer for seeds and hashes.
  constexpr std::uint64_t packed() const { return (static_cast<std::uint64_t>(team) << 32) | id; }
};

}  // namespace skillscope
