// What a live run shows per team: possession, threat, the SDA's choice for the carrier,
// passes and their outcomes, Table 1 so far; and its one-line rendering.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "analyzers/table1.h"
#include "core/common/robot_id.h"
#include "core/skills/sda.h"

namespace skillscope::live {

struct TeamLive {
  std::string color;                     // yellow | blue
  std::string name;                      // the referee's, empty until one is known
  std::optional<std::uint32_t> carrier;  // the robot the SDA runs for on the last frame
  bool holds = false;                    // it holds the ball (else it goes for it)
  bool threat = false;                   // P says it is under a possession threat, eq. (2)
  std::optional<double> d_t;             // s, the threat's time margin when evaluated
  std::optional<skills::Skill> choice;   // the SDA's choice for the carrier, Algorithm 1
  analyzers::TeamStats stats;            // Table 1, passes and their outcomes so far
};

struct LiveStatus {
  std::uint64_t packets = 0, frames = 0, undecodable = 0;
  double seconds = 0;             // receive time covered so far
  std::string stage;              // the referee stage's wire name, empty before any referee packet
  std::array<TeamLive, 2> teams;  // yellow, blue
};

// "yellow Name: possession 12.3 s, ball #3 holds, threat (d_T 0.21 s), SDA K | passes 4: 3
// completed, 1 intercepted | Table 1 K 1/1 AnotD 0/1 DR 2/3 DM 0/0" (uses success/total;
// possession in running play).
std::string format_team_line(const TeamLive& team);
// "12.3 s, 920 frames, 4211 packets (0 undecodable), NORMAL_FIRST_HALF".
std::string format_run_line(const LiveStatus& status);

}  // namespace skillscope::live
