// `skillscope sim match --duration SEC --seed S -o OUT.log[.gz] --truth OUT.truth.json`:
// a simulated match with both teams on the SDA, recorded with its ground truth.
// `--yellow-config A.pbtxt --blue-config B.pbtxt`: each team plays the skills part of its
// own file (the simulator's part stays --config's, but for that team's
// sim.match.<team>_play when its file sets it). `--division A` plays on division A's
// 12 x 9 m field with up to 11 robots a side (`--robots`) under 8 cameras (`--cameras 4`
// for the older four-camera setup); B, the default, is 9 x 6 m, up to 6 a side, 4 cameras.
// `--half-duration SEC`: halves of SEC (half time comes within the match).
#include <iostream>

#include "app/commands/commands.h"
#include "app/commands/option_checks.h"
#include "app/commands/sim_run_config.h"
#include "core/sim/match/match_runner.h"

namespace skillscope::app {

void add_sim_match_command(CLI::App& sim, int& exit_code) {
  auto* cmd = sim.add_subcommand(
      "match", "Simulate a match (both teams on the SDA) and record it with ground truth");
  struct Args {
    double duration = 60;
    std::uint64_t seed = 1;
    int robots = 0;  // 0: the division's full team (11 in A, 6 in B)
    std::string division = "B";
    int cameras = 0;  // 0: the division's usual setup
    double half = 0;  // 0: the config's sim.match.rules.stage_duration
    std::string out, truth, config, yellow_config, blue_config;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--duration", a->duration, "Simulated seconds")->check(finite_range(1.0, 7200.0));
  cmd->add_option("--seed", a->seed, "Seed of every random draw");
  cmd->add_option(
         "--robots", a->robots,
         "Robots per team, robot 0 keeps goal (division A: 1-11, default 11; B: 1-6, default 6)")
      ->check(CLI::Range(1, 11));
  cmd->add_option("--division", a->division, "League division: A (12 x 9 m) or B (9 x 6 m)")
      ->check(CLI::IsMember({"A", "B"}));
  cmd->add_option("--cameras", a->cameras,
                  "Virtual cameras: 4 (2 x 2) or 8 (4 x 2); default 8 in division A, 4 in B")
      ->check(CLI::IsMember({4, 8}));
  cmd->add_option("--half-duration", a->half,
                  "Seconds of a half (default: the config's stage_duration, 300); a match "
                  "longer than one half plays half time, sides switched, and a second half")
      ->check(finite_range(1.0, 7200.0));
  cmd->add_option("-o,--output", a->out, "Log to write (gzip when it ends in .gz)")->required();
  cmd->add_option("--truth", a->truth, "Ground-truth JSON to write")->required();
  cmd->add_option(
      "--config", a->config,
      "Configuration (.pbtxt): its skills part drives the robots, its sim part the simulator");
  cmd->add_option("--yellow-config", a->yellow_config,
                  "Configuration (.pbtxt) whose skills part (and sim.match.yellow_play, if set) "
                  "drives the yellow team only");
  cmd->add_option("--blue-config", a->blue_config,
                  "Configuration (.pbtxt) whose skills part (and sim.match.blue_play, if set) "
                  "drives the blue team only");
  cmd->callback([a, &exit_code] {
    const auto cfg = load_sim_run_config(a->config, "skillscope sim match");
    if (!cfg) {
      exit_code = kExitFailed;
      return;
    }
    sim::MatchParams p = cfg->sim.match;
    // A team's own file replaces the skills part of --config for that team, and its
    // play when it sets sim.match.<team>_play (a `skillscope fit-play` part).
    auto team_skills = [&](const std::string& path, world::TeamColor color,
                           const char* option) -> std::optional<skills::SkillsConfig> {
      if (path.empty()) return cfg->skills;
      const auto team = load_sim_run_config(path, std::string("skillscope sim match: ") + option);
      if (!team) return std::nullopt;
      const auto& m = team->proto.sim().match();
      if (color == world::TeamColor::kYellow && m.has_yellow_play())
        p.yellow_play = team->sim.match.yellow_play;
      if (color == world::TeamColor::kBlue && m.has_blue_play())
        p.blue_play = team->sim.match.blue_play;
      return team->skills;
    };
    const auto yellow = team_skills(a->yellow_config, world::TeamColor::kYellow, "--yellow-config");
    const auto blue = team_skills(a->blue_config, world::TeamColor::kBlue, "--blue-config");
    if (!yellow || !blue) {
      exit_code = kExitFailed;
      return;
    }
    p.duration = a->duration;
    p.seed = a->seed;
    p.division = a->division == "A" ? sim::Division::kA : sim::Division::kB;
    if (a->robots > sim::max_robots_per_team(p.division)) {
      std::cerr << "skillscope sim match: --robots: a division " << a->division
                << " team has at most " << sim::max_robots_per_team(p.division) << " robots\n";
      exit_code = kExitUsage;
      return;
    }
    if (a->half > 0) p.rules.stage_duration = a->half;
    p.robots_per_team = a->robots ? a->robots : sim::max_robots_per_team(p.division);
    p.field = sim::division_field(p.division);
    p.recorder.cameras.count = a->cameras ? a->cameras : (p.division == sim::Division::kA ? 8 : 4);
    auto r = sim::run_match(p, *yellow, *blue, a->out, a->truth);
    if (!r) {
      std::cerr << "skillscope sim match: " << r.error().to_string() << "\n";
      exit_code = kExitFailed;
      return;
    }
    std::cout << a->out << ": " << a->duration << " s, score yellow " << r->yellow_goals << " - "
              << r->blue_goals << " blue; " << r->kicks << " kicks (" << r->completed
              << " completed, " << r->intercepted << " intercepted, " << r->outs << " out), "
              << r->steals << " steals\n";
    exit_code = kExitOk;
  });
}

}  // namespace skillscope::app
