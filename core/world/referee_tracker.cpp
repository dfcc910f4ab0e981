#include "core/world/referee_tracker.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>

namespace skillscope::world {
namespace {
constexpr std::size_t kMaxUnreported = 256;

std::string event_key(const GameEventInfo& e) {
  if (!e.id.empty()) return "id:" + e.id;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%d/%d/%d/%lld/%d/%.4f/%.4f", e.type, e.by_team,
                e.by_bot ? static_cast<int>(*e.by_bot) : -1,
                static_cast<long long>(e.created ? e.created->ns() : -1), e.has_location ? 1 : 0,
                e.x, e.y);
  return buf;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Equal in every field event_key reads (doubles bit for bit): then the keys are equal too.
bool same_key_fields(const GameEventInfo& a, const GameEventInfo& b) {
  return a.id == b.id && a.type == b.type && a.by_team == b.by_team && a.by_bot == b.by_bot &&
         a.created == b.created && a.has_location == b.has_location && same_bits(a.x, b.x) &&
         same_bits(a.y, b.y);
}

}  // namespace

bool is_running(Command command, Stage stage) {
  switch (stage) {
    case Stage::kNormalHalfTime:
    case Stage::kExtraTimeBreak:
    case Stage::kExtraHalfTime:
    case Stage::kPenaltyShootoutBreak:
    case Stage::kPostGame: return false;
    default: break;
  }
  switch (command) {
    case Command::kNormalStart:
    case Command::kForceStart:
    case Command::kDirectFreeYellow:
    case Command::kDirectFreeBlue:
    case Command::kIndirectFreeYellow:
    case Command::kIndirectFreeBlue: return true;
    default: return false;
  }
}

void RefereeTracker::apply(const RefereeMessage& m, Timestamp received) {
  const bool command_changed = !state_.known || m.command_counter != state_.command_counter;
  state_.known = true;
  state_.stage = m.stage;
  if (command_changed) {
    state_.command = m.command;
    state_.command_counter = m.command_counter;
    state_.command_time = received;
  }
  state_.running = is_running(state_.command, state_.stage);
  state_.packet_time = received;
  state_.stage_time_left_us = m.stage_time_left_us;
  state_.next_command = m.next_command;
  state_.designated_position = m.designated_position;
  state_.yellow = m.yellow;
  state_.blue = m.blue;
  if (m.blue_on_positive_half) state_.blue_on_positive_half = m.blue_on_positive_half;

  // The same events as the previous message: the same keys, every one seen before.
  if (m.events.size() == previous_events_.size() &&
      std::equal(m.events.begin(), m.events.end(), previous_events_.begin(), same_key_fields))
    return;
  previous_events_ = m.events;
  keys_.clear();
  for (const auto& e : m.events) {
    std::string key = event_key(e);
    const bool seen_before =
        std::find(previous_keys_.begin(), previous_keys_.end(), key) != previous_keys_.end();
    const bool twice_here = std::find(keys_.begin(), keys_.end(), key) != keys_.end();
    if (!seen_before && !twice_here) {
      GameEventInfo copy = e;
      copy.received = received;
      // Bounded while no frame takes them (a stretch of log without vision).
      if (unreported_.size() >= kMaxUnreported) unreported_.erase(unreported_.begin());
      unreported_.push_back(std::move(copy));
    }
    keys_.push_back(std::move(key));
  }
  std::swap(previous_keys_, keys_);
}

RefereeState RefereeTracker::take_frame_state() {
  RefereeState out;
  take_frame_state(out);
  return out;
}

void RefereeTracker::take_frame_state(RefereeState& out) {
  // Copy-assignment keeps out's string capacity; the event vectors trade places.
  std::vector<GameEventInfo> events = std::move(out.new_events);
  out = state_;
  events.clear();
  out.new_events.swap(unreported_);
  unreported_.swap(events);
}

}  // namespace skillscope::world
