#include "analyzers/compare/compare_run.h"

#include <algorithm>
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

namespace {

// The team a stopped stretch's command leads to the restart of, if any.
std::optional<world::TeamColor> restart_of(const world::RefereeState& r) {
  using world::Command;
  for (const auto c : {std::optional<Command>(r.command), r.next_command}) {
    if (!c) continue;
    switch (*c) {
      case Command::kPrepareKickoffYellow:
      case Command::kDirectFreeYellow:
      case Command::kIndirectFreeYellow:
      case Command::kBallPlacementYellow: return world::TeamColor::kYellow;
      case Command::kPrepareKickoffBlue:
      case Command::kDirectFreeBlue:
      case Command::kIndirectFreeBlue:
      case Command::kBallPlacementBlue: return world::TeamColor::kBlue;
      default: break;
    }
  }
  return std::nullopt;
}

}  // namespace

void track_stopped(const world::WorldFrame& f, std::vector<StoppedPlay>& stopped) {
  if (!f.referee.known || f.referee.running) return;
  const auto team = restart_of(f.referee);
  if (!stopped.empty() && stopped.back().restart == team &&
      f.time - stopped.back().end < Duration::seconds(0.5)) {
    stopped.back().end = f.time;
  } else {
    stopped.push_back({f.time, f.time, team});
  }
}

std::array<TeamPossessions, 2> team_possessions(const AnalysisResult& a) {
  std::array<TeamPossessions, 2> out;
  auto of = [&out](world::TeamColor c) -> TeamPossessions& { return out[static_cast<int>(c)]; };
  for (const auto& k : a.kicks) {
    ++of(k.kicker.team).kicks;
    of(k.kicker.team).ends.push_back(k.time);
  }
  for (const auto& s : a.steals) {
    ++of(s.from).steals;
    of(s.from).ends.push_back(s.time);
  }
  for (const auto& c : a.possession_changes) {
    if (c.from && c.to && *c.to != *c.from) of(*c.from).ends.push_back(c.time);  // to the others
  }
  for (auto& t : out) std::sort(t.ends.begin(), t.ends.end());
  return out;
}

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
      // The skills' commands only when command divergence is asked for.
      opt.commands = options.commands.has_value();
      const bool with = opt.commands;
      skills::run_decisions(source, targets_of(v), options.variants[v], opt,
                            [&rows, v, with](const skills::DecisionRow& r) {
                              rows[v].push_back(to_variant_decision(r, with));
                            });
    });
  }
  LogAnalysisOptions ao;
  ao.config = options.analyzers;
  ao.world = options.world;
  ao.skills = options.variants.front();
  std::vector<StoppedPlay> stopped;
  ao.on_frame = [&fanout, &stopped](const world::WorldFrame& f) {
    track_stopped(f, stopped);
    fanout.push(f);
  };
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
    out.pairs.push_back(compare_decisions(
        rows[0], rows[v], options.analyzers.compare_span_merge_gap, options.commands));
  }
  out.episodes = episode_choices(analysis->result.episodes, rows);
  out.possessions = team_possessions(analysis->result);
  out.stopped = std::move(stopped);
  if (options.keep_decisions) out.rows = std::move(rows);
  return out;
}

}  // namespace skillscope::analyzers
