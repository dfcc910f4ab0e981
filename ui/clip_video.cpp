#include "ui/clip_video.h"

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>

namespace skillscope::ui {

QString find_ffmpeg() { return QStandardPaths::findExecutable("ffmpeg"); }

int export_clip_video(const replay::ReplaySession& session, const std::vector<replay::Clip>& clips,
                      const FrameSequence& seq, const QString& out, QString* error,
                      int timeout_ms) {
  const QString ffmpeg = find_ffmpeg();
  if (ffmpeg.isEmpty()) {
    *error = "ffmpeg is not on the PATH (the clips can still be written as PNG frames)";
    return -1;
  }
  QTemporaryDir frames;
  if (!frames.isValid()) {
    *error = "no temporary folder for the frames: " + frames.errorString();
    return -1;
  }
  const int n = export_frame_sequence(session, clips, seq, frames.path(), error);
  if (n < 0) return -1;
  if (n == 0) {
    *error = "the clips hold no frame";
    return -1;
  }
  QFile::remove(out);
  // clip_CC_NNNNN.png sorts in playing order, so a glob reads the clips one after the other.
  // H.264 in yuv420p wants even sides.
  const QStringList args = {"-nostdin",
                            "-y",
                            "-loglevel",
                            "error",
                            "-framerate",
                            QString::number(seq.fps, 'g', 10),
                            "-pattern_type",
                            "glob",
                            "-i",
                            QDir(frames.path()).filePath("clip_*.png"),
                            "-vf",
                            "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                            "-c:v",
                            "libx264",
                            "-pix_fmt",
                            "yuv420p",
                            out};
  QProcess p;
  p.start(ffmpeg, args);
  if (!p.waitForStarted()) {
    *error = ffmpeg + " did not start: " + p.errorString();
    return -1;
  }
  if (!p.waitForFinished(timeout_ms)) {
    p.kill();
    p.waitForFinished();
    *error = QString("%1 did not finish within %2 s").arg(ffmpeg).arg(timeout_ms / 1000);
    return -1;
  }
  const QString said = QString::fromLocal8Bit(p.readAllStandardError()).trimmed();
  if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
    *error = QString("%1 failed (exit %2)%3")
                 .arg(ffmpeg)
                 .arg(p.exitCode())
                 .arg(said.isEmpty() ? "" : ": " + said);
    return -1;
  }
  if (!QFileInfo(out).isFile() || QFileInfo(out).size() == 0) {
    *error = out + ": ffmpeg wrote no video";
    return -1;
  }
  return n;
}

}  // namespace skillscope::ui
