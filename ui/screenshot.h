// The field with its referee strip rendered off screen, to PNG (any raster format Qt
// writes) or SVG: `skillscope-gui --screenshot` and View > Save screenshot.
#pragma once

#include <QImage>
#include <QSize>
#include <QString>

#include "analyzers/replay/frame_view.h"
#include "core/skills/skills_config.h"
#include "ui/overlays.h"

namespace skillscope::ui {

QImage render_frame(const replay::FrameView& view, const skills::SkillsConfig& cfg,
                    OverlaySet overlays, QSize size);
// By the name's suffix: .svg writes SVG, anything else a raster image. False on failure.
bool save_frame(const QString& path, const replay::FrameView& view, const skills::SkillsConfig& cfg,
                OverlaySet overlays, QSize size, QString* error = nullptr);

}  // namespace skillscope::ui
