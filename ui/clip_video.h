// Clips rendered as one MP4 video through ffmpeg, when it is on the PATH: the PNG sequence
// of clip_frames.h written to a temporary folder, then encoded (H.264, yuv420p) in order.
// ClipExportJob does it without blocking the GUI thread: the frames are drawn on a worker
// thread and ffmpeg runs as an asynchronous QProcess; progress, a cancel and the end (with
// ffmpeg's own message when it fails) come through the event loop.
#pragma once

#include <QObject>
#include <QProcess>
#include <QString>
#include <QTimer>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "analyzers/replay/playlist.h"
#include "analyzers/replay/replay_session.h"
#include "ui/clip_frames.h"

class QTemporaryDir;

namespace skillscope::ui {

// The ffmpeg found on the PATH, or an empty string.
QString find_ffmpeg();

class ClipExportJob : public QObject {
  Q_OBJECT

 public:
  enum class Stage { kIdle, kRendering, kEncoding };
  explicit ClipExportJob(QObject* parent = nullptr);
  ~ClipExportJob() override;  // cancels: the render thread stops between two frames

  // Renders every step of each clip into `dir` as PNG frames (no ffmpeg).
  bool start_frames(std::shared_ptr<const replay::ReplaySession> session,
                    std::vector<replay::Clip> clips, FrameSequence seq, const QString& dir,
                    QString* error);
  // Renders them into a temporary folder, then encodes `out` (an .mp4) with ffmpeg;
  // `timeout_ms` bounds the encoding. False, with the reason, when it cannot start: no
  // ffmpeg on the PATH, a bad frame rate, no clip, or a job already running.
  bool start_video(std::shared_ptr<const replay::ReplaySession> session,
                   std::vector<replay::Clip> clips, FrameSequence seq, const QString& out,
                   QString* error, int timeout_ms = 10 * 60 * 1000);
  // Stops the job; finished(false, "cancelled") follows from the event loop.
  void cancel();

  bool running() const { return stage_ != Stage::kIdle; }
  Stage stage() const { return stage_; }
  int done() const;  // frames rendered, or encoded while ffmpeg runs
  int total() const { return total_; }
  // "rendering frame 12 of 300" / "encoding with ffmpeg, frame 120 of 300"; empty when idle.
  QString progress_text() const;
  // The frames written by the last job that succeeded.
  int frames() const { return frames_; }

 Q_SIGNALS:
  void progressed();
  // `message` says what was written, or why not (ffmpeg's own words when it failed).
  void finished(bool ok, const QString& message);

 private:
  bool start(std::shared_ptr<const replay::ReplaySession> session, std::vector<replay::Clip> clips,
             FrameSequence seq, const QString& dir, QString* error);
  void poll();
  void rendered();
  void encode();
  void encoded(int exit_code, QProcess::ExitStatus status);
  void finish(bool ok, const QString& message);

  std::shared_ptr<const replay::ReplaySession> session_;  // the render thread reads it
  std::vector<replay::Clip> clips_;
  FrameSequence seq_;
  QString dir_, out_, ffmpeg_path_;
  std::unique_ptr<QTemporaryDir> tmp_;
  Stage stage_ = Stage::kIdle;
  bool cancelled_ = false;
  int total_ = 0, frames_ = 0, encoded_ = 0, shown_ = -1, timeout_ms_ = 0;
  // Written by the render thread; result and error are read once `over` is seen.
  std::atomic<int> rendered_{0};
  std::atomic<bool> over_{false};
  int result_ = 0;
  QString render_error_;
  std::jthread render_;
  QProcess* ffmpeg_ = nullptr;
  QByteArray ffmpeg_out_;
  QTimer poll_, timeout_;
};

// The same, blocking until the video is written (tests and scripts; the window runs the
// job above): returns the frames encoded, or -1 with the reason in `error`.
int export_clip_video(const replay::ReplaySession& session, const std::vector<replay::Clip>& clips,
                      const FrameSequence& seq, const QString& out, QString* error,
                      int timeout_ms = 10 * 60 * 1000);

}  // namespace skillscope::ui
