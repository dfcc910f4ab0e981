#include "core/world/proto_translation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include "core/common/angles.h"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_detection.pb.h"
#include "ssl_vision_geometry.pb.h"
#include "ssl_vision_legacy.pb.h"
#include "ssl_vision_wrapper_tracked.pb.h"

namespace skillscope::world {
namespace {

constexpr double kMm = 1e-3;

double mm(double v) { return v * kMm; }

void add_robots(const google::protobuf::RepeatedPtrField<SSL_DetectionRobot>& in, TeamColor team,
                double min_confidence, CameraFrame& out) {
  for (const auto& r : in) {
    if (r.confidence() < min_confidence) continue;
    // Filled in place: a temporary copied in afterwards costs a store-forwarding stall
    // per detection (its optional is written in parts and read back whole).
    RobotDetection& d = out.robots.emplace_back();
    d.team = team;
    d.has_id = r.has_robot_id();
    d.id = r.robot_id();
    d.pos = {mm(r.x()), mm(r.y())};
    if (r.has_orientation()) d.heading = r.orientation();
    d.confidence = r.confidence();
  }
}

bool is_named(std::string_view name, std::string_view what) {
  return name.find(what) != std::string_view::npos;
}

TeamInfo team_info(const Referee::TeamInfo& t) {
  TeamInfo out;
  out.name = t.name();
  out.score = t.score();
  out.goalkeeper = t.goalkeeper();
  out.red_cards = t.red_cards();
  out.yellow_cards = t.yellow_cards();
  out.timeouts = t.timeouts();
  if (t.has_max_allowed_bots()) out.max_allowed_bots = t.max_allowed_bots();
  out.fouls = t.foul_counter();
  out.placement_failures = t.ball_placement_failures();
  return out;
}

template <typename Located>
void set_location(const Located& m, GameEventInfo& e) {
  if (m.has_location()) {
    e.has_location = true;  // game-controller geometry is already in metres
    e.x = m.location().x();
    e.y = m.location().y();
  }
}

GameEventInfo to_game_event(const GameEvent& g) {
  GameEventInfo e;
  e.type = g.has_type() ? static_cast<int>(g.type()) : 0;
  e.id = g.id();
  if (g.has_created_timestamp()) {
    e.created = timestamp_from_us(g.created_timestamp());
  }
  auto left_field = [&](const GameEvent::BallLeftField& b, int type) {
    if (e.type == 0) e.type = type;
    e.by_team = static_cast<int>(b.by_team());
    if (b.has_by_bot()) e.by_bot = b.by_bot();
    set_location(b, e);
  };
  auto goal = [&](const GameEvent::Goal& b, int type) {
    if (e.type == 0) e.type = type;
    e.by_team = static_cast<int>(b.by_team());
    if (b.has_kicking_bot()) {
      e.kicking_bot = b.kicking_bot();
      e.by_bot = b.kicking_bot();
    }
    set_location(b, e);
    if (b.has_kick_location())
      e.kick_location = Eigen::Vector2d(b.kick_location().x(), b.kick_location().y());
  };
  switch (g.event_case()) {
    case GameEvent::kBallLeftFieldTouchLine:
      left_field(g.ball_left_field_touch_line(), game_event::kBallLeftFieldTouchLine);
      break;
    case GameEvent::kBallLeftFieldGoalLine:
      left_field(g.ball_left_field_goal_line(), game_event::kBallLeftFieldGoalLine);
      break;
    case GameEvent::kGoal: goal(g.goal(), game_event::kGoal); break;
    case GameEvent::kPossibleGoal: goal(g.possible_goal(), game_event::kPossibleGoal); break;
    case GameEvent::kInvalidGoal: goal(g.invalid_goal(), game_event::kInvalidGoal); break;
    case GameEvent::kNoProgressInGame:
      if (e.type == 0) e.type = game_event::kNoProgressInGame;
      set_location(g.no_progress_in_game(), e);
      break;
    case GameEvent::kPlacementSucceeded:
      if (e.type == 0) e.type = game_event::kPlacementSucceeded;
      e.by_team = static_cast<int>(g.placement_succeeded().by_team());
      break;
    case GameEvent::kPlacementFailed:
      if (e.type == 0) e.type = game_event::kPlacementFailed;
      e.by_team = static_cast<int>(g.placement_failed().by_team());
      break;
    case GameEvent::kBotCrashUnique: {
      const auto& c = g.bot_crash_unique();
      if (e.type == 0) e.type = game_event::kBotCrashUnique;
      e.by_team = static_cast<int>(c.by_team());
      if (c.has_violator()) e.by_bot = c.violator();
      set_location(c, e);
      break;
    }
    case GameEvent::EVENT_NOT_SET: break;
  }
  return e;
}

std::optional<RobotState> tracked_robot(const TrackedRobot& r) {
  if (!r.robot_id().has_team() || r.robot_id().team() == UNKNOWN) return std::nullopt;
  RobotState s;
  s.team = r.robot_id().team() == YELLOW ? TeamColor::kYellow : TeamColor::kBlue;
  s.id = r.robot_id().id();
  s.pos = {r.pos().x(), r.pos().y()};
  s.heading_known = r.has_orientation();
  if (s.heading_known) s.heading = wrap_angle(static_cast<double>(r.orientation()));
  if (r.has_vel()) s.vel = {r.vel().x(), r.vel().y()};
  if (s.heading_known) s.omega = r.vel_angular();
  s.seen = !r.has_visibility() || r.visibility() > 0;
  return s;
}

}  // namespace

Timestamp timestamp_from_us(std::uint64_t us) {
  constexpr std::uint64_t kMaxUs =
      static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max() / 1000);
  if (us > kMaxUs) return Timestamp::from_ns(std::numeric_limits<std::int64_t>::max());
  return Timestamp::from_ns(static_cast<std::int64_t>(us) * 1000);
}

