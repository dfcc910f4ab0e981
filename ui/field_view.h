// The field widget: paints the current FrameView with its overlays; wheel zooms about the
// cursor, dragging pans, a double click (or home()) fits the field again.
#pragma once

#include <QWidget>
#include <optional>

#include "analyzers/replay/frame_view.h"
#include "core/skills/skills_config.h"
#include "ui/field_painter.h"
#include "ui/field_transform.h"
#include "ui/overlays.h"

namespace skillscope::ui {

class FieldView : public QWidget {
  Q_OBJECT

 public:
  explicit FieldView(QWidget* parent = nullptr);
  void set_config(const skills::SkillsConfig& cfg) { cfg_ = cfg; }
  void set_view(replay::FrameView view);
  const replay::FrameView* view() const { return view_ ? &*view_ : nullptr; }
  void set_overlays(OverlaySet overlays);
  OverlaySet overlays() const { return overlays_; }
  // The text shown before any frame (empty: how to open a log); drops the frame shown.
  void set_placeholder(const QString& text);
  QString placeholder() const { return placeholder_; }
  // The transform of the last paint (tests map world points to pixels with it).
  const FieldTransform& transform() const { return transform_; }

 public Q_SLOTS:
  void home();

 protected:
  void paintEvent(QPaintEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;

 private:
  void fit();
  std::optional<replay::FrameView> view_;
  skills::SkillsConfig cfg_;
  OverlaySet overlays_ = OverlaySet::all();
  FieldTransform transform_;
  FieldLayer layer_;
  std::optional<QPointF> drag_;
  QString placeholder_;
};

}  // namespace skillscope::ui
