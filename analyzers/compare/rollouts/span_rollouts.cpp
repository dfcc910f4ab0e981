#include "analyzers/compare/rollouts/span_rollouts.h"

#include <algorithm>
#include <map>
#include <set>

#include "core/sim/random.h"
#include "core/sim/rollout/rollout_batch.h"
#include "core/world/world_stream.h"

namespace skillscope::analyzers {
namespace {

// The frames of `indices` from one log, fused as the comparison fused them.
Result<std::map<std::uint64_t, world::WorldFrame>> frames_at(const std::string& path,
                                                             world::WorldOptions options,
                                                             const std::set<std::uint64_t>& want) {
  options.on_problem = [](const Error&) {};  // already reported by the comparison
  auto stream = world::WorldStream::open(path, options);
  if (!stream) return stream.error();
  std::map<std::uint64_t, world::WorldFrame> out;
  world::WorldFrame f;
  while (out.size() < want.size() && stream->next(f)) {
    if (want.count(f.index)) out.emplace(f.index, f);
  }
  return out;
}

}  // namespace

std::vector<SpanRollouts> pick_spans(const ComparisonReport& report, std::size_t v,
                                     std::size_t max_spans, std::uint64_t seed,
                                     std::size_t* population) {
  std::vector<SpanRollouts> all;
  for (std::size_t l = 0; l < report.logs.size(); ++l) {
    if (v == 0 || v > report.logs[l].pairs.size()) continue;
    const auto& log = report.logs[l];
    const auto& spans = log.pairs[v - 1].spans;
    // (team, possession index) -> the possession's entry in `all`.
    std::map<std::pair<int, std::size_t>, std::size_t> seen;
    std::vector<std::size_t> order(spans.size());
    for (std::size_t k = 0; k < spans.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return spans[a].start < spans[b].start; });
    for (std::size_t k : order) {
      const DivergentSpan& sp = spans[k];
      // Not in play: a stop that leads to no restart of the span's team.
      const auto stop = std::find_if(log.stopped.begin(), log.stopped.end(), [&](const auto& s) {
        return s.start <= sp.start && sp.start <= s.end;
      });
      if (stop != log.stopped.end() && stop->restart != sp.team) continue;
      const auto& ends = log.possessions[static_cast<int>(sp.team)].ends;
      const std::size_t possession = static_cast<std::size_t>(
          std::upper_bound(ends.begin(), ends.end(), sp.start) - ends.begin());
      const auto key = std::make_pair(static_cast<int>(sp.team), possession);
      if (auto it = seen.find(key); it != seen.end()) {
        ++all[it->second].possession_spans;
        continue;
      }
      seen.emplace(key, all.size());
      SpanRollouts s;
      s.log = l;
      s.variant = v;
      s.log_rank = k + 1;
      s.span = sp;
      s.kind = sp.command ? DivergenceKind::kCommand : DivergenceKind::kChoice;
      all.push_back(std::move(s));
    }
  }
  if (population) *population = all.size();
  if (all.size() > max_spans) {
    // A uniform sample without replacement (a partial Fisher-Yates shuffle), then back into
    // log and time order.
    // The takers' stream keyed by the pair, beyond any rollout index's key: the sample's own.
    sim::Random rng =
        sim::Random::stream(seed, (std::uint64_t{1} << 40) + v, sim::Stream::kRolloutTakers);
    std::vector<std::size_t> idx(all.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    for (std::size_t i = 0; i < max_spans; ++i) {
      const auto j =
          i + static_cast<std::size_t>(rng.uniform() * static_cast<double>(idx.size() - i));
      std::swap(idx[i], idx[std::min(j, idx.size() - 1)]);
    }
    idx.resize(max_spans);
    std::sort(idx.begin(), idx.end());
    std::vector<SpanRollouts> picked;
    for (std::size_t i : idx) picked.push_back(std::move(all[i]));
    all = std::move(picked);
  }
  for (std::size_t i = 0; i < all.size(); ++i) all[i].rank = i + 1;
  return all;
}

Result<RolloutReport> run_span_rollouts(const ComparisonReport& report,
                                        const std::vector<skills::SkillsConfig>& variants,
                                        const world::WorldOptions& world,
                                        const SpanRolloutOptions& o) {
  RolloutReport out;
  out.settings = {
      o.rollouts,        o.params.horizon, sim::rollout_opponent_name(o.params.opponent),
      o.params.pressers, o.seed,           o.max_spans};
  // The team(s) compared: the possessions of the teams whose carriers have decisions.
  std::uint64_t team_possessions = 0;
  for (const auto& l : report.logs) {
    for (int c = 0; c < 2; ++c) {
      const auto team = static_cast<world::TeamColor>(c);
      if (!o.team || *o.team == team) team_possessions += l.possessions[c].count();
    }
  }
  for (std::size_t v = 1; v < variants.size(); ++v) {
    std::size_t population = 0;
    auto picked = pick_spans(report, v, o.max_spans, o.seed, &population);
    out.sampling.push_back({v, population, picked.size(), team_possessions});
    out.spans.insert(out.spans.end(), picked.begin(), picked.end());
  }
  // Every span's first frame, one pass over each log that has spans.
  std::map<std::size_t, std::set<std::uint64_t>> wanted;
  for (const auto& s : out.spans) wanted[s.log].insert(s.span.first_frame);
  std::map<std::size_t, std::map<std::uint64_t, world::WorldFrame>> frames;
  for (const auto& [log, indices] : wanted) {
    auto f = frames_at(report.logs[log].log.path, world, indices);
    if (!f) return f.error();
    frames[log] = std::move(f.value());
  }
  // One batch per pair: the baseline and the pair's variant, paired seeds.
  for (std::size_t v = 1; v < variants.size(); ++v) {
    sim::RolloutBatch batch;
    batch.variants = {variants[0], variants[v]};
    batch.rollouts = o.rollouts;
    batch.seed = o.seed;
    batch.params = o.params;
    batch.params.opponent_skills = variants[0];
    std::vector<SpanRollouts*> mine;
    for (auto& s : out.spans) {
      if (s.variant != v) continue;
      sim::RolloutStart start;
      const auto it = frames[s.log].find(s.span.first_frame);
      start.carrier = {s.span.team, s.span.robot};
      if (it == frames[s.log].end()) {
        s.not_started = "frame not found in the log";
      } else {
        start.frame = it->second;
        s.not_started = sim::why_not_rolled_out(start);
      }
      batch.starts.push_back(std::move(start));
      mine.push_back(&s);
    }
    const auto results = sim::run_rollouts(batch, o.jobs);
    for (std::size_t i = 0; i < mine.size(); ++i) {
      if (results[i].empty()) {
        if (!mine[i]->not_started) mine[i]->not_started = "cannot start";
        continue;
      }
      auto fill = [](const std::vector<sim::RolloutResult>& rs, std::vector<world::RolloutEnd>& e,
                     RolloutFlags& f) {
        for (const auto& r : rs) {
          e.push_back(r.end);
          f.kicked.push_back(r.kicks > 0 && r.end != world::RolloutEnd::kTimeout);
          f.scored.push_back(r.scored);
          f.at_horizon.push_back(r.at_horizon);
        }
      };
      fill(results[i][0], mine[i]->baseline, mine[i]->baseline_flags);
      fill(results[i][1], mine[i]->variant_ends, mine[i]->variant_flags);
    }
  }
  return out;
}

}  // namespace skillscope::analyzers
