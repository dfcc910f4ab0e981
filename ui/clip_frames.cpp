#include "ui/clip_frames.h"

#include <QDir>
#include <cmath>

#include "ui/screenshot.h"

namespace skillscope::ui {

int export_frame_sequence(const replay::ReplaySession& session,
                          const std::vector<replay::Clip>& clips, const FrameSequence& seq,
                          const QString& dir, QString* error) {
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
    const auto steps =
        static_cast<long long>(std::floor((clips[c].t1 - clips[c].t0) * seq.fps + 1e-9));
    for (long long k = 0; k <= steps; ++k) {
      const auto i = session.index_at(clips[c].t0 + static_cast<double>(k) / seq.fps);
      if (!i || !replay::frame_view(session, *i, view)) continue;
      const QString path = QDir(dir).filePath(
          QString("clip_%1_%2.png").arg(c + 1, 2, 10, QChar('0')).arg(k, 5, 10, QChar('0')));
      if (!save_frame(path, view, session.skills_config(), seq.overlays, seq.size, error))
        return -1;
      ++written;
    }
  }
  return written;
}

}  // namespace skillscope::ui
