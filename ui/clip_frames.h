// Clips rendered as a PNG sequence of the field with the chosen overlays: the frame shown
// at every 1/fps step of each clip, as the field view draws it (render_frame).
#pragma once

#include <QSize>
#include <QString>
#include <functional>
#include <vector>

#include "analyzers/replay/playlist.h"
#include "analyzers/replay/replay_session.h"
#include "ui/overlays.h"

namespace skillscope::ui {

struct FrameSequence {
  double fps = 25;
  QSize size{1280, 800};
  OverlaySet overlays = OverlaySet::all();
};

// The steps of every clip at seq.fps: the images export_frame_sequence writes at most.
int frame_sequence_steps(const std::vector<replay::Clip>& clips, const FrameSequence& seq);

// Writes `dir`/clip_CC_NNNNN.png for every clip CC and step NNNNN; returns the images
// written, or -1 with the reason in `error` (the folder cannot be made, an image written).
// `go_on`, when given, is called with the images written after each one; false stops the
// export (-1, "stopped"). Safe off the GUI thread: it draws on QImage only.
int export_frame_sequence(const replay::ReplaySession& session,
                          const std::vector<replay::Clip>& clips, const FrameSequence& seq,
                          const QString& dir, QString* error,
                          const std::function<bool(int written)>& go_on = nullptr);

}  // namespace skillscope::ui
