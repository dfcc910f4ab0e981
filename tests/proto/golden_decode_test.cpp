// Hand-encoded wire bytes decode to the expected fields: proof of wire compatibility.
#include <gtest/gtest.h>

#include <string>

#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_legacy_wrapper.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "ssl_vision_wrapper_tracked.pb.h"

namespace {

std::string hex(const std::string& h) {
  std::string out;
  std::string digits;
  for (char c : h)
    if (c != ' ') digits += c;
  for (std::size_t i = 0; i + 1 < digits.size(); i += 2) {
    out += static_cast<char>(std::stoi(digits.substr(i, 2), nullptr, 16));
  }
  return out;
}

TEST(GoldenDecode, CurrentVisionWrapperDecodesDetectionFrameAndBall) {
  const std::string ball = "0d 0000803f 1d 0000c842 25 000048c2 35 00000000 3d 00000000";
  const std::string frame = "08 07 11 000000000000f83f 19 000000000000f83f 20 02 2a 19 " + ball;
  SSL_WrapperPacket w;
  ASSERT_TRUE(w.ParseFromString(hex("0a 31 " + frame)));
  ASSERT_TRUE(w.has_detection());
  const auto& d = w.detection();
  EXPECT_EQ(d.frame_number(), 7u);
  EXPECT_DOUBLE_EQ(d.t_capture(), 1.5);
  EXPECT_EQ(d.camera_id(), 2u);
  ASSERT_EQ(d.balls_size(), 1);
  EXPECT_FLOAT_EQ(d.balls(0).confidence(), 1.0f);
  EXPECT_FLOAT_EQ(d.balls(0).x(), 100.0f);
  EXPECT_FLOAT_EQ(d.balls(0).y(), -50.0f);
  EXPECT_FALSE(w.has_geometry());
}

TEST(GoldenDecode, LegacyWrapperDecodesLegacyGeometry) {
  const std::string field =
      "08 0a 10 a846 18 f02e 20 fa01 28 a903 30 e807 38 b401 40 14 48 f403 50 e807 58 f403 "
      "60 c801 68 e807 70 9003";
  RoboCup2014Legacy::Wrapper::SSL_WrapperPacket w;
  ASSERT_TRUE(w.ParseFromString(hex("12 2a 0a 28 " + field)));
  ASSERT_TRUE(w.has_geometry());
  const auto& f = w.geometry().field();
  EXPECT_EQ(f.line_width(), 10);
  EXPECT_EQ(f.field_length(), 9000);
  EXPECT_EQ(f.field_width(), 6000);
  EXPECT_EQ(f.referee_width(), 425);
  EXPECT_EQ(f.goal_width(), 1000);
  EXPECT_EQ(f.defense_radius(), 1000);
  EXPECT_EQ(f.defense_stretch(), 500);
  EXPECT_EQ(f.penalty_line_from_spot_dist(), 400);
}

TEST(GoldenDecode, RefereeDecodesCommandStageTeamsAndSignedStageTime) {
  const std::string yellow = "0a 01 59 10 02 18 00 28 01 30 04 38 ac02 40 03";
  const std::string blue = "0a 01 42 10 00 18 00 28 01 30 04 38 ac02 40 03";
  Referee r;
  ASSERT_TRUE(r.ParseFromString(hex("08 e807 10 01 18 13 20 02 28 05 30 8407 3a 10 " + yellow +
                                    " 42 10 " + blue + " 50 01")));
  EXPECT_EQ(r.packet_timestamp(), 1000u);
  EXPECT_EQ(r.stage(), Referee::NORMAL_FIRST_HALF);
  EXPECT_EQ(r.stage_time_left(), -10);
  EXPECT_EQ(r.command(), Referee::NORMAL_START);
  EXPECT_EQ(r.command_counter(), 5u);
  EXPECT_EQ(r.command_timestamp(), 900u);
  EXPECT_EQ(r.yellow().name(), "Y");
  EXPECT_EQ(r.yellow().score(), 2u);
  EXPECT_EQ(r.yellow().timeout_time(), 300u);
  EXPECT_EQ(r.yellow().goalkeeper(), 3u);
  EXPECT_EQ(r.blue().name(), "B");
  EXPECT_TRUE(r.blue_team_on_positive_half());
}

TEST(GoldenDecode, TrackerWrapperDecodesRobotWithTeamAndPosition) {
  const std::string robot = "0a 04 0805 1002 12 0a 0d 0000803f 15 000000bf 1d 00000000";
  const std::string frame = "08 03 11 0000000000000040 22 17 " + robot;
  TrackerWrapperPacket t;
  ASSERT_TRUE(t.ParseFromString(hex("0a 02 7531 12 01 74 1a 24 " + frame)));
  EXPECT_EQ(t.uuid(), "u1");
  EXPECT_EQ(t.source_name(), "t");
  const auto& f = t.tracked_frame();
  EXPECT_EQ(f.frame_number(), 3u);
  EXPECT_DOUBLE_EQ(f.timestamp(), 2.0);
  ASSERT_EQ(f.robots_size(), 1);
  EXPECT_EQ(f.robots(0).robot_id().id(), 5u);
  EXPECT_EQ(f.robots(0).robot_id().team(), BLUE);
  EXPECT_FLOAT_EQ(f.robots(0).pos().x(), 1.0f);
  EXPECT_FLOAT_EQ(f.robots(0).pos().y(), -0.5f);
}

TEST(GoldenDecode, GameEventGoalDecodesInsideReferee) {
  // game_events (16): type GOAL (40 = 8), goal (8) { by_team BLUE, kicking_bot 4 }
  const std::string ev = "c0 02 08 42 04 08 02 10 04";
  Referee r;
  const std::string team = "0a 00 10 00 18 00 28 00 30 00 38 00 40 00";
  ASSERT_TRUE(r.ParsePartialFromString(
      hex("08 01 10 01 20 01 28 01 30 01 3a 0e " + team + " 42 0e " + team + " 82 01 09 " + ev)));
  ASSERT_EQ(r.game_events_size(), 1);
  EXPECT_EQ(r.game_events(0).type(), GameEvent::GOAL);
  ASSERT_TRUE(r.game_events(0).has_goal());
  EXPECT_EQ(r.game_events(0).goal().by_team(), BLUE);
  EXPECT_EQ(r.game_events(0).goal().kicking_bot(), 4u);
}

}  // namespace
