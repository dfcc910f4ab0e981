#include "analyzers/compare/observational.h"

#include <algorithm>
#include <map>

namespace skillscope::analyzers {
namespace {

// One robot's decisions of one variant, in time order.
using Timeline = std::vector<const VariantDecision*>;

std::map<RobotId, Timeline> by_robot(const std::vector<VariantDecision>& rows) {
  std::map<RobotId, Timeline> out;
  for (const auto& r : rows) out[RobotId{r.team, r.robot}].push_back(&r);
  for (auto& [id, t] : out) {
    std::stable_sort(t.begin(), t.end(), [](auto* a, auto* b) { return a->time < b->time; });
  }
  return out;
}

std::optional<skills::Skill> choice_at(const std::map<RobotId, Timeline>& rows,
                                       const PossessionEpisode& ep) {
  auto it = rows.find(ep.robot);
  if (it == rows.end()) return std::nullopt;
  const Timeline& t = it->second;
  auto at = std::lower_bound(t.begin(), t.end(), ep.start,
                             [](auto* d, Timestamp s) { return d->time < s; });
  if (at == t.end() || (*at)->time > ep.end) return std::nullopt;
  return (*at)->skill;
}

void count(EstimateCell& c, bool success) {
  ++c.matched;
  if (success) ++c.successes;
}

}  // namespace

const char* threat_split_name(ThreatSplit s) {
  switch (s) {
    case ThreatSplit::kAll: return "all";
    case ThreatSplit::kThreat: return "threat";
    case ThreatSplit::kNoThreat: return "no_threat";
  }
  return "?";
}

std::vector<EpisodeChoice> episode_choices(
    const std::vector<PossessionEpisode>& episodes,
    const std::vector<std::vector<VariantDecision>>& decisions) {
  std::vector<std::map<RobotId, Timeline>> rows;
  rows.reserve(decisions.size());
  for (const auto& d : decisions) rows.push_back(by_robot(d));
  std::vector<EpisodeChoice> out;
  for (const auto& ep : episodes) {
    if (ep.set_piece || ep.observed == ObservedSkill::kNone) continue;
    EpisodeChoice c;
    c.robot = ep.robot;
    c.start = ep.start;
    c.observed = ep.observed;
    c.success = ep.end_reason == EpisodeEnd::kKicked;
    c.threat = ep.threat_at_start;
    for (const auto& r : rows) c.choices.push_back(choice_at(r, ep));
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<VariantEstimate> observational_estimate(const std::vector<EpisodeChoice>& episodes,
                                                    std::size_t variants) {
  std::vector<VariantEstimate> out(variants);
  for (const auto& ep : episodes) {
    const auto observed = as_skill(ep.observed);
    for (std::size_t v = 0; v < variants && v < ep.choices.size(); ++v) {
      if (!ep.choices[v]) continue;
      ++out[v].episodes;
      if (!observed || *observed != *ep.choices[v]) continue;
      count(out[v].cells[static_cast<std::size_t>(ThreatSplit::kAll)], ep.success);
      if (ep.threat) {
        const auto split = *ep.threat ? ThreatSplit::kThreat : ThreatSplit::kNoThreat;
        count(out[v].cells[static_cast<std::size_t>(split)], ep.success);
      }
    }
  }
  for (auto& v : out) {
    for (auto& c : v.cells) c.ci = wilson_interval(c.successes, c.matched);
  }
  return out;
}

}  // namespace skillscope::analyzers
