#include "ui/clip_video.h"

#include <QDir>
#include <QEventLoop>
#include <QFileInfo>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <cmath>

namespace skillscope::ui {

QString find_ffmpeg() { return QStandardPaths::findExecutable("ffmpeg"); }

ClipExportJob::ClipExportJob(QObject* parent) : QObject(parent) {
  poll_.setInterval(100);
  connect(&poll_, &QTimer::timeout, this, &ClipExportJob::poll);
  timeout_.setSingleShot(true);
  connect(&timeout_, &QTimer::timeout, this, [this] {
    if (!ffmpeg_) return;
    const QString said =
        QString("%1 did not finish within %2 s").arg(ffmpeg_path_).arg(timeout_ms_ / 1000);
    ffmpeg_->disconnect(this);
    ffmpeg_->kill();
    ffmpeg_->waitForFinished(2000);
    finish(false, said);
  });
}

ClipExportJob::~ClipExportJob() {
  if (render_.joinable()) {
    render_.request_stop();
    render_.join();
  }
  if (ffmpeg_) {
    ffmpeg_->disconnect(this);
    ffmpeg_->kill();
    ffmpeg_->waitForFinished(2000);
  }
}

bool ClipExportJob::start_frames(std::shared_ptr<const replay::ReplaySession> session,
                                 std::vector<replay::Clip> clips, FrameSequence seq,
                                 const QString& dir, QString* error) {
  out_.clear();
  return start(std::move(session), std::move(clips), seq, dir, error);
}

bool ClipExportJob::start_video(std::shared_ptr<const replay::ReplaySession> session,
                                std::vector<replay::Clip> clips, FrameSequence seq,
                                const QString& out, QString* error, int timeout_ms) {
  if (running()) {
    *error = "an export is running";
    return false;
  }
  ffmpeg_path_ = find_ffmpeg();
  if (ffmpeg_path_.isEmpty()) {
    *error = "ffmpeg is not on the PATH (the clips can still be written as PNG frames)";
    return false;
  }
  auto tmp = std::make_unique<QTemporaryDir>();
  if (!tmp->isValid()) {
    *error = "no temporary folder for the frames: " + tmp->errorString();
    return false;
  }
  const QString dir = tmp->path();
  out_ = out;
  timeout_ms_ = timeout_ms;
  if (!start(std::move(session), std::move(clips), seq, dir, error)) return false;
  tmp_ = std::move(tmp);
  return true;
}

bool ClipExportJob::start(std::shared_ptr<const replay::ReplaySession> session,
                          std::vector<replay::Clip> clips, FrameSequence seq, const QString& dir,
                          QString* error) {
  if (running()) {
    *error = "an export is running";
    return false;
  }
  if (seq.fps <= 0 || !std::isfinite(seq.fps)) {
    *error = QString("frames per second must be positive, got %1").arg(seq.fps);
    return false;
  }
  if (clips.empty()) {
    *error = "no clip to export";
    return false;
  }
  session_ = std::move(session);
  clips_ = std::move(clips);
  seq_ = seq;
  dir_ = dir;
  total_ = frame_sequence_steps(clips_, seq_);
  frames_ = encoded_ = result_ = 0;
  shown_ = -1;
  cancelled_ = false;
  rendered_ = 0;
  over_ = false;
  render_error_.clear();
  ffmpeg_out_.clear();
  stage_ = Stage::kRendering;
  render_ = std::jthread([this](std::stop_token stop) {
    QString e;
    result_ = export_frame_sequence(*session_, clips_, seq_, dir_, &e, [&](int written) {
      rendered_.store(written, std::memory_order_relaxed);
      return !stop.stop_requested();
    });
    render_error_ = e;
    over_.store(true, std::memory_order_release);
  });
  poll_.start();
  Q_EMIT progressed();
  return true;
}

void ClipExportJob::cancel() {
  if (!running() || cancelled_) return;
  cancelled_ = true;
  if (stage_ == Stage::kRendering) {
    render_.request_stop();  // poll() sees it end
  } else if (ffmpeg_) {
    ffmpeg_->kill();  // encoded() follows
  }
}

int ClipExportJob::done() const {
  return stage_ == Stage::kEncoding ? encoded_ : rendered_.load(std::memory_order_relaxed);
}

QString ClipExportJob::progress_text() const {
  switch (stage_) {
    case Stage::kRendering: return QString("rendering frame %1 of %2").arg(done()).arg(total_);
    case Stage::kEncoding:
      return QString("encoding with ffmpeg, frame %1 of %2").arg(encoded_).arg(frames_);
    case Stage::kIdle: break;
  }
  return {};
}

void ClipExportJob::poll() {
  if (stage_ != Stage::kRendering) return;
  if (over_.load(std::memory_order_acquire)) {
    rendered();
    return;
  }
  if (const int d = done(); d != shown_) {
    shown_ = d;
    Q_EMIT progressed();
  }
}

void ClipExportJob::rendered() {
  render_.join();
  poll_.stop();
  if (cancelled_) return finish(false, "cancelled");
  if (result_ < 0) return finish(false, render_error_);
  frames_ = result_;
  if (out_.isEmpty())
    return finish(true, QString("Wrote %1 PNG frames to %2").arg(frames_).arg(dir_));
  if (frames_ == 0) return finish(false, "the clips hold no frame");
  encode();
}

void ClipExportJob::encode() {
  QFile::remove(out_);
  // clip_CC_NNNNN.png sorts in playing order, so a glob reads the clips one after the other.
  // H.264 in yuv420p wants even sides. -progress: "frame=N" lines on stdout as it encodes.
  const QStringList args = {"-nostdin",
                            "-y",
                            "-loglevel",
                            "error",
                            "-progress",
                            "pipe:1",
                            "-framerate",
                            QString::number(seq_.fps, 'g', 10),
                            "-pattern_type",
                            "glob",
                            "-i",
                            QDir(dir_).filePath("clip_*.png"),
                            "-vf",
                            "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                            "-c:v",
                            "libx264",
                            "-pix_fmt",
                            "yuv420p",
                            out_};
  stage_ = Stage::kEncoding;
  ffmpeg_ = new QProcess(this);
  connect(ffmpeg_, &QProcess::readyReadStandardOutput, this, [this] {
    ffmpeg_out_ += ffmpeg_->readAllStandardOutput();
    int at;
    while ((at = ffmpeg_out_.indexOf('\n')) >= 0) {
      const QByteArray line = ffmpeg_out_.left(at).trimmed();
      ffmpeg_out_.remove(0, at + 1);
      if (line.startsWith("frame=")) {
        encoded_ = line.mid(6).toInt();
        Q_EMIT progressed();
      }
    }
  });
  connect(ffmpeg_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError e) {
    if (e != QProcess::FailedToStart) return;  // a crash or kill ends in finished()
    const QString said = ffmpeg_path_ + " did not start: " + ffmpeg_->errorString();
    finish(false, cancelled_ ? "cancelled" : said);
  });
  connect(ffmpeg_, &QProcess::finished, this, &ClipExportJob::encoded);
  ffmpeg_->start(ffmpeg_path_, args);
  if (!ffmpeg_) return;  // it did not start: finished() was sent
  if (timeout_ms_ > 0) timeout_.start(timeout_ms_);
  Q_EMIT progressed();
}

