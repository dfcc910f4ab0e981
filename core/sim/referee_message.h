// The referee message a game controller would send for a simulated RefereeState: every
// field a real controller fills (packet and command timestamps, stage time left, the next
// command, the side blue defends, the teams, and the game events since play last ran).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/common/time.h"
#include "core/world/referee_state.h"
#include "ssl_gc_referee_message.pb.h"

namespace skillscope::sim {

// `at`: the packet time; `command_time`: when the command last changed; `events`: the game
// events to carry (a game controller keeps them until play resumes).
Referee referee_message(const world::RefereeState& ref, Timestamp at, Timestamp command_time,
                        const std::vector<world::GameEventInfo>& events);

// The game events a game controller carries: those raised since play last ran. Feed it
// every referee state in order (the same state more than once is fine).
class GameEventLog {
 public:
  void update(const world::RefereeState& ref);
  const std::vector<world::GameEventInfo>& events() const { return events_; }

 private:
  std::vector<world::GameEventInfo> events_;
  std::optional<std::uint32_t> counter_;
};

}  // namespace skillscope::sim
