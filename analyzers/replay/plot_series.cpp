#include "analyzers/replay/plot_series.h"

#include <limits>

#include <cmath>

#include <algorithm>
#include <optional>

namespace skillscope::replay {
namespace {

double possession_at(const Lanes& lanes, double t) {
  const auto& spans = lanes.lane(LaneKind::kPossession).spans;
  auto it = std::upper_bound(spans.begin(), spans.end(), t,
                             [](double v, const Span& s) { return v < s.t0; });
  if (it == spans.begin()) return 0;
  --it;
  if (t > it->t1) return 0;
  return it->category == Category::kYellow ? 1 : it->category == Category::kBlue ? -1 : 0;
}

}  // namespace

PlotSeries sample_series(const ReplaySession& session, const Lanes& lanes, double t0, double t1,
                         std::size_t samples) {
  PlotSeries out;
  const std::size_t n = session.frame_count();
  if (n == 0 || samples < 2) return out;
  if (t1 <= t0) {
    t0 = 0;
    t1 = session.t_rel(n - 1);
  }
  out.t0 = t0;
  out.t1 = t1;
  std::optional<std::size_t> last;
  world::WorldFrame f;
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = t0 + (t1 - t0) * static_cast<double>(k) / static_cast<double>(samples - 1);
    const auto i = session.index_at(t);
    if (!i || i == last || !session.frame(*i, f)) continue;
    last = i;
    const double ft = session.t_rel(*i);
    if (f.ball && f.ball->seen) out.ball_speed.emplace_back(ft, f.ball->vel.norm());
    out.possession.emplace_back(ft, possession_at(lanes, ft));
    const auto d = session.decision(f.index);
    if (!d) continue;
    (d->team == world::TeamColor::kYellow ? out.e_yellow : out.e_blue)
        .emplace_back(ft, d->decision.evaluation.e);
    out.d_rho.emplace_back(ft, d->decision.threat.d_rho);
    if (d->decision.threat.d_t) out.d_t.emplace_back(ft, *d->decision.threat.d_t);
  }
  return out;
}

std::pair<double, double> fit_y_range(const std::vector<const Points*>& series, double lo,
                                      double hi, double min_span, double floor) {
  double a = std::numeric_limits<double>::infinity(), b = -a;
  for (const Points* s : series) {
    if (!s) continue;
    for (const auto& [t, v] : *s) {
      if (!std::isfinite(v)) continue;
      a = std::min(a, v);
      b = std::max(b, v);
    }
  }
  if (!(a <= b)) return {lo, hi};
  if (b - a < min_span) {
    const double c = (a + b) / 2;
    a = c - min_span / 2;
    b = c + min_span / 2;
  }
  const double pad = 0.08 * (b - a);
  a = std::max(floor, a - pad);
  b = b + pad;
  return {a, b};
}

}  // namespace skillscope::replay