void ClipExportJob::encoded(int exit_code, QProcess::ExitStatus status) {
  timeout_.stop();
  if (cancelled_) return finish(false, "cancelled");
  const QString said = QString::fromLocal8Bit(ffmpeg_->readAllStandardError()).trimmed();
  if (status != QProcess::NormalExit || exit_code != 0) {
    return finish(false, QString("%1 failed (exit %2)%3")
                             .arg(ffmpeg_path_)
                             .arg(exit_code)
                             .arg(said.isEmpty() ? "" : ": " + said));
  }
  if (!QFileInfo(out_).isFile() || QFileInfo(out_).size() == 0)
    return finish(false, out_ + ": ffmpeg wrote no video");
  finish(true, QString("Wrote %1 frames to %2").arg(frames_).arg(out_));
}

void ClipExportJob::finish(bool ok, const QString& message) {
  poll_.stop();
  timeout_.stop();
  if (render_.joinable()) render_.join();
  if (ffmpeg_) {
    ffmpeg_->disconnect(this);
    ffmpeg_->deleteLater();
    ffmpeg_ = nullptr;
  }
  tmp_.reset();  // the frames of a video go with their folder
  session_.reset();
  if (!ok) frames_ = 0;
  stage_ = Stage::kIdle;
  Q_EMIT finished(ok, message);
}

int export_clip_video(const replay::ReplaySession& session, const std::vector<replay::Clip>& clips,
                      const FrameSequence& seq, const QString& out, QString* error,
                      int timeout_ms) {
  // Not owned: this call returns only once the job is over.
  const std::shared_ptr<const replay::ReplaySession> borrowed(std::shared_ptr<void>(), &session);
  ClipExportJob job;
  if (!job.start_video(borrowed, clips, seq, out, error, timeout_ms)) return -1;
  QEventLoop loop;
  bool ok = false;
  QObject::connect(&job, &ClipExportJob::finished, &loop, [&](bool done, const QString& message) {
    ok = done;
    if (!done) *error = message;
    loop.quit();
  });
  if (job.running()) loop.exec();
  return ok ? job.frames() : -1;
}

}  // namespace skillscope::ui
