#include "analyzers/replay/variant_lanes.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <tuple>

namespace skillscope::replay {
namespace {

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string side_text(const char* name, const std::optional<analyzers::VariantDecision>& d) {
  if (!d) return std::string(name) + " no decision";
  return std::string(name) + " " + skills::skill_name(d->skill) + " (" +
         skills::sda_branch_reason(d->branch) + ", E " + fixed(d->e) +
         (d->aligned ? ", A" : ", not A") + (d->threat ? ", P)" : ", not P)");
}

}  // namespace

Lane decision_lane(const std::vector<analyzers::VariantDecision>& rows, LaneKind kind,
                   Timestamp origin) {
  Lane lane;
  lane.kind = kind;
  // Per team, as LaneBuilder's SDA lanes: both teams' carriers may decide on one frame.
  struct Open {
    std::optional<Span> span;
    std::optional<std::uint64_t> last_frame;
    std::string key;  // the skill and carrier the span shows
  };
  std::array<Open, 2> by_team;  // indexed by TeamColor
  for (const auto& r : rows) {
    const double t = (r.time - origin).to_seconds();
    Open& open = by_team[static_cast<std::size_t>(r.team)];
    const bool consecutive = open.last_frame && *open.last_frame + 1 == r.frame_index;
    const std::string key = std::string(skills::skill_name(r.skill)) + " " +
                            std::string(world::team_name(r.team)).substr(0, 1) +
                            std::to_string(r.robot);
    if (open.span && (!consecutive || open.key != key)) {
      if (consecutive) open.span->t1 = t;
      lane.spans.push_back(std::move(*open.span));
      open.span.reset();
    }
    if (!open.span) {
      open.span =
          Span{r.t_rel, r.t_rel, skill_category(r.skill), key,
               std::string(world::team_name(r.team)) + " " + std::to_string(r.robot) + ": " +
                   skills::skill_name(r.skill) + ", " + skills::sda_branch_reason(r.branch)};
      open.key = key;
    }
    open.span->t1 = t;
    open.last_frame = r.frame_index;
  }
  for (auto& o : by_team) {
    if (o.span) lane.spans.push_back(std::move(*o.span));
  }
  std::stable_sort(lane.spans.begin(), lane.spans.end(),
                   [](const Span& a, const Span& b) { return a.t0 < b.t0; });
  return lane;
}

std::vector<analyzers::DivergentSpan> by_start(std::vector<analyzers::DivergentSpan> spans,
                                               Timestamp origin) {
  for (auto& s : spans) {
    s.t_start = (s.start - origin).to_seconds();
    s.t_end = (s.end - origin).to_seconds();
  }
  std::stable_sort(spans.begin(), spans.end(), [](const auto& a, const auto& b) {
    if (a.start != b.start) return a.start < b.start;
    return std::tie(a.team, a.robot) < std::tie(b.team, b.robot);
  });
  return spans;
}

const char* side_skill(const std::optional<analyzers::VariantDecision>& d) {
  return d ? skills::skill_name(d->skill) : "none";
}

Lane divergence_lane(const std::vector<analyzers::DivergentSpan>& spans) {
  Lane lane;
  lane.kind = LaneKind::kDivergence;
  for (const auto& s : spans) {
    lane.spans.push_back(Span{s.t_start, s.t_end, Category::kDivergence,
                              std::string(side_skill(s.baseline)) + ">" + side_skill(s.variant),
                              std::string(world::team_name(s.team)) + " " +
                                  std::to_string(s.robot) + ", " + std::to_string(s.frames) +
                                  " frames: " + side_text("A", s.baseline) + "; " +
                                  side_text("B", s.variant)});
  }
  return lane;
}

std::optional<double> next_divergence(const std::vector<analyzers::DivergentSpan>& spans, double t,
                                      bool forward) {
  constexpr double kBackSlack = 0.05;
  if (forward) {
    for (const auto& s : spans) {
      if (s.t_start > t + 1e-9) return s.t_start;
    }
    return std::nullopt;
  }
  for (auto it = spans.rbegin(); it != spans.rend(); ++it) {
    if (it->t_start < t - kBackSlack) return it->t_start;
  }
  return std::nullopt;
}

}  // namespace skillscope::replay
