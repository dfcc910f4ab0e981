#include "ui/clip_frames.h"

#include <QDir>
#include <algorithm>
#include <cmath>

#include "ui/screenshot.h"

namespace skillscope::ui {
namespace {

long long clip_steps(const replay::Clip& clip, double fps) {
  return static_cast<long long>(std::floor((clip.t1 - clip.t0) * fps + 1e-9));
}

}  // namespace

int frame_sequence_steps(const std::vector<replay::Clip>& clips, const FrameSequence& seq) {
  if (seq.fps <= 0 || !std::isfinite(seq.fps)) return 0;
  long long n = 0;
  for (const auto& c : clips) n += std::max(0LL, clip_steps(c, seq.fps) + 1);
  return static_cast<int>(n);
}

int export_frame_sequence(const replay::ReplaySession& session,
                          const std::vector<replay::Clip>& clips, const FrameSequence& seq,
                          const QString& dir, QString* error,
                          const std::function<bool(int written)>& go_on) {
  if (seq.fps <= 0 || !std::isfinite(seq.fps)) {
    *error = QString("frames per second must be positive, got %1").arg(seq.fps);
    return -1;
  }
  if (!QDir().mkpath(dir)) {
    *error = QString("%1: the folder cannot be made").arg(dir);
    return -1;
  }
  int written = 0;
  replay::FrameView view;
  for (std::size_t c = 0; c < clips.size(); ++c) {
    const auto steps = clip_steps(clips[c], seq.fps);
    for (long long k = 0; k <= steps; ++k) {
      const auto i = session.index_at(clips[c].t0 + static_cast<double>(k) / seq.fps);
      if (!i || !replay::frame_view(session, *i, view)) continue;
      const QString path = QDir(dir).filePath(
          QString("clip_%1_%2.png").arg(c + 1, 2, 10, QChar('0')).arg(k, 5, 10, QChar('0')));
      if (!save_frame(path, view, session.skills_config(), seq.overlays, seq.size, error))
        return -1;
      ++written;
      if (go_on && !go_on(written)) {
        *error = "stopped";
        return -1;
      }
    }
  }
  return written;
}

}  // namespace skillscope::ui
