#include "analyzers/fit_play/fit_logs.h"

#include <array>

namespace skillscope::analyzers::fit_play {

Result<std::vector<TeamFit>> fit_logs(const std::vector<std::string>& logs,
                                      const FitLogsOptions& options) {
  std::vector<world::TeamColor> teams;
  if (options.team) {
    teams.push_back(*options.team);
  } else {
    teams = {world::TeamColor::kYellow, world::TeamColor::kBlue};
  }
  std::array<TeamSamples, 2> samples;
  for (const auto& path : logs) {
    PlayRecord record;
    LogAnalysisOptions opt = options.analysis;
    opt.skills.reset();  // the fit reads episodes, not the SDA's replay of them
    opt.frame_decisions = false;
    auto chained = opt.on_frame;
    opt.on_frame = [&record, chained](const world::WorldFrame& f) {
      record.on_frame(f);
      if (chained) chained(f);
    };
    if (options.on_problem) opt.world.on_problem = options.on_problem;
    auto analysis = analyze_log(path, std::move(opt));
    if (!analysis) return analysis.error();
    for (auto t : teams)
      collect_samples(record, analysis->result, t, options.fit, samples[static_cast<int>(t)]);
  }
  std::vector<TeamFit> fits;
  for (auto t : teams) fits.push_back(fit_team(samples[static_cast<int>(t)], t, options.fit));
  return fits;
}

}  // namespace skillscope::analyzers::fit_play
