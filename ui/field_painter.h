// Draws one FrameView onto any QPainter (widget, image, SVG): field, robots, ball and the
// chosen overlays. Pure drawing, no state: the widget and --screenshot share it.
#pragma once

#include <QImage>
#include <QPainter>
#include <optional>
#include <vector>

#include "analyzers/replay/frame_view.h"
#include "core/skills/skills_config.h"
#include "ui/field_transform.h"
#include "ui/overlays.h"

namespace skillscope::ui {

struct PaintContext {
  const FieldTransform& transform;
  const skills::SkillsConfig& cfg;
  OverlaySet overlays;
};

// The background and the field's lines from an image kept while the view, the field and
// the sides stay the same: a repaint then copies them instead of drawing them.
class FieldLayer {
 public:
  void paint(QPainter& p, const QRectF& area, const world::FieldGeometry& field,
             const world::RefereeState& referee, const FieldTransform& t,
             qreal device_pixel_ratio = 1);

 private:
  QImage image_;
  QRectF area_;
  FieldTransform transform_;
  world::FieldGeometry field_;
  std::optional<bool> blue_on_positive_;
  qreal ratio_ = 0;
};

// Everything, in order: background, field, trail, passes, overlays, robots, ball, labels.
// With a layer, the field comes from it.
void paint_frame(QPainter& p, const QRectF& area, const replay::FrameView& view,
                 const PaintContext& ctx, FieldLayer* layer = nullptr,
                 qreal device_pixel_ratio = 1);

void paint_field(QPainter& p, const QRectF& area, const world::FieldGeometry& field,
                 const world::RefereeState& referee, const FieldTransform& t);
void paint_robots(QPainter& p, const world::WorldFrame& frame, const PaintContext& ctx);
void paint_ball(QPainter& p, const replay::FrameView& view, const PaintContext& ctx);
// During a ball placement (the referee's designated_position): the spot with the rules'
// 0.15 m circle and the ball's way to it, in the placing team's colour.
void paint_placement(QPainter& p, const replay::FrameView& view, const PaintContext& ctx);

// A label of an overlay: drawn after the robots, so that none hides it.
struct OverlayLabel {
  QPointF at;
  QString text;
  QColor accent;
};
using OverlayLabels = std::vector<OverlayLabel>;

// overlay_painter.cpp
void paint_labels(QPainter& p, const OverlayLabels& labels);
void paint_trail(QPainter& p, const replay::FrameView& view, const PaintContext& ctx);
void paint_passes(QPainter& p, const replay::FrameView& view, const PaintContext& ctx);
void paint_decision(QPainter& p, const replay::FrameView& view, const PaintContext& ctx,
                    OverlayLabels& labels);

}  // namespace skillscope::ui
