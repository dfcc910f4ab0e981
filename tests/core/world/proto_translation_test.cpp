// The protobuf-to-domain layer: units, optional fields, geometry variants.
#include "core/common/angles.h"
#include "core/world/proto_translation.h"

#include <gtest/gtest.h>

#include <limits>

#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_legacy_wrapper.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "ssl_vision_wrapper_tracked.pb.h"
#include "tests/support/messages.h"

namespace skillscope::world {
namespace {

TEST(ProtoTranslation, DetectionBecomesMetresAndDropsLowConfidence) {
  auto f =
      testing::make_detection_frame(2, 77, 12.5, {{1500, -250, 0.9f}, {10, 10, 0.05f}},
                                    {{4, 1000, 2000, 3.0, 0.8f}}, {{7, -3000, 0, -1.0, 0.02f}});
  f.mutable_balls(0)->set_z(120);
  f.mutable_balls(0)->set_pixel_x(999);  // never read
  CameraFrame out;
  translate_detection(f, 0.1, out);
  EXPECT_EQ(out.camera_id, 2u);
  EXPECT_EQ(out.frame_number, 77u);
  EXPECT_DOUBLE_EQ(out.t_capture, 12.5);
  ASSERT_EQ(out.balls.size(), 1u);
  EXPECT_NEAR(out.balls[0].pos.x(), 1.5, 1e-9);
  EXPECT_NEAR(out.balls[0].pos.y(), -0.25, 1e-9);
  ASSERT_TRUE(out.balls[0].z.has_value());
  EXPECT_NEAR(*out.balls[0].z, 0.12, 1e-9);
  ASSERT_EQ(out.robots.size(), 1u);  // the blue robot is below the confidence threshold
  EXPECT_EQ(out.robots[0].team, TeamColor::kYellow);
  EXPECT_EQ(out.robots[0].id, 4u);
  EXPECT_NEAR(out.robots[0].pos.y(), 2.0, 1e-9);
  ASSERT_TRUE(out.robots[0].heading.has_value());
  EXPECT_NEAR(*out.robots[0].heading, 3.0, 1e-6);
}

TEST(ProtoTranslation, DetectionRobotWithoutOrientationHasNoHeading) {
  auto f = testing::make_detection_frame(0, 1, 0.0, {}, {}, {{1, 0, 0}});
  f.mutable_robots_blue(0)->clear_orientation();
  CameraFrame out;
  translate_detection(f, 0.1, out);
  ASSERT_EQ(out.robots.size(), 1u);
  EXPECT_FALSE(out.robots[0].heading.has_value());
}

TEST(ProtoTranslation, CurrentGeometryWithPenaltyAreaFields) {
  auto w = testing::make_geometry(12000, 9000, 1800);
  auto* f = w.mutable_geometry()->mutable_field();
  f->set_penalty_area_depth(1800);
  f->set_penalty_area_width(3600);
  f->set_center_circle_radius(500);
  f->set_max_robot_radius(90);
  const FieldGeometry g = translate_geometry(*f);
  EXPECT_DOUBLE_EQ(g.length, 12.0);
  EXPECT_DOUBLE_EQ(g.width, 9.0);
  EXPECT_DOUBLE_EQ(g.goal_width, 1.8);
  EXPECT_DOUBLE_EQ(g.goal_depth, 0.18);
  EXPECT_DOUBLE_EQ(g.boundary_width, 0.3);
  EXPECT_EQ(g.defense_shape, FieldGeometry::DefenseShape::kRectangle);
  EXPECT_DOUBLE_EQ(g.penalty_area_depth, 1.8);
  EXPECT_DOUBLE_EQ(g.penalty_area_width, 3.6);
  EXPECT_DOUBLE_EQ(g.max_robot_radius, 0.09);
  EXPECT_TRUE(g.from_packet);
  EXPECT_EQ(g.origin, FieldGeometry::Origin::kPacket);
}

TEST(ProtoTranslation, CurrentGeometryTakesQuarterCirclesFromArcs) {
  auto w = testing::make_geometry(9000, 6000, 1000);
  auto* f = w.mutable_geometry()->mutable_field();
  auto* arc = f->add_field_arcs();
  arc->set_name("LeftFieldLeftPenaltyArc");
  arc->mutable_center()->set_x(-4500);
  arc->mutable_center()->set_y(250);
  arc->set_radius(1000);
  arc->set_a1(1.57f);
  arc->set_a2(3.14f);
  arc->set_thickness(10);
  auto* line = f->add_field_lines();
  line->set_name("LeftPenaltyStretch");
  line->mutable_p1()->set_x(-3500);
  line->mutable_p1()->set_y(-250);
  line->mutable_p2()->set_x(-3500);
  line->mutable_p2()->set_y(250);
  line->set_thickness(10);
  const FieldGeometry g = translate_geometry(*f);
  EXPECT_EQ(g.defense_shape, FieldGeometry::DefenseShape::kQuarterCircles);
  EXPECT_DOUBLE_EQ(g.defense_radius, 1.0);
  EXPECT_DOUBLE_EQ(g.defense_stretch, 0.5);
}

TEST(ProtoTranslation, CurrentGeometryTakesRectangleFromPenaltySideLines) {
  auto w = testing::make_geometry(9000, 6000, 1000);
  auto* f = w.mutable_geometry()->mutable_field();
  auto* line = f->add_field_lines();
  line->set_name("LeftFieldLeftPenaltyStretch");
  line->mutable_p1()->set_x(-4500);
  line->mutable_p1()->set_y(-1000);
  line->mutable_p2()->set_x(-3500);
  line->mutable_p2()->set_y(-1000);
  line->set_thickness(10);
  const FieldGeometry g = translate_geometry(*f);
  EXPECT_EQ(g.defense_shape, FieldGeometry::DefenseShape::kRectangle);
  EXPECT_DOUBLE_EQ(g.penalty_area_depth, 1.0);
  EXPECT_DOUBLE_EQ(g.penalty_area_width, 2.0);
}

TEST(ProtoTranslation, LegacyGeometryHasQuarterCircleDefenceAreas) {
  const auto w = testing::make_legacy_geometry(9000, 6000);
  const FieldGeometry g = translate_legacy_geometry(w.geometry().field());
  EXPECT_DOUBLE_EQ(g.length, 9.0);
  EXPECT_DOUBLE_EQ(g.boundary_width, 0.25);
  EXPECT_EQ(g.defense_shape, FieldGeometry::DefenseShape::kQuarterCircles);
  EXPECT_DOUBLE_EQ(g.defense_radius, 1.0);
  EXPECT_DOUBLE_EQ(g.defense_stretch, 0.5);
  EXPECT_EQ(g.origin, FieldGeometry::Origin::kLegacyPacket);
  // A point 0.9 m in front of the goal centre is inside; 1.1 m is not.
  EXPECT_TRUE(g.in_defense_area({-3.6, 0.0}, -1));
  EXPECT_FALSE(g.in_defense_area({-3.4, 0.0}, -1));
  EXPECT_FALSE(g.in_defense_area({3.6, 0.0}, -1));
}

TEST(FieldGeometryDefaults, DivisionsHaveTheRuleBookSizes) {
  EXPECT_DOUBLE_EQ(FieldGeometry::division_a().length, 12.0);
  EXPECT_DOUBLE_EQ(FieldGeometry::division_a().width, 9.0);
  EXPECT_DOUBLE_EQ(FieldGeometry::division_a().goal_width, 1.8);
  EXPECT_DOUBLE_EQ(FieldGeometry::division_b().length, 9.0);
  EXPECT_DOUBLE_EQ(FieldGeometry::division_b().penalty_area_width, 2.0);
  const auto old = FieldGeometry::division_a_2015();
  EXPECT_DOUBLE_EQ(old.length, 9.0);
  EXPECT_EQ(old.defense_shape, FieldGeometry::DefenseShape::kQuarterCircles);
  EXPECT_FALSE(old.from_packet);
  // Quarter circle: the corner of the bounding box is outside, the stretch edge inside.
  EXPECT_FALSE(old.in_defense_area({3.6, 1.1}, 1));
  EXPECT_TRUE(old.in_defense_area({3.6, 0.25}, 1));
  EXPECT_TRUE(FieldGeometry::division_b().in_defense_area({3.6, 0.9}, 1));
}

TEST(ProtoTranslation, RefereeMessageUnitsTeamsAndEvents) {
  Referee r = testing::make_referee(5'000'000, Referee::NORMAL_SECOND_HALF,
                                    Referee::DIRECT_FREE_BLUE, 9, "Y", "B", 1, 2);
  r.set_blue_team_on_positive_half(true);
  r.mutable_designated_position()->set_x(1000);
  r.mutable_designated_position()->set_y(-500);
  r.mutable_blue()->set_goalkeeper(3);
  auto* e = r.add_game_events();
  e->set_type(GameEvent::BALL_LEFT_FIELD_TOUCH_LINE);
  e->mutable_ball_left_field_touch_line()->set_by_team(YELLOW);
  e->mutable_ball_left_field_touch_line()->set_by_bot(5);
  e->mutable_ball_left_field_touch_line()->mutable_location()->set_x(1.5f);
  e->mutable_ball_left_field_touch_line()->mutable_location()->set_y(-3.0f);
  auto* g = r.add_game_events();
  g->mutable_goal()->set_by_team(BLUE);
  g->mutable_goal()->set_kicking_bot(2);
  const RefereeMessage m = translate_referee(r);
  EXPECT_EQ(m.stage, Stage::kNormalSecondHalf);
  EXPECT_EQ(m.command, Command::kDirectFreeBlue);
  EXPECT_EQ(m.command_counter, 9u);
  EXPECT_EQ(m.packet_timestamp.ns(), 5'000'000'000LL);
  EXPECT_EQ(m.yellow.name, "Y");
  EXPECT_EQ(m.blue.score, 2u);
  EXPECT_EQ(m.blue.goalkeeper, 3u);
  ASSERT_TRUE(m.blue_on_positive_half.has_value());
  EXPECT_TRUE(*m.blue_on_positive_half);
  ASSERT_TRUE(m.designated_position.has_value());
  EXPECT_NEAR(m.designated_position->x(), 1.0, 1e-9);  // mm on the wire
  ASSERT_EQ(m.events.size(), 2u);
  EXPECT_EQ(m.events[0].type, game_event::kBallLeftFieldTouchLine);
  EXPECT_EQ(m.events[0].by_team, 1);
  EXPECT_EQ(m.events[0].by_bot, 5u);
  EXPECT_TRUE(m.events[0].has_location);
  EXPECT_NEAR(m.events[0].y, -3.0, 1e-6);          // metres on the wire
  EXPECT_EQ(m.events[1].type, game_event::kGoal);  // from the oneof when type is unset
  EXPECT_EQ(m.events[1].by_team, 2);
  EXPECT_EQ(m.events[1].kicking_bot, 2u);
}

TEST(ProtoTranslation, NoProgressEventKeepsItsTypeAndLocation) {
  Referee r = testing::make_referee(1'000'000, Referee::NORMAL_FIRST_HALF, Referee::STOP, 1, "Y",
                                    "B", 0, 0);
  auto* g = r.add_game_events();  // type unset: taken from the oneof
  g->mutable_no_progress_in_game()->mutable_location()->set_x(0.5f);
  g->mutable_no_progress_in_game()->mutable_location()->set_y(-1.25f);
  const RefereeMessage m = translate_referee(r);
  ASSERT_EQ(m.events.size(), 1u);
  EXPECT_EQ(m.events[0].type, game_event::kNoProgressInGame);
  EXPECT_TRUE(m.events[0].has_location);
  EXPECT_NEAR(m.events[0].x, 0.5, 1e-6);
  EXPECT_NEAR(m.events[0].y, -1.25, 1e-6);
}

TEST(ProtoTranslation, TrackedFrameIsAlreadyInMetres) {
  TrackerWrapperPacket t = testing::make_tracker("u-1", "TIGERs", 3, 42.0);
  auto* f = t.mutable_tracked_frame();
  auto* b = f->add_balls();
  b->mutable_pos()->set_x(1.0f);
  b->mutable_pos()->set_y(-2.0f);
  b->mutable_pos()->set_z(0.1f);
  b->set_visibility(0.2f);
  auto* b2 = f->add_balls();
  b2->mutable_pos()->set_x(3.0f);
  b2->mutable_pos()->set_y(0.0f);
  b2->mutable_pos()->set_z(0.0f);
  b2->set_visibility(0.9f);
  for (auto [team, id] : {std::pair{BLUE, 2u}, std::pair{YELLOW, 4u}}) {
    auto* r = f->add_robots();
    r->mutable_robot_id()->set_id(id);
    r->mutable_robot_id()->set_team(team);
    r->mutable_pos()->set_x(0.5f);
    r->mutable_pos()->set_y(0.25f);
    r->set_orientation(4.0f);  // wrapped to (-pi, pi]
  }
  const TrackedSnapshot s = translate_tracked(t);
  EXPECT_EQ(s.uuid, "u-1");
  EXPECT_EQ(s.source_name, "TIGERs");
  EXPECT_DOUBLE_EQ(s.timestamp, 42.0);
  ASSERT_TRUE(s.ball.has_value());
  EXPECT_NEAR(s.ball->pos.x(), 3.0, 1e-6);  // the most visible ball
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].team, TeamColor::kYellow);  // sorted by (team, id)
  EXPECT_NEAR(s.robots[0].pos.x(), 0.5, 1e-6);
  EXPECT_NEAR(s.robots[0].heading, 4.0 - 2 * kPi, 1e-6);
}

TEST(ProtoTranslation, RefereeMicrosecondTimesBeyondInt64NanosecondsSaturate) {
  Referee r;
  r.set_stage(Referee::NORMAL_FIRST_HALF);
  r.set_command(Referee::HALT);
  r.set_command_counter(1);
  r.set_command_timestamp(std::numeric_limits<std::uint64_t>::max());
  r.set_packet_timestamp(9'300'000'000'000'000ull);  // just past INT64_MAX / 1000
  const RefereeMessage m = translate_referee(r);
  EXPECT_EQ(m.command_timestamp.ns(), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(m.packet_timestamp.ns(), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(timestamp_from_us(1'600'000'000'000'000ull).ns(), 1'600'000'000'000'000'000);
}

}  // namespace
}  // namespace skillscope::world
