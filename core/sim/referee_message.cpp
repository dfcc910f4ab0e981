#include "core/sim/referee_message.h"

#include <algorithm>

#include "core/world/game_events.h"

namespace skillscope::sim {
namespace {

std::uint64_t wire_us(Timestamp t) { return static_cast<std::uint64_t>(t.ns() / 1000); }

void fill_team(Referee::TeamInfo* t, const world::TeamInfo& info) {
  t->set_name(info.name);
  t->set_score(info.score);
  t->set_red_cards(info.red_cards);
  t->set_yellow_cards(info.yellow_cards);
  t->set_timeouts(4);
  t->set_timeout_time(300000000);
  t->set_goalkeeper(info.goalkeeper);
  t->set_foul_counter(info.fouls);
  t->set_ball_placement_failures(info.placement_failures);
  t->set_can_place_ball(true);
}

// Game-controller geometry is in metres already.
void set_location(Vector2* v, const world::GameEventInfo& e) {
  v->set_x(static_cast<float>(e.x));
  v->set_y(static_cast<float>(e.y));
}

void fill_event(GameEvent* g, const world::GameEventInfo& e) {
  g->set_type(static_cast<GameEvent::Type>(e.type));
  g->add_origin("skillscope-sim");
  if (e.created) g->set_created_timestamp(wire_us(*e.created));
  const auto team = static_cast<Team>(e.by_team);
  auto left = [&](GameEvent::BallLeftField* b) {
    b->set_by_team(team);
    if (e.has_location) set_location(b->mutable_location(), e);
  };
  switch (e.type) {
    case world::game_event::kBallLeftFieldTouchLine:
      left(g->mutable_ball_left_field_touch_line());
      break;
    case world::game_event::kBallLeftFieldGoalLine:
      left(g->mutable_ball_left_field_goal_line());
      break;
    case world::game_event::kGoal: {
      auto* goal = g->mutable_goal();
      goal->set_by_team(team);
      goal->set_kicking_team(team);
      if (e.has_location) set_location(goal->mutable_location(), e);
      break;
    }
    case world::game_event::kNoProgressInGame:
      if (e.has_location) set_location(g->mutable_no_progress_in_game()->mutable_location(), e);
      break;
    case world::game_event::kPlacementSucceeded: {
      auto* p = g->mutable_placement_succeeded();
      p->set_by_team(team);
      if (e.time_taken) p->set_time_taken(static_cast<float>(*e.time_taken));
      if (e.precision) p->set_precision(static_cast<float>(*e.precision));
      break;
    }
    case world::game_event::kPlacementFailed: {
      auto* p = g->mutable_placement_failed();
      p->set_by_team(team);
      if (e.precision) p->set_remaining_distance(static_cast<float>(*e.precision));
      break;
    }
    case world::game_event::kBotCrashUnique: {
      auto* c = g->mutable_bot_crash_unique();
      c->set_by_team(team);
      if (e.by_bot) c->set_violator(*e.by_bot);
      if (e.victim_bot) c->set_victim(*e.victim_bot);
      if (e.has_location) set_location(c->mutable_location(), e);
      if (e.crash_speed) c->set_crash_speed(static_cast<float>(*e.crash_speed));
      break;
    }
    default: break;
  }
}

}  // namespace

Referee referee_message(const world::RefereeState& ref, Timestamp at, Timestamp command_time,
                        const std::vector<world::GameEventInfo>& events) {
  Referee r;
  r.set_source_identifier("skillscope-sim");
  r.set_packet_timestamp(wire_us(at));
  r.set_stage(static_cast<Referee::Stage>(static_cast<int>(ref.stage)));
  if (ref.stage_time_left_us) r.set_stage_time_left(*ref.stage_time_left_us);
  r.set_command(static_cast<Referee::Command>(static_cast<int>(ref.command)));
  r.set_command_counter(ref.command_counter);
  r.set_command_timestamp(wire_us(command_time));
  fill_team(r.mutable_yellow(), ref.yellow);
  fill_team(r.mutable_blue(), ref.blue);
  if (ref.blue_on_positive_half) r.set_blue_team_on_positive_half(*ref.blue_on_positive_half);
  if (ref.next_command)
    r.set_next_command(static_cast<Referee::Command>(static_cast<int>(*ref.next_command)));
  if (ref.designated_position) {
    // The one field in mm (ssl_gc_referee_message.proto: Point, vision coordinates).
    r.mutable_designated_position()->set_x(static_cast<float>(ref.designated_position->x() * 1000));
    r.mutable_designated_position()->set_y(static_cast<float>(ref.designated_position->y() * 1000));
  }
  for (const auto& e : events) fill_event(r.add_game_events(), e);
  return r;
}

void GameEventLog::update(const world::RefereeState& ref) {
  // Play resumed: the controller clears its list.
  if (counter_ != ref.command_counter && ref.running) events_.clear();
  counter_ = ref.command_counter;
  // The same state may be fed several times (once per physics step).
  for (const auto& e : ref.new_events) {
    if (std::find(events_.begin(), events_.end(), e) == events_.end()) events_.push_back(e);
  }
}

}  // namespace skillscope::sim
