// skills::run_decisions rendered by analyzers/report/decision_format.h: the same bytes for
// every run, job count and chunking, and windows and team filters that slice them.
#include <gtest/gtest.h>

#include <sstream>

#include "core/common/angles.h"
#include "analyzers/report/decision_format.h"
#include "core/skills/decision_run.h"
#include "tests/support/random_frames.h"
#include "tests/support/scripted_scene.h"

namespace skillscope::skills {
namespace {

using analyzers::DecisionFormat;
using analyzers::write_decision;
using analyzers::write_decision_header;
using world::TeamColor;

// A scripted attack: yellow 0 dribbles forward while blue 1 closes in, then passes.
std::vector<world::WorldFrame> scripted_attack() {
  skillscope::testing::ScriptedScene scene(60);
  scene.add(TeamColor::kYellow, 0, {-2.0, 0.0}, 0.0);
  scene.add(TeamColor::kYellow, 1, {1.0, 1.5}, 0.0);
  scene.add(TeamColor::kYellow, 2, {1.5, -1.8}, 0.0);
  scene.add(TeamColor::kBlue, 0, {4.3, 0.0}, kPi);
  scene.add(TeamColor::kBlue, 1, {1.0, 0.2}, kPi);
  scene.add(TeamColor::kBlue, 2, {0.0, -1.0}, kPi);
  scene.attach(TeamColor::kYellow, 0);
  std::vector<world::WorldFrame> frames;
  scene.run(6.0, frames, [](skillscope::testing::ScriptedScene& s, double t) {
    auto& rho = s.robot(TeamColor::kYellow, 0);
    rho.vel = {0.6, 0.1 * std::sin(t)};
    rho.heading = 0.4 * std::sin(0.8 * t);
    auto& opp = s.robot(TeamColor::kBlue, 1);
    opp.vel = (rho.pos - opp.pos).normalized() * 0.5;
  });
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i].index = i;
  return frames;
}

std::string render(const std::vector<world::WorldFrame>& frames, const SkillsConfig& cfg,
                   DecisionRunOptions opt, DecisionFormat format = DecisionFormat::kCsv,
                   DecisionRunStats* stats_out = nullptr) {
  std::size_t next = 0;
  FrameSource source = [&](world::WorldFrame& out) {
    if (next >= frames.size()) return false;
    out = frames[next++];
    return true;
  };
  std::ostringstream os;
  write_decision_header(os, format, "h");
  const auto stats = run_decisions(source, PlannerTargets(), cfg, opt, [&](const DecisionRow& r) {
    write_decision(os, format, r, "h");
  });
  if (stats_out) *stats_out = stats;
  return os.str();
}

SkillsConfig small_chunks() {
  SkillsConfig cfg = SkillsConfig::defaults();
  cfg.chunk_frames = 37;
  return cfg;
}

TEST(DecisionRun, EveryCarrierFrameGetsADecisionInFrameOrder) {
  const auto frames = scripted_attack();
  DecisionRunStats stats;
  const std::string out = render(frames, small_chunks(), {}, DecisionFormat::kCsv, &stats);
  EXPECT_EQ(stats.frames, frames.size());
  EXPECT_GT(stats.carrier_frames, frames.size() / 2);
  EXPECT_EQ(stats.rows, stats.carrier_frames);  // the planner always has a target
  std::istringstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("frame,t,team,robot", 0), 0u);
  long previous = -1, rows = 0;
  std::string previous_team;
  while (std::getline(in, line)) {
    const long frame = std::stol(line.substr(0, line.find(',')));
    const std::string team = line.substr(line.find(',', line.find(',') + 1) + 1, 4);
    // Frame order; within a frame, yellow's carrier before blue's.
    EXPECT_TRUE(frame > previous ||
                (frame == previous && previous_team == "yell" && team == "blue"))
        << line;
    previous = frame;
    previous_team = team;
    ++rows;
  }
  EXPECT_EQ(static_cast<std::uint64_t>(rows), stats.rows);
}

TEST(DecisionRun, TwoRunsGiveIdenticalBytes) {
  const auto frames = scripted_attack();
  EXPECT_EQ(render(frames, small_chunks(), {}), render(frames, small_chunks(), {}));
}

