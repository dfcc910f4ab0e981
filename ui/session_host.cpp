#include "ui/session_host.h"

namespace skillscope::ui {
namespace {

// Quick polls until the first frame is there (the window shows it at once), then ten a
// second.
constexpr int kFirstFramePollMs = 10;
constexpr int kPollMs = 100;
constexpr int kLivePollMs = 40;

}  // namespace

SessionHost::SessionHost(QObject* parent) : QObject(parent) {
  timer_.setInterval(kPollMs);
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
  timer_.start(kFirstFramePollMs);
  Q_EMIT opened();
  return std::nullopt;
}

void SessionHost::open_feed(const QString& name, std::shared_ptr<replay::FrameFeed> feed,
                            const replay::ReplayOptions& options) {
  timer_.stop();
  session_ = replay::ReplaySession::open_feed(name.toStdString(), std::move(feed), options);
  lanes_.reset();
  progress_ = {};
  session_->start();
  timer_.start(kFirstFramePollMs);
  Q_EMIT opened();
}

void SessionHost::poll() {
  if (!session_) return;
  const auto p = session_->progress();
  const bool changed =
      p.frames != progress_.frames || p.frames_done != progress_.frames_done ||
      p.analysis_done != progress_.analysis_done || p.decisions_done != progress_.decisions_done ||
      p.looking_up != progress_.looking_up || p.lookup_fraction != progress_.lookup_fraction;
  progress_ = p;
  const int every = p.live ? kLivePollMs : kPollMs;
  if (p.frames > 0 && timer_.interval() != every) timer_.setInterval(every);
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