void translate_detection(const SSL_DetectionFrame& in, double min_confidence, CameraFrame& out) {
  out.camera_id = in.camera_id();
  out.frame_number = in.frame_number();
  out.t_capture = in.t_capture();
  out.t_sent = in.t_sent();
  out.balls.clear();
  out.robots.clear();
  // pixel_x / pixel_y are image coordinates and never used: positions come from x, y only.
  for (const auto& b : in.balls()) {
    if (b.confidence() < min_confidence) continue;
    BallDetection& d = out.balls.emplace_back();  // in place, as for robots
    d.pos = {mm(b.x()), mm(b.y())};
    if (b.has_z()) d.z = mm(b.z());
    d.confidence = b.confidence();
  }
  add_robots(in.robots_yellow(), TeamColor::kYellow, min_confidence, out);
  add_robots(in.robots_blue(), TeamColor::kBlue, min_confidence, out);
}

FieldGeometry translate_geometry(const SSL_GeometryFieldSize& in) {
  const bool division_a = in.field_length() > 10500;
  FieldGeometry f = division_a ? FieldGeometry::division_a() : FieldGeometry::division_b();
  f.length = mm(in.field_length());
  f.width = mm(in.field_width());
  f.goal_width = mm(in.goal_width());
  f.goal_depth = mm(in.goal_depth());
  f.boundary_width = mm(in.boundary_width());
  if (in.has_center_circle_radius()) f.center_circle_radius = mm(in.center_circle_radius());
  if (in.has_line_thickness()) f.line_thickness = mm(in.line_thickness());
  if (in.has_ball_radius()) f.ball_radius = mm(in.ball_radius());
  if (in.has_max_robot_radius()) f.max_robot_radius = mm(in.max_robot_radius());

  if (in.has_penalty_area_depth() && in.has_penalty_area_width()) {
    f.defense_shape = FieldGeometry::DefenseShape::kRectangle;
    f.penalty_area_depth = mm(in.penalty_area_depth());
    f.penalty_area_width = mm(in.penalty_area_width());
  } else {
    // Older current-format packets only draw the area: quarter-circle arcs (2016-2017) or
    // the rectangle's side lines (2018 on).
    std::optional<double> arc_radius, stretch, rect_depth, rect_half_width;
    for (const auto& a : in.field_arcs()) {
      if (is_named(a.name(), "PenaltyArc") || is_named(a.name(), "DefenseArc"))
        arc_radius = mm(a.radius());
    }
    for (const auto& l : in.field_lines()) {
      const std::string& n = l.name();
      const bool side_line =
          l.type() == LeftFieldLeftPenaltyStretch || n == "LeftFieldLeftPenaltyStretch";
      if (l.type() == LeftPenaltyStretch || n == "LeftPenaltyStretch") {
        stretch = std::abs(mm(l.p1().y()) - mm(l.p2().y()));
      } else if (side_line) {
        rect_depth = std::abs(mm(l.p1().x()) - mm(l.p2().x()));
        rect_half_width = std::abs(mm(l.p1().y()));
      }
    }
    if (arc_radius) {
      f.defense_shape = FieldGeometry::DefenseShape::kQuarterCircles;
      f.defense_radius = *arc_radius;
      if (stretch) f.defense_stretch = *stretch;
      f.penalty_area_depth = f.defense_radius;
      f.penalty_area_width = 2 * f.defense_radius + f.defense_stretch;
    } else if (rect_depth && rect_half_width) {
      f.defense_shape = FieldGeometry::DefenseShape::kRectangle;
      f.penalty_area_depth = *rect_depth;
      f.penalty_area_width = 2 * *rect_half_width;
    }
  }
  f.from_packet = true;
  f.origin = FieldGeometry::Origin::kPacket;
  return f;
}

