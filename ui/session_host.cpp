#include "ui/session_host.h"

namespace skillscope::ui {

SessionHost::SessionHost(QObject* parent) : QObject(parent) {
  timer_.setInterval(100);
  connect(&timer_, &QTimer::timeout, this, &SessionHost::poll);
}

SessionHost::~SessionHost() = default;

std::optional<QString> SessionHost::open(const QString& path,
                                         const replay::ReplayOptions& options) {
  auto s = replay::ReplaySession::open(path.toStdString(), options);
  if (!s) return QString::fromStdString(s.error().to_string());
  timer_.stop();
  session_ = std::move(s.value());
  lanes_.reset();
  progress_ = {};
  session_->start();
  timer_.start();
  Q_EMIT opened();
  return std::nullopt;
}

void SessionHost::poll() {
  if (!session_) return;
  const auto p = session_->progress();
  const bool changed = p.frames != progress_.frames || p.frames_done != progress_.frames_done ||
                       p.analysis_done != progress_.analysis_done ||
                       p.decisions_done != progress_.decisions_done;
  progress_ = p;
  if (auto l = session_->lanes(); l != lanes_) {
    lanes_ = std::move(l);
    Q_EMIT lanesChanged();
  }
  if (changed) Q_EMIT progressed();
  if (p.all_done()) {
    timer_.stop();
    Q_EMIT finished();
  }
}

}  // namespace skillscope::ui
