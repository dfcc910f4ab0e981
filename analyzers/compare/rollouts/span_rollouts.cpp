#include "analyzers/compare/rollouts/span_rollouts.h"

#include <algorithm>
#include <map>
#include <set>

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
                                     std::size_t max_spans) {
  std::vector<SpanRollouts> all;
  for (std::size_t l = 0; l < report.logs.size(); ++l) {
    if (v == 0 || v > report.logs[l].pairs.size()) continue;
    const auto& spans = report.logs[l].pairs[v - 1].spans;
    for (std::size_t k = 0; k < spans.size(); ++k) {
      SpanRollouts s;
      s.log = l;
      s.variant = v;
      s.log_rank = k + 1;
      s.span = spans[k];
      all.push_back(std::move(s));
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
    return a.span.duration() > b.span.duration();
  });
  if (all.size() > max_spans) all.resize(max_spans);
  for (std::size_t i = 0; i < all.size(); ++i) all[i].rank = i + 1;
  return all;
}

Result<RolloutReport> run_span_rollouts(const ComparisonReport& report,
                                        const std::vector<skills::SkillsConfig>& variants,
                                        const world::WorldOptions& world,
                                        const SpanRolloutOptions& o) {
  RolloutReport out;
  out.settings = {o.rollouts, o.params.horizon, sim::rollout_opponent_name(o.params.opponent),
                  o.params.pressers, o.seed};
  for (std::size_t v = 1; v < variants.size(); ++v) {
    auto picked = pick_spans(report, v, o.max_spans);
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
    std::vector<SpanRollouts*> mine;
    for (auto& s : out.spans) {
      if (s.variant != v) continue;
      sim::RolloutStart start;
      const auto it = frames[s.log].find(s.span.first_frame);
      if (it != frames[s.log].end()) start.frame = it->second;  // else: no ball, no rollout
      start.carrier = {s.span.team, s.span.robot};
      batch.starts.push_back(std::move(start));
      mine.push_back(&s);
    }
    const auto results = sim::run_rollouts(batch, o.jobs);
    for (std::size_t i = 0; i < mine.size(); ++i) {
      if (results[i].empty()) continue;  // the frame had no ball or not the carrier
      for (const auto& r : results[i][0]) mine[i]->baseline.push_back(r.end);
      for (const auto& r : results[i][1]) mine[i]->variant_ends.push_back(r.end);
    }
  }
  return out;
}

}  // namespace skillscope::analyzers