TEST(DecisionRun, OutputDoesNotDependOnTheNumberOfJobs) {
  std::vector<world::WorldFrame> frames = scripted_attack();
  const SkillsConfig cfg = small_chunks();
  // Random pressing frames too, so that D_M (and its ERRT cache) runs often.
  for (std::uint64_t i = 0; i < 200; ++i) {
    frames.push_back(testing::random_match_frame(i, cfg, frames.size()));
  }
  DecisionRunOptions one, two, three;
  two.jobs = 2;
  three.jobs = 3;
  const std::string a = render(frames, cfg, one, DecisionFormat::kJson);
  EXPECT_NE(a.find("\"skill\":\"DM\""), std::string::npos);
  EXPECT_EQ(a, render(frames, cfg, two, DecisionFormat::kJson));
  EXPECT_EQ(a, render(frames, cfg, three, DecisionFormat::kJson));
}

TEST(DecisionRun, WindowSelectsASliceOfTheFullOutput) {
  const auto frames = scripted_attack();
  const SkillsConfig cfg = small_chunks();
  const std::string full = render(frames, cfg, {}, DecisionFormat::kJson);
  DecisionRunOptions w;
  w.from_s = 2.0;
  w.to_s = 3.5;
  const std::string part = render(frames, cfg, w, DecisionFormat::kJson);
  ASSERT_FALSE(part.empty());
  EXPECT_NE(full.find(part), std::string::npos);
  EXPECT_LT(part.size(), full.size() / 2);
}

TEST(DecisionRun, TeamFilterKeepsExactlyThatTeamsRows) {
  const auto frames = scripted_attack();
  const SkillsConfig cfg = small_chunks();
  auto lines_of = [](const std::string& text, const std::string& needle) {
    std::istringstream in(text);
    std::string line, out;
    while (std::getline(in, line)) {
      if (line.find(needle) != std::string::npos) out += line + "\n";
    }
    return out;
  };
  const std::string full = render(frames, cfg, {}, DecisionFormat::kJson);
  for (TeamColor team : {TeamColor::kYellow, TeamColor::kBlue}) {
    DecisionRunOptions opt;
    opt.team = team;
    const std::string only = render(frames, cfg, opt, DecisionFormat::kJson);
    const std::string tag = std::string("\"team\":\"") + world::team_name(team) + "\"";
    EXPECT_EQ(only, lines_of(full, tag));
    EXPECT_FALSE(only.empty());
  }
}

// One frame, rendered as JSON Lines.
std::string render_one(const world::WorldFrame& frame) {
  return render({frame}, SkillsConfig::defaults(), {}, DecisionFormat::kJson);
}

TEST(DecisionRun, ARobotApproachingAFreeBallGetsARowForAlignNotDribbling) {
  // Yellow 3 drives at a free ball 0.25 m ahead; nobody else near.
  const auto f = testing::FrameBuilder({1.0, 0.5}, 7)
                     .yellow(3, {0.75, 0.5}, 0.0)
                     .blue(1, {-2.0, -1.0})
                     .build();
  const std::string out = render_one(f);
  EXPECT_NE(out.find("\"team\":\"yellow\",\"robot\":3,\"claim\":\"approaches\""), std::string::npos)
      << out;
  EXPECT_NE(out.find("\"skill\":\"AnotD\""), std::string::npos) << out;
  EXPECT_EQ(out.find("\"team\":\"blue\""), std::string::npos) << out;  // blue 1 is too far
}

TEST(DecisionRun, ARobotApproachingABallAnOpponentComesForGetsARowForDribblingRotate) {
  // Yellow 3 drives at a free ball from 0.25 m, with an open teammate ahead; blue 1 comes
  // at the ball from the side, 0.3 m away: a threat (eq. (2)) to yellow's carrier.
  const auto f = testing::FrameBuilder({0, 0}, 7)
                     .yellow(3, {-0.25, 0}, 0.0)
                     .yellow(4, {2.5, 0})
                     .blue(1, {-0.05, -0.3}, 1.5708)
                     .build();
  const std::string out = render_one(f);
  const auto yellow = out.find("\"team\":\"yellow\",\"robot\":3,\"claim\":\"approaches\"");
  ASSERT_NE(yellow, std::string::npos) << out;
  const std::string row = out.substr(yellow, out.find('\n', yellow) - yellow);
  EXPECT_NE(row.find("\"P\":true"), std::string::npos) << row;
  EXPECT_NE(row.find("\"skill\":\"DR\""), std::string::npos) << row;
  EXPECT_NE(out.find("\"team\":\"blue\",\"robot\":1,\"claim\":\"approaches\""), std::string::npos)
      << out;
}

TEST(DecisionRun, AFastBallWithinReachGivesNoRow) {
  auto f = testing::FrameBuilder({1.0, 0.5}, 7).yellow(3, {0.75, 0.5}, 0.0).build();
  f.ball->vel = {3.0, 0.0};  // a pass going past
  EXPECT_EQ(render_one(f), "");
}

}  // namespace
}  // namespace skillscope::skills
