#include "analyzers/replay/playlist.h"

#include <algorithm>

namespace skillscope::replay {

std::vector<Clip> make_clips(const std::vector<std::pair<double, double>>& events, double lead_in,
                             double lead_out, double end_s) {
  std::vector<Clip> out;
  out.reserve(events.size());
  for (const auto& [t0, t1] : events) {
    Clip c;
    c.event_t = t0;
    c.t0 = std::clamp(t0 - lead_in, 0.0, end_s);
    c.t1 = std::clamp(std::max(t0, t1) + lead_out, c.t0, end_s);
    out.push_back(c);
  }
  return out;
}

std::optional<double> PlaylistCursor::start(std::size_t i) {
  if (i >= clips_.size()) {
    current_.reset();
    return std::nullopt;
  }
  current_ = i;
  return clips_[i].t0;
}

PlaylistCursor::Step PlaylistCursor::advance(double t) {
  if (!current_) return {std::nullopt, true};
  if (t < clips_[*current_].t1) return {};
  if (*current_ + 1 >= clips_.size()) {
    current_.reset();
    return {std::nullopt, true};
  }
  return {start(*current_ + 1), false};
}

std::optional<double> PlaylistCursor::next() {
  if (!current_) return start(0);
  if (*current_ + 1 >= clips_.size()) return std::nullopt;
  return start(*current_ + 1);
}

std::optional<double> PlaylistCursor::previous() {
  if (!current_ || *current_ == 0) return clips_.empty() ? std::nullopt : start(0);
  return start(*current_ - 1);
}

}  // namespace skillscope::replay
