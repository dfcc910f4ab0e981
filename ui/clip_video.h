// Clips rendered as one MP4 video through ffmpeg, when it is on the PATH: the PNG sequence
// of clip_frames.h written to a temporary folder, then encoded (H.264, yuv420p) in order.
#pragma once

#include <QString>
#include <vector>

#include "analyzers/replay/playlist.h"
#include "analyzers/replay/replay_session.h"
#include "ui/clip_frames.h"

namespace skillscope::ui {

// The ffmpeg found on the PATH, or an empty string.
QString find_ffmpeg();

// Writes `out` (an .mp4) from every step of each clip, one after the other; returns the
// frames encoded, or -1 with the reason in `error` (no ffmpeg on the PATH, a frame not
// rendered, ffmpeg's own message when it fails, or no output file). `timeout_ms` bounds
// the encoding.
int export_clip_video(const replay::ReplaySession& session, const std::vector<replay::Clip>& clips,
                      const FrameSequence& seq, const QString& out, QString* error,
                      int timeout_ms = 10 * 60 * 1000);

}  // namespace skillscope::ui
