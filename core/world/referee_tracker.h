// Folds referee messages into a RefereeState: command changes, `running`, new game events.
#pragma once

#include <string>
#include <vector>

#include "core/world/proto_translation.h"
#include "core/world/referee_state.h"

namespace skillscope::world {

// The `running` rule of docs/world.md, as a pure function of command and stage.
bool is_running(Command command, Stage stage);

class RefereeTracker {
 public:
  void apply(const RefereeMessage& message, Timestamp received);
  // The state to put on the next WorldFrame; its new_events are the events first seen
  // since the previous call (then cleared).
  RefereeState take_frame_state();
  // The same into `out`, reusing its storage (no allocation per frame).
  void take_frame_state(RefereeState& out);
  const RefereeState& state() const { return state_; }

 private:
  RefereeState state_;
  std::vector<GameEventInfo> unreported_;
  std::vector<std::string> previous_keys_;  // events listed in the previous message only
  std::vector<std::string> keys_;
  // The previous message's events, to skip the keys when a message repeats them (the
  // usual case: a referee message lists its events for as long as they stand).
  std::vector<GameEventInfo> previous_events_;
};

}  // namespace skillscope::world
