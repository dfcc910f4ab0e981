// Holds the open ReplaySession for the GUI and turns its progress into signals: it polls
// the workers ten times a second, so the UI thread never waits on them. Whatever reads the
// session from a thread of its own (the variant view, a video export) shares it.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>

#include "analyzers/replay/replay_session.h"

namespace skillscope::ui {

class SessionHost : public QObject {
  Q_OBJECT

 public:
  explicit SessionHost(QObject* parent = nullptr);
  ~SessionHost() override;
  // Opens `path` and starts indexing; on failure returns the message and keeps the
  // session that was open.
  std::optional<QString> open(const QString& path, const replay::ReplayOptions& options);
  // Starts a session over a feed's frames (live); `name` stands for the log's path. Polled
  // more often than a log (the field follows the feed at about 25 frames a second).
  void open_feed(const QString& name, std::shared_ptr<replay::FrameFeed> feed,
                 const replay::ReplayOptions& options);
  replay::ReplaySession* session() const { return session_.get(); }
  std::shared_ptr<const replay::ReplaySession> shared_session() const { return session_; }
  std::shared_ptr<const replay::Lanes> lanes() const { return lanes_; }
  const replay::ReplayProgress& progress() const { return progress_; }
  // Reads the session's progress and lanes now and signals what changed (the timer does it
  // ten times a second while the workers run).
  void poll();

 Q_SIGNALS:
  void opened();
  void progressed();  // more frames, or a worker finished
  void lanesChanged();
  void finished();

 private:
  std::shared_ptr<replay::ReplaySession> session_;
  std::shared_ptr<const replay::Lanes> lanes_;
  replay::ReplayProgress progress_;
  QTimer timer_;
};

}  // namespace skillscope::ui
