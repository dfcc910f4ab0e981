// A simulated match (both teams on the SDA, a referee with restarts), recorded as an SSL
// log with a ground-truth JSON of kicks, pass outcomes, goals, outs and steals.
#pragma once

#include <cstdint>
#include <string>

#include "core/common/result.h"
#include "core/sim/match/match_referee.h"
#include "core/sim/sim_config.h"
#include "core/sim/sim_recorder.h"
#include "core/sim/match/match_truth_params.h"
#include "core/sim/match/team_controller.h"
#include "core/skills/skills_config.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

// The league's two divisions: A plays 12 x 9 m, up to eleven a side, usually under eight
// cameras; B 9 x 6 m, up to six a side, under four.
enum class Division { kA, kB };
world::FieldGeometry division_field(Division d);
int max_robots_per_team(Division d);
const char* division_name(Division d);

struct MatchParams {
  // Defaults: config::MatchConfig (proto/skillscope_sim.proto), their single source.
  static const config::MatchConfig& proto_defaults() {
    return config::MatchConfig::default_instance();
  }
  double duration = 60;     // s of simulated time
  int robots_per_team = 6;  // 1..max_robots_per_team(division); robot 0 keeps goal
  // Which league rules size the team; `field` (and recorder.cameras.count) are set to match
  // by the caller (sim match --division, --cameras).
  Division division = Division::kB;
  std::uint64_t seed = 1;
  double control_dt = proto_defaults().control_dt();  // s between two commands to the robots
  // m each robot starts off its formation spot, per axis
  double start_jitter = proto_defaults().start_jitter();
  double start_heading_jitter = proto_defaults().start_heading_jitter_rad();  // rad, either way
  MatchRules rules;
  SimParams sim;
  TeamParams team;                  // carrier hand-over, supporters
  TeamPlay yellow_play, blue_play;  // each team's pressing and marking
  TruthParams truth;                // the ground truth's executed skills and outcome windows
  world::FieldGeometry field = world::FieldGeometry::division_b();
  RecorderParams recorder;  // gzip is chosen from the log name (".gz")
};

struct MatchSummary {
  int yellow_goals = 0, blue_goals = 0;
  int kicks = 0, completed = 0, intercepted = 0, outs = 0, steals = 0;
  std::uint64_t physics_steps = 0;
};

// Writes the log to `log_path` and the match ground truth to `truth_path`.
Result<MatchSummary> run_match(const MatchParams& params, const skills::SkillsConfig& skills,
                               const std::string& log_path, const std::string& truth_path);
// The same with a skills configuration per team (`sim match --yellow-config --blue-config`):
// each team's robots play their own SDA and skills.
Result<MatchSummary> run_match(const MatchParams& params, const skills::SkillsConfig& yellow,
                               const skills::SkillsConfig& blue, const std::string& log_path,
                               const std::string& truth_path);

}  // namespace skillscope::sim
