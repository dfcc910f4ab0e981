#include "analyzers/replay/frame_view.h"

#include <algorithm>

namespace skillscope::replay {

bool frame_view(const ReplaySession& session, std::size_t i, FrameView& out,
                const FrameViewOptions& options) {
  if (!session.frame(i, out.frame)) return false;
  out.index = i;
  out.t = session.t_rel(i);
  out.decision = session.decision(out.frame.index);
  out.trail.clear();
  // Walk back frame by frame: at 60 Hz a 1 s trail is about 60 look-ups.
  for (std::size_t j = i + 1; j-- > 0;) {
    const double age = out.t - session.t_rel(j);
    if (age > options.trail_s) break;
    if (auto p = session.ball_position(j)) out.trail.push_back(TrailPoint{*p, age});
  }
  std::reverse(out.trail.begin(), out.trail.end());
  out.passes.clear();
  if (const auto analysis = session.analysis()) {
    for (const auto& p : analysis->result.passes) {
      const double kicked = out.t - session.t_rel_of(p.kick.time);
      if (kicked < 0 || kicked > options.passes_s) continue;
      out.passes.push_back(RecentPass{p, kicked});
    }
  }
  return true;
}

}  // namespace skillscope::replay
