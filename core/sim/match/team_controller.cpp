#include "core/sim/match/team_controller.h"

#include <algorithm>
#include <cmath>

#include "core/sim/match/ball_placement.h"
#include "core/sim/match/formation_eleven.h"
#include "core/world/field_sides.h"

namespace skillscope::sim {
namespace {

// m every robot but the placer keeps from the ball and its way to the spot during ball
// placement (the rules' 0.5 m, plus a margin for the robots' tracking).
constexpr double kPlacementClearance = 0.7;

// Zones (in the frame of a team attacking +x) where supporters get open, by slot.
constexpr FormationZone kZones[] = {
    {0.5, 0.4, 3.2, 2.6},     // forward, left
    {0.5, -2.6, 3.2, -0.4},   // forward, right
    {-1.5, -1.2, 1.0, 1.2},   // middle
    {-3.0, 0.5, -0.8, 2.6},   // back, left
    {-3.0, -2.6, -0.8, -0.5}  // back, right
};
// Kick-off formation (attacking +x): own half, outside the centre circle.
constexpr double kHome[][2] = {{-4.2, 0.0},  {-0.9, 0.0}, {-1.2, 1.6},
                               {-1.2, -1.6}, {-2.6, 0.9}, {-2.6, -0.9}};

double heading_to(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return std::atan2(d.y(), d.x());
}

}  // namespace

TeamLayout match_layout(world::TeamColor team, int robots) {
  TeamLayout l;
  l.side = team == world::TeamColor::kBlue ? 1 : -1;
  for (int i = 0; i < robots; ++i) l.robots.push_back(static_cast<std::uint32_t>(i));
  return l;
}

TeamLayout frame_layout(const world::WorldFrame& f, world::TeamColor team) {
  const world::TeamColor other =
      team == world::TeamColor::kBlue ? world::TeamColor::kYellow : world::TeamColor::kBlue;
  TeamLayout l;
  std::optional<int> defended;
  if (f.referee.known && f.referee.blue_on_positive_half)
    defended = world::defended_side_given(*f.referee.blue_on_positive_half, team);
  if (!defended) defended = world::defended_side_by_keeper(f, team);
  if (!defended) {
    if (auto d = world::defended_side_by_keeper(f, other)) defended = -*d;
  }
  l.side = defended ? -*defended : (team == world::TeamColor::kBlue ? 1 : -1);
  if (f.referee.known) {
    l.keeper = (team == world::TeamColor::kBlue ? f.referee.blue : f.referee.yellow).goalkeeper;
    l.opponent_keeper =
        (other == world::TeamColor::kBlue ? f.referee.blue : f.referee.yellow).goalkeeper;
  }
  for (const auto* r : f.team(team)) l.robots.push_back(r->id);
  std::sort(l.robots.begin(), l.robots.end());
  return l;
}

TeamController::TeamController(world::TeamColor team, int robots, const SimParams& sim,
                               const skills::SkillsConfig& skills,
                               const world::FieldGeometry& field, std::uint64_t seed,
                               const TeamParams& params)
    : TeamController(team, match_layout(team, robots), sim, skills, field, seed, params) {}

TeamController::TeamController(world::TeamColor team, const TeamLayout& layout,
                               const SimParams& sim, const skills::SkillsConfig& skills,
                               const world::FieldGeometry& field, std::uint64_t seed,
                               const TeamParams& params)
    : team_(team),
      layout_(layout),
      side_(layout.side),
      keeper_(layout.keeper),
      seed_(seed),
      sim_(sim),
      skills_(skills),
      field_(field),
      last_carrier_(layout.carrier),
      params_(params),
      press_rng_(Random::stream(seed, static_cast<std::uint64_t>(team), Stream::kTeamPress)) {
  for (std::uint32_t id : layout.robots) add_robot(id);
}

void TeamController::add_robot(std::uint32_t id) {
  if (carriers_.count(id)) return;
  carriers_[id] =
      std::make_unique<SkillActor>(std::nullopt, skills_, SkillActor::TargetSource::kPlanner);
  if (id != keeper_) {
    const std::size_t slot = slots_.size();
    slots_[id] = slot;
    add_supporter(id, slot);
  }
  rngs_.emplace(id,
                Random::stream(seed_, static_cast<std::uint64_t>(team_), Stream::kMatchRobot, id));
}

bool TeamController::eleven_a_side() const { return layout_.robots.size() > 6; }

void TeamController::add_supporter(std::uint32_t id, std::size_t slot) {
  const double sx = field_.length / 9.0, sy = field_.width / 6.0;  // zones are drawn for 9 x 6 m
  // Up to six a side the five zones of kZones; a larger team the eleven-a-side ones.
  const FormationZone z =
      eleven_a_side() ? eleven_zone(static_cast<std::uint32_t>(1 + slot % 10)) : kZones[slot % 5];
  TeammateParams tp = params_.teammate;
  const double xa = side_ * z.x0 * sx, xb = side_ * z.x1 * sx;
  tp.area_min = {std::min(xa, xb), z.y0 * sy};
  tp.area_max = {std::max(xa, xb), z.y1 * sy};
  supporters_[id] = std::make_unique<TeammateActor>(sim_, tp);
}

void TeamController::follow_sides(const world::RefereeState& ref) {
  // Only a change of the flag moves the team (half time): the layout's side stands until
  // then, a logged frame's included.
  const std::optional<bool> flag = ref.blue_on_positive_half;
  if (!flag || flag == sides_flag_) return;
  const bool first = !sides_flag_.has_value();
  sides_flag_ = flag;
  if (first) return;
  // Blue on the positive half defends +x, so attacks -x.
  const int side = (team_ == world::TeamColor::kBlue) == *flag ? -1 : 1;
  if (side == side_) return;
  side_ = side;
  for (const auto& [id, slot] : slots_) add_supporter(id, slot);
}

Eigen::Vector2d TeamController::home(std::uint32_t id) const {
  const auto slot = slots_.find(id);
  const std::size_t s = slot == slots_.end() ? 0 : 1 + slot->second;
  double hx = kHome[s == 0 ? 0 : 1 + (s - 1) % 5][0], hy = kHome[s == 0 ? 0 : 1 + (s - 1) % 5][1];
  if (eleven_a_side()) eleven_home(static_cast<std::uint32_t>(s % 11), hx, hy);
  return {side_ * hx * field_.length / 9.0, hy * field_.width / 6.0};
}

std::vector<std::pair<RobotId, Eigen::Vector2d>> TeamController::start_positions() const {
  std::vector<std::pair<RobotId, Eigen::Vector2d>> out;
  for (std::uint32_t id : layout_.robots) out.push_back({RobotId{team_, id}, home(id)});
  return out;
}

RobotCommand TeamController::keep_clear(const world::RobotState& r, const Eigen::Vector2d& spot,
                                        const Eigen::Vector2d& ball, double clearance) const {
  RobotCommand c;
  Eigen::Vector2d target = spot;
  const Eigen::Vector2d away = target - ball;
  if (away.norm() < clearance)
    target =
        ball + (away.norm() > 1e-6 ? away.normalized() : Eigen::Vector2d(-side_, 0)) * clearance;
  c.target_pos = target;
  c.target_heading = heading_to(r.pos, ball);
  c.label = "position";
  return c;
}

RobotCommand TeamController::keeper(const world::RobotState& r, const Eigen::Vector2d& ball) const {
  RobotCommand c;
  const double gx = -side_ * (field_.length / 2 - 0.15);
  c.target_pos = {gx,
                  std::clamp(ball.y() * 0.5, -field_.goal_width * 0.4, field_.goal_width * 0.4)};
  c.target_heading = heading_to(r.pos, ball);
  c.label = "keeper";
  (void)r;
  return c;
}

bool TeamController::defend(const world::WorldFrame& f, const world::RobotState& r,
                            const world::RobotState& holder, double t,
                            const world::RobotState* carrier,
                            const std::vector<std::pair<std::uint32_t, Eigen::Vector2d>>& marks,
                            RobotCommand& c) const {
  const Eigen::Vector2d ball = f.ball->pos;
  if (carrier && r.id == carrier->id) {
    if (pressing_ && tackling_ && t - spell_start_ >= params_.play.tackle_delay)
      return false;  // the tackle: the SDA drives at the ball
    c.target_pos = pressing_ ? press_spot(ball, holder.pos, params_.play)
                             : block_spot(ball, field_.goal_center(-side_), params_.play);
    c.target_heading = heading_to(r.pos, ball);
    c.label = pressing_ ? "press" : "block";
    return true;
  }
  for (const auto& [id, spot] : marks) {
    if (id != r.id) continue;
    c.target_pos = spot;
    c.target_heading = heading_to(r.pos, ball);
    c.label = "mark";
    return true;
  }
  return false;
}

RobotCommand TeamController::placement(const world::RobotState& r, const Eigen::Vector2d& ball,
                                       const MatchReferee& referee, bool ours,
                                       const std::vector<const world::RobotState*>& mine) const {
  const auto spot = referee.designated_position();
  if (ours && spot && r.id != keeper_) {
    // The placer: the team's field player nearest the ball.
    const world::RobotState* placer = nullptr;
    for (const auto* m : mine) {
      if (m->id != keeper_ && (!placer || (m->pos - ball).norm() < (placer->pos - ball).norm()))
        placer = m;
    }
    if (placer && placer->id == r.id) {
      PlacementMotion pm;
      pm.hold_offset = sim_.robot.face_distance + sim_.ball.radius;
      pm.carry_speed = params_.play.placement_speed;
      pm.release_distance = params_.play.placement_release;
      pm.back_off = params_.play.placement_back_off;
      return place_ball(r, ball, *spot, pm);
    }
  }
  if (r.id == keeper_) return keeper(r, ball);
  // Everyone else holds its place, or steps straight out, away from the ball and its way
  // to the spot (not across them toward a formation spot, in the placer's way).
  RobotCommand c = keep_clear(r, r.pos, ball, kPlacementClearance);
  if (spot) c.target_pos = clear_of_placement(c.target_pos, ball, *spot, kPlacementClearance);
  return c;
}

std::vector<std::pair<RobotId, RobotCommand>> TeamController::control(const world::WorldFrame& f,
                                                                      const MatchReferee& referee,
                                                                      double t) {
  std::vector<std::pair<RobotId, RobotCommand>> out;
  if (!f.ball) return out;
  follow_sides(referee.state());
  const Eigen::Vector2d ball = f.ball->pos;
  const auto mine = f.team(team_);
  const MatchPhase phase = referee.phase();
  if (phase == MatchPhase::kHalt) {  // HALT: everyone stands still
    for (const auto* r : mine) {
      RobotCommand c;
      c.target_pos = r->pos;
      c.target_heading = r->heading;
      c.label = "halt";
      out.emplace_back(RobotId{team_, r->id}, c);
    }
    return out;
  }
  const bool ours = referee.restart_team() && *referee.restart_team() == team_;

  // The carrier: the field player closest to the ball; the keeper when the ball is in
  // front of its own goal and it is closer. The carrier of the last step stays carrier
  // unless another is clearly closer, so two teammates at the ball do not take turns.
  const world::RobotState* carrier = nullptr;
  double best = 1e9;
  // In front of the own goal: the own defence area's extent (division B's is 1 x 2 m).
  const bool keeper_zone =
      std::abs(ball.x() + side_ * field_.length / 2) < field_.penalty_area_depth &&
      std::abs(ball.y()) < field_.penalty_area_width / 2;
  for (const auto* r : mine) {
    if (r->id == keeper_ && !keeper_zone) continue;
    const double d = (r->pos - ball).norm() -
                     (last_carrier_ && *last_carrier_ == r->id ? params_.carrier_hysteresis : 0.0);
    if (d < best) {
      best = d;
      carrier = r;
    }
  }
  last_carrier_ = carrier ? std::optional<std::uint32_t>(carrier->id) : std::nullopt;
  // The opponents hold the ball: a new spell draws whether we press it.
  const auto holder =
      phase == MatchPhase::kRunning ? opponent_holder(f, team_, params_.play) : std::nullopt;
  const std::optional<std::uint32_t> spell =
      holder ? std::optional<std::uint32_t>((*holder)->id) : std::nullopt;
  if (spell && spell != opponent_spell_) {
    pressing_ = press_rng_.uniform(0.0, 1.0) < params_.play.press_rate;
    tackling_ = press_rng_.uniform(0.0, 1.0) < params_.play.tackle_rate;
    spell_start_ = t;
  }
  opponent_spell_ = spell;
  std::vector<std::pair<std::uint32_t, Eigen::Vector2d>> marks;
  if (holder && params_.play.marking) {
    std::vector<std::uint32_t> markers;
    for (const auto* r : mine) {
      if (r->id != keeper_ && !(carrier && r->id == carrier->id)) markers.push_back(r->id);
    }
    marks = marking_spots(f, team_, markers, (*holder)->id, params_.play, layout_.opponent_keeper);
  }
  // The opponents' free kick: the ball is in play once it has moved.
  const auto cmd = referee.state().command;
  const bool their_free_kick =
      phase == MatchPhase::kRunning && referee.restart_team() && !ours &&
      (cmd == world::Command::kDirectFreeBlue || cmd == world::Command::kDirectFreeYellow);
  if (!their_free_kick) {
    free_kick_spot_.reset();
  } else if (!free_kick_spot_) {
    free_kick_spot_ = ball;
  }
  const bool keep_off =
      free_kick_spot_ && (ball - *free_kick_spot_).norm() < params_.play.free_kick_moved;
  for (const auto* r : mine) add_robot(r->id);
  for (const auto* r : mine) {
    const RobotId ref{team_, r->id};
    RobotCommand c;
    if (phase == MatchPhase::kPlacement) {
      c = placement(*r, ball, referee, ours, mine);
    } else if (phase == MatchPhase::kStop) {
      c = r->id == keeper_ ? keeper(*r, ball) : keep_clear(*r, home(r->id) + 0.3 * ball, ball, 0.6);
    } else if (phase == MatchPhase::kPrepareKickoff) {
      if (ours && carrier && r->id == carrier->id) {
        c = keep_clear(*r, ball - side_ * Eigen::Vector2d(0.25, 0), ball, 0.2);
      } else {
        c = r->id == keeper_ ? keeper(*r, ball) : keep_clear(*r, home(r->id), ball, 0.75);
      }
    } else if (keep_off && r->id != keeper_) {
      c = keep_clear(*r,
                     carrier && r->id == carrier->id
                         ? block_spot(ball, field_.goal_center(-side_), params_.play)
                         : home(r->id) + 0.3 * ball,
                     ball, params_.play.free_kick_distance);
    } else if (holder && defend(f, *r, **holder, t, carrier, marks, c)) {
      // pressing, blocking or marking (set by defend)
    } else if (carrier && r->id == carrier->id) {
      ActorContext ctx{f, *r, field_.goal_center(side_), t, rngs_.at(r->id)};
      c = carriers_.at(r->id)->act(ctx);
    } else if (r->id == keeper_) {
      c = keeper(*r, ball);
    } else {
      ActorContext ctx{f, *r, ball, t, rngs_.at(r->id)};
      c = supporters_.at(r->id)->act(ctx);
      if (c.label.empty()) c.label = "support";
      // Getting open leaves the ball to the carrier (receiving a pass goes to it).
      if (c.label == "get_open" && (c.target_pos - ball).norm() < params_.support_clearance) {
        const Eigen::Vector2d away = c.target_pos - ball;
        c.target_pos =
            ball + (away.norm() > 1e-6 ? away.normalized() : Eigen::Vector2d(-side_, 0)) *
                       params_.support_clearance;
      }
    }
    out.emplace_back(ref, c);
  }
  return out;
}

}  // namespace skillscope::sim
