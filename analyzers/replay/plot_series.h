// The plots under the replay cursor, sampled over a time window: E(pt) of each team's
// ball carrier, the ball's speed, d_rho and d_T of the carrier against M_exit (eq. (2)),
// and which team holds the ball. Points come from the frames and decisions the session
// shows, so a plot agrees with the field at every sampled time.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "analyzers/replay/lanes.h"
#include "analyzers/replay/replay_session.h"

namespace skillscope::replay {

using Points = std::vector<std::pair<double, double>>;  // (t s, value)

struct PlotSeries {
  double t0 = 0, t1 = 0;
  Points e_yellow, e_blue;  // E(pt) of the SDA's target (PassEvaluation::e)
  Points ball_speed;        // m/s, frames with a seen ball
  Points d_rho, d_t;        // m, of the carrier the SDA decided for
  Points possession;        // +1 yellow, -1 blue, 0 nobody
};

// At most `samples` distinct frames between t0 and t1 (t1 <= t0: the whole log so far).
PlotSeries sample_series(const ReplaySession& session, const Lanes& lanes, double t0, double t1,
                         std::size_t samples);

// A y range that fits the values of `series` (the visible window's), padded by 8% of the
// span each side; a span under min_span is widened to it about its centre; a lower end
// is not taken below `floor` (a quantity that cannot be negative). No value: [lo, hi].
std::pair<double, double> fit_y_range(const std::vector<const Points*>& series, double lo,
                                      double hi, double min_span, double floor);

}  // namespace skillscope::replay
