// The fit against the play that was played: a simulated match between two known team
// plays, fitted end to end (log reading, the analyzers, the fit, the config part), each
// written parameter within the tolerance docs/analyzers.md states.
#include <gtest/gtest.h>

#include <fstream>

#include "analyzers/fit_play/fit_format.h"
#include "analyzers/fit_play/fit_logs.h"
#include "core/config/project_config.h"
#include "core/sim/match/match_runner.h"
#include "core/sim/sim_config_io.h"
#include "tests/support/temp_dir.h"

namespace skillscope::analyzers::fit_play {
namespace {

using world::TeamColor;

struct Played {
  double block_distance, mark_distance, max_speed, max_accel;
  bool marking;
};

void expect_within(const TeamFit& f, const std::string& field, double truth, double tol) {
  const ParamFit* p = f.find(field);
  ASSERT_TRUE(p) << field;
  if (!p->value) return;  // left out (the table says why); what is written must be right
  EXPECT_NEAR(*p->value, truth, tol) << world::team_name(f.team) << " " << field << ": " << p->note;
}

TEST(FitMatch, TheFittedPlayOfEachTeamIsWithinToleranceOfThePlayThatPlayed) {
  testing::TempDir dir;
  // As `sim match --duration 300 --seed 101` with these plays (the defaults from the config).
  auto settings = sim::sim_settings_from(config::SimConfig(), "defaults");
  ASSERT_TRUE(settings);
  sim::MatchParams mp = settings->match;
  mp.duration = 300;
  mp.seed = 101;  // a development seed (docs/analyzers.md)
  // Yellow presses close and marks far, slower and gentler; blue sits back, marks nobody,
  // slower still but quick to accelerate.
  mp.yellow_play.press_rate = 0.9;
  mp.yellow_play.press_distance = 0.3;
  mp.yellow_play.tackle_rate = 0.8;
  mp.yellow_play.tackle_delay = 0.5;
  mp.yellow_play.block_distance = 1.0;
  mp.yellow_play.mark_distance = 0.6;
  mp.yellow_play.free_kick_distance = 0.8;
  mp.yellow_play.max_speed = 2.5;
  mp.yellow_play.max_accel = 2.5;
  mp.blue_play.press_rate = 0.2;
  mp.blue_play.press_distance = 0.6;
  mp.blue_play.block_distance = 1.3;
  mp.blue_play.marking = false;
  mp.blue_play.free_kick_distance = 1.0;
  mp.blue_play.max_speed = 2.0;
  mp.blue_play.max_accel = 4.0;
  const std::string log = dir.file("match.log.gz");
  ASSERT_TRUE(sim::run_match(mp, skills::SkillsConfig::defaults(), log, dir.file("truth.json")));

  FitLogsOptions opt;
  opt.fit.bootstrap = 100;
  auto fits = fit_logs({log}, opt);
  ASSERT_TRUE(fits) << fits.error().to_string();
  ASSERT_EQ(fits->size(), 2u);
  const Played played[2] = {{1.0, 0.6, 2.5, 2.5, true}, {1.3, 0, 2.0, 4.0, false}};
  for (const TeamFit& f : *fits) {
    ASSERT_FALSE(f.problem) << *f.problem;
    const Played& p = played[static_cast<int>(f.team)];
    const ParamFit* marking = f.find("marking");
    ASSERT_TRUE(marking && marking->value);
    EXPECT_EQ(*marking->value > 0.5, p.marking) << world::team_name(f.team);
    expect_within(f, "block_distance", p.block_distance, 0.1);
    if (p.marking) expect_within(f, "mark_distance", p.mark_distance, 0.1);
    ASSERT_TRUE(f.find("max_speed")->value);
    ASSERT_TRUE(f.find("max_accel")->value);
    expect_within(f, "max_speed", p.max_speed, 0.15);
    expect_within(f, "max_accel", p.max_accel, 0.3);
  }
  // Blue sat back at 1.3 m in its free kicks: seen, and written.
  EXPECT_TRUE((*fits)[1].find("block_distance")->value);

  // The part is a project config that the simulator reads back.
  auto part = to_pbtxt(*fits, log);
  ASSERT_TRUE(part) << part.error().to_string();
  const std::string path = dir.file("fitted.pbtxt");
  { std::ofstream(path) << *part; }
  auto cfg = project::load_project_config(path);
  ASSERT_TRUE(cfg) << cfg.error().to_string() << "\n" << *part;
  ASSERT_TRUE(cfg->sim.match.blue_play.max_speed);
  EXPECT_NEAR(*cfg->sim.match.blue_play.max_speed, 2.0, 0.15);
  EXPECT_FALSE(cfg->sim.match.blue_play.marking);
}

}  // namespace
}  // namespace skillscope::analyzers::fit_play
