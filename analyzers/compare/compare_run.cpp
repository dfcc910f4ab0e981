#include "analyzers/compare/compare_run.h"

#include <map>
#include <memory>
#include <thread>

#include "analyzers/compare/frame_fanout.h"
#include "analyzers/compare/shared_targets.h"
#include "analyzers/log_analysis.h"

namespace skillscope::analyzers {
namespace {

// Frames in flight between the reader and the slowest variant; each variant's
// run_decisions keeps its own chunks on top.
constexpr std::size_t kFramesInFlight = 256;

}  // namespace

Result<LogComparison> compare_log(const std::string& path, const CompareOptions& options) {
  const std::size_t n = options.variants.size();
  FrameFanout fanout(n, kFramesInFlight);
  const skills::PlannerTargets planner;
  std::map<std::size_t, std::size_t> group_size;
  for (std::size_t v = 0; v < n && v < options.target_groups.size(); ++v)
    ++group_size[options.target_groups[v]];
  std::map<std::size_t, std::unique_ptr<SharedTargets>> shared;
  for (const auto& [g, size] : group_size)
    shared[g] = std::make_unique<SharedTargets>(planner, size);
  auto targets_of = [&](std::size_t v) -> const skills::TargetProvider& {
    if (v < options.target_groups.size()) return *shared.at(options.target_groups[v]);
    return planner;
  };
  std::vector<std::vector<VariantDecision>> rows(n);
  std::vector<std::thread> workers;
  workers.reserve(n);
  for (std::size_t v = 0; v < n; ++v) {
    workers.emplace_back([&, v] {
      skills::FrameSource source = [&fanout, v](world::WorldFrame& out) {
        return fanout.next(v, out);
      };
      skills::DecisionRunOptions opt;
      opt.team = options.team;
      opt.jobs = options.jobs;
      opt.commands = false;  // the comparison needs the decisions, not the skills' commands
      skills::run_decisions(
          source, targets_of(v), options.variants[v], opt,
          [&rows, v](const skills::DecisionRow& r) { rows[v].push_back(to_variant_decision(r)); });
    });
  }
  LogAnalysisOptions ao;
  ao.config = options.analyzers;
  ao.world = options.world;
  ao.skills = options.variants.front();
  ao.on_frame = [&fanout](const world::WorldFrame& f) { fanout.push(f); };
  auto analysis = analyze_log(path, std::move(ao));
  fanout.close();
  for (auto& w : workers) w.join();
  if (!analysis) return analysis.error();

  LogComparison out;
  out.log = analysis->log;
  out.frames = analysis->result.frames;
  out.complete = analysis->complete;
  out.problems = std::move(analysis->problems);
  for (const auto& r : rows) out.decisions.push_back(r.size());
  for (std::size_t v = 1; v < n; ++v) {
    out.pairs.push_back(
        compare_decisions(rows[0], rows[v], options.analyzers.compare_span_merge_gap));
  }
  out.episodes = episode_choices(analysis->result.episodes, rows);
  if (options.keep_decisions) out.rows = std::move(rows);
  return out;
}

}  // namespace skillscope::analyzers
