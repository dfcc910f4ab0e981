// The referee stream of a simulated match carries what a game controller fills: every
// message has the packet and command timestamps, the stage time left and the side blue
// defends; every STOP names the command that follows and carries the game event that
// caused it (ball out of the field, goal, no progress); a ball placement names its
// designated position and ends in PLACEMENT_SUCCEEDED or _FAILED; crashes are fouls.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/log/log_format.h"
#include "core/log/log_reader.h"
#include "core/sim/match/match_referee.h"
#include "core/sim/match/match_runner.h"
#include "core/sim/referee_message.h"
#include "ssl_gc_referee_message.pb.h"
#include "tests/support/temp_dir.h"

namespace skillscope::sim {
namespace {

std::vector<Referee> referee_messages(const std::string& path) {
  std::vector<Referee> out;
  auto reader = log::LogReader::open(path);
  EXPECT_TRUE(reader.ok());
  if (!reader.ok()) return out;
  while (auto rec = reader->next()) {
    if (rec->type != static_cast<std::int32_t>(log::MessageType::kRefbox2013)) continue;
    Referee r;
    EXPECT_TRUE(r.ParseFromArray(rec->payload.data(), static_cast<int>(rec->payload.size())));
    out.push_back(r);
  }
  return out;
}

TEST(MatchRefereeStream, EveryMessageHasTheFieldsAGameControllerFills) {
  testing::TempDir dir;
  MatchParams p;
  p.duration = 40;
  p.seed = 3;
  ASSERT_TRUE(
      run_match(p, skills::SkillsConfig::defaults(), dir.file("m.log"), dir.file("m.json")).ok());
  const auto messages = referee_messages(dir.file("m.log"));
  ASSERT_GT(messages.size(), 10u);
  std::int64_t last_left = std::numeric_limits<std::int64_t>::max();
  std::set<int> event_types;
  int stops_after_play = 0, stops_with_event = 0, placements = 0;
  std::uint32_t counter = 0;
  for (const auto& r : messages) {
    EXPECT_TRUE(r.has_packet_timestamp());
    EXPECT_TRUE(r.has_command_timestamp());
    EXPECT_LE(r.command_timestamp(), r.packet_timestamp());
    ASSERT_TRUE(r.has_stage_time_left());
    EXPECT_LE(r.stage_time_left(), last_left);  // counts down
    last_left = r.stage_time_left();
    ASSERT_TRUE(r.has_blue_team_on_positive_half());
    EXPECT_FALSE(r.blue_team_on_positive_half());  // blue defends negative x
    EXPECT_TRUE(r.yellow().has_name() && r.blue().has_name());
    const bool placing = r.command() == Referee::BALL_PLACEMENT_BLUE ||
                         r.command() == Referee::BALL_PLACEMENT_YELLOW;
    const bool waiting = r.command() == Referee::STOP ||
                         r.command() == Referee::PREPARE_KICKOFF_BLUE ||
                         r.command() == Referee::PREPARE_KICKOFF_YELLOW || placing;
    // A placement names where the ball goes, in mm as vision does; nothing else does.
    EXPECT_EQ(r.has_designated_position(), placing) << r.ShortDebugString();
    if (placing) {
      ++placements;
      EXPECT_LE(std::abs(r.designated_position().x()), 4500.0f);
      EXPECT_LE(std::abs(r.designated_position().y()), 3000.0f);
    }
    // Every STOP but the one that ends the match says what follows it.
    if (waiting && &r != &messages.back()) {
      EXPECT_TRUE(r.has_next_command()) << r.ShortDebugString();
    }
    if (!waiting) {
      EXPECT_FALSE(r.has_next_command()) << r.ShortDebugString();
    }
    if (r.command() == Referee::STOP && r.command_counter() != counter && r.command_counter() > 1) {
      ++stops_after_play;
      if (r.game_events_size() > 0) ++stops_with_event;
    }
    counter = r.command_counter();
    for (const auto& e : r.game_events()) {
      event_types.insert(e.type());
      EXPECT_TRUE(e.has_created_timestamp());
      if (e.has_placement_succeeded()) {
        EXPECT_NE(e.placement_succeeded().by_team(), UNKNOWN);
      }
      if (e.has_bot_crash_unique()) {
        EXPECT_NE(e.bot_crash_unique().by_team(), UNKNOWN);
        EXPECT_GE(e.bot_crash_unique().crash_speed(), 1.5f);
      }
    }
  }
  EXPECT_NEAR(static_cast<double>(messages.front().stage_time_left()), 300e6, 1e6);
  ASSERT_GT(stops_after_play, 1);
  // Every STOP that interrupts play (not the last, which ends the match) carries its cause.
  EXPECT_GE(stops_with_event, stops_after_play - 1);
  EXPECT_FALSE(event_types.empty());
  EXPECT_GT(placements, 0);  // the ball left the field and was carried back
}

TEST(MatchRefereeStream, TheStopAfterTheBallLeavesCarriesTheEventAndNamesTheFreeKick) {
  MatchReferee ref(world::FieldGeometry::division_b(), MatchRules{});
  world::BallState ball;
  ref.update(1.0, ball, std::nullopt);
  EXPECT_EQ(ref.state().next_command, world::Command::kNormalStart);  // PREPARE_KICKOFF
  ref.update(3.0, ball, std::nullopt);
  EXPECT_FALSE(ref.state().next_command);  // running
  ball.pos = {1.0, 3.1};
  ref.update(5.0, ball, world::TeamColor::kBlue);
  EXPECT_TRUE(ref.state().new_events.empty());  // the call is on its way
  ref.update(5.3, ball, world::TeamColor::kBlue);
  ASSERT_EQ(ref.state().new_events.size(), 1u);
  const auto& ev = ref.state().new_events[0];
  EXPECT_EQ(ev.type, world::game_event::kBallLeftFieldTouchLine);
  EXPECT_EQ(ev.by_team, 2);  // blue touched last
  EXPECT_NEAR(ev.y, 3.1, 1e-9);
  EXPECT_EQ(ref.state().next_command, world::Command::kDirectFreeYellow);
  ASSERT_TRUE(ref.state().stage_time_left_us);
  EXPECT_EQ(*ref.state().stage_time_left_us, 300'000'000 - 5'300'000);

  GameEventLog log;
  log.update(ref.state());
  log.update(ref.state());  // the same state twice: one event
  const Referee wire = referee_message(ref.state(), Timestamp::from_seconds(5.3),
                                       Timestamp::from_seconds(5.3), log.events());
  ASSERT_EQ(wire.game_events_size(), 1);
  EXPECT_TRUE(wire.game_events(0).has_ball_left_field_touch_line());
  EXPECT_EQ(wire.game_events(0).ball_left_field_touch_line().by_team(), BLUE);
  EXPECT_EQ(wire.next_command(), Referee::DIRECT_FREE_YELLOW);
  EXPECT_EQ(wire.stage_time_left(), 300'000'000 - 5'300'000);

  ref.update(6.9, ball, world::TeamColor::kBlue);  // yellow places the ball
  EXPECT_EQ(ref.state().command, world::Command::kBallPlacementYellow);
  const Referee placing = referee_message(ref.state(), Timestamp::from_seconds(6.9),
                                          Timestamp::from_seconds(6.9), log.events());
  ASSERT_TRUE(placing.has_designated_position());
  EXPECT_FLOAT_EQ(placing.designated_position().x(), 1000.0f);  // mm
  EXPECT_FLOAT_EQ(placing.designated_position().y(), 2800.0f);
  EXPECT_EQ(placing.next_command(), Referee::DIRECT_FREE_YELLOW);
  ball.pos = {1.0, 2.8};
  ref.update(8.0, ball, world::TeamColor::kYellow, 0.3);  // placed
  log.update(ref.state());
  const Referee placed = referee_message(ref.state(), Timestamp::from_seconds(8.0),
                                         Timestamp::from_seconds(8.0), log.events());
  bool succeeded = false;
  for (const auto& e : placed.game_events())
    if (e.has_placement_succeeded()) succeeded = e.placement_succeeded().by_team() == YELLOW;
  EXPECT_TRUE(succeeded);
  ref.update(9.5, ball, world::TeamColor::kYellow, 0.3);  // the free kick: play resumes
  log.update(ref.state());
  EXPECT_EQ(ref.state().command, world::Command::kDirectFreeYellow);
  EXPECT_TRUE(log.events().empty());
}

}  // namespace
}  // namespace skillscope::sim
