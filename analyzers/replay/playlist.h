// A filtered list of events played as clips: each from lead_in before its event to
// lead_out after the event's end, one after the other, on the replay clock.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace skillscope::replay {

struct Clip {
  double t0 = 0, t1 = 0;  // what is played, s since the first record
  double event_t = 0;     // the event itself
};

// One clip per (start, end) event span, clamped to [0, end_s], in the given order.
std::vector<Clip> make_clips(const std::vector<std::pair<double, double>>& events, double lead_in,
                             double lead_out, double end_s);

// Walks the clips as the clock advances: when the clock passes a clip's end it says
// where to jump (the next clip's start), and that the playlist ended after the last.
class PlaylistCursor {
 public:
  explicit PlaylistCursor(std::vector<Clip> clips) : clips_(std::move(clips)) {}
  struct Step {
    std::optional<double> seek;  // jump the clock here
    bool finished = false;       // past the last clip: stop playing
  };
  // Starts at clip i; the seek of its start (nothing when there is no such clip).
  std::optional<double> start(std::size_t i = 0);
  // The clock moved to t while playing.
  Step advance(double t);
  std::optional<double> next();
  std::optional<double> previous();
  std::optional<std::size_t> current() const { return current_; }
  const std::vector<Clip>& clips() const { return clips_; }

 private:
  std::vector<Clip> clips_;
  std::optional<std::size_t> current_;
};

}  // namespace skillscope::replay
