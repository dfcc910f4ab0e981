// The paper's Tables 2 and 3 (passing with marking, section 4.2): every approach over the
// cells of one experiment, beside the paper's figures.
#pragma once

#include <string>
#include <vector>

#include "core/sim/approaches.h"
#include "core/sim/episode_runner.h"

namespace skillscope::sim {

struct TableCell {
  Experiment experiment;
  TakerMode opponent;
  double d_t;  // m
};

struct TableRow {
  Approach approach;
  std::vector<int> successes;  // per cell, out of `episodes`
  std::vector<int> paper;      // the paper's figures per cell (empty for the SDA row)
  // The failures per cell by cause (EpisodeJudge): T held the ball for 1 s, the ball left
  // the field, nothing decided within the timeout.
  std::vector<int> steals, out_of_bounds, timeouts;
};

struct Table {
  std::string title;
  std::vector<TableCell> cells;
  std::vector<TableRow> rows;
  int episodes = 0;
};

// Table 2: EXP1, drive-to-ball at d_T 260, 360, 460, 860 mm and clear-ball at 260 mm.
// Table 3: EXP2, drive-to-ball at 590 mm and clear-ball at 590 and 690 mm.
// Rows A-not-D, D_R, D_M (with the paper's numbers) and the full SDA.
Result<Table> run_table(int number, int episodes, std::uint64_t seed, const ExperimentParams& p,
                        const skills::SkillsConfig& skills = skills::SkillsConfig::defaults());
// Their Markdown: app/commands/sim_table_format.h.

}  // namespace skillscope::sim