FieldGeometry translate_legacy_geometry(
    const RoboCup2014Legacy::Geometry::SSL_GeometryFieldSize& in) {
  FieldGeometry f = FieldGeometry::division_a_2015();
  f.length = mm(in.field_length());
  f.width = mm(in.field_width());
  f.goal_width = mm(in.goal_width());
  f.goal_depth = mm(in.goal_depth());
  f.boundary_width = mm(in.boundary_width());
  f.line_thickness = mm(in.line_width());
  f.center_circle_radius = mm(in.center_circle_radius());
  f.defense_shape = FieldGeometry::DefenseShape::kQuarterCircles;
  f.defense_radius = mm(in.defense_radius());
  f.defense_stretch = mm(in.defense_stretch());
  f.penalty_area_depth = f.defense_radius;
  f.penalty_area_width = 2 * f.defense_radius + f.defense_stretch;
  f.from_packet = true;
  f.origin = FieldGeometry::Origin::kLegacyPacket;
  return f;
}

RefereeMessage translate_referee(const Referee& in) {
  RefereeMessage m;
  m.stage = static_cast<Stage>(in.stage());
  m.command = static_cast<Command>(in.command());
  m.command_counter = in.command_counter();
  m.command_timestamp = timestamp_from_us(in.command_timestamp());
  m.packet_timestamp = timestamp_from_us(in.packet_timestamp());
  if (in.has_stage_time_left()) m.stage_time_left_us = in.stage_time_left();
  if (in.has_next_command()) m.next_command = static_cast<Command>(in.next_command());
  m.yellow = team_info(in.yellow());
  m.blue = team_info(in.blue());
  if (in.has_blue_team_on_positive_half())
    m.blue_on_positive_half = in.blue_team_on_positive_half();
  if (in.has_designated_position()) {
    m.designated_position =
        Eigen::Vector2d(mm(in.designated_position().x()), mm(in.designated_position().y()));
  }
  m.events.reserve(static_cast<std::size_t>(in.game_events_size()));
  for (const auto& g : in.game_events()) m.events.push_back(to_game_event(g));
  return m;
}

TrackedSnapshot translate_tracked(const TrackerWrapperPacket& in) {
  TrackedSnapshot s;
  s.uuid = in.uuid();
  s.source_name = in.source_name();
  const auto& f = in.tracked_frame();
  s.frame_number = f.frame_number();
  s.timestamp = f.timestamp();
  const TrackedBall* best = nullptr;
  for (const auto& b : f.balls()) {
    if (best == nullptr || b.visibility() > best->visibility()) best = &b;
  }
  if (best != nullptr) {
    BallState b;
    b.pos = {best->pos().x(), best->pos().y()};
    b.z = best->pos().z();
    if (best->has_vel()) b.vel = {best->vel().x(), best->vel().y()};
    b.seen = !best->has_visibility() || best->visibility() > 0;
    s.ball = b;
  }
  for (const auto& r : f.robots()) {
    if (auto st = tracked_robot(r)) s.robots.push_back(*st);
  }
  const auto key = [](const RobotState& r) { return r.robot_id(); };
  std::stable_sort(s.robots.begin(), s.robots.end(),
                   [&](const RobotState& a, const RobotState& b) { return key(a) < key(b); });
  // A robot listed twice keeps its first entry.
  s.robots.erase(
      std::unique(s.robots.begin(), s.robots.end(),
                  [&](const RobotState& a, const RobotState& b) { return key(a) == key(b); }),
      s.robots.end());
  return s;
}

}  // namespace skillscope::world
