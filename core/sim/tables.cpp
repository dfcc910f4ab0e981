#include "core/sim/tables.h"

namespace skillscope::sim {

Result<Table> run_table(int number, int episodes, std::uint64_t seed, const ExperimentParams& p,
                        const skills::SkillsConfig& skills) {
  Table t;
  t.episodes = episodes;
  std::vector<std::vector<int>> paper;
  if (number == 2) {
    t.title = "Physics-based Simulation EXP1 (Success/" + std::to_string(episodes) + ")";
    for (double d : {0.26, 0.36, 0.46, 0.86})
      t.cells.push_back({Experiment::kExp1, TakerMode::kDriveToBall, d});
    t.cells.push_back({Experiment::kExp1, TakerMode::kClearBall, 0.26});
    paper = {{15, 11, 2, 1, 3}, {4, 2, 0, 14, 89}, {35, 48, 53, 97, 84}};  // the paper's Table 2
  } else if (number == 3) {
    t.title = "Physics-based Simulation EXP2 (Success/" + std::to_string(episodes) + ")";
    t.cells.push_back({Experiment::kExp2, TakerMode::kDriveToBall, 0.59});
    for (double d : {0.59, 0.69}) t.cells.push_back({Experiment::kExp2, TakerMode::kClearBall, d});
    paper = {{21, 4, 8}, {84, 48, 85}, {96, 22, 18}};  // the paper's Table 3
  } else {
    return Error{"table", std::nullopt, "the paper's simulation tables are 2 and 3"};
  }
  const Approach approaches[] = {Approach::kAlignNonDribbling, Approach::kDribblingRotate,
                                 Approach::kDribblingMove, Approach::kSda};
  for (std::size_t i = 0; i < 4; ++i) {
    auto policy = policy_for(approaches[i], skills);
    if (!policy) return policy.error();
    TableRow row{approaches[i], {}, i < 3 ? paper[i] : std::vector<int>{}, {}, {}, {}};
    for (const auto& c : t.cells) {
      const CellResult cell = run_cell(c.experiment, c.opponent, c.d_t, episodes, seed, *policy, p);
      row.successes.push_back(cell.successes);
      row.steals.push_back(cell.steals);
      row.out_of_bounds.push_back(cell.out_of_bounds);
      row.timeouts.push_back(cell.timeouts);
    }
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace skillscope::sim
