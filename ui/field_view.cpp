#include "ui/field_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <cmath>

#include "ui/field_painter.h"
#include "ui/palette.h"

namespace skillscope::ui {

FieldView::FieldView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 220);
  setMouseTracking(false);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setToolTip(tr("Field: wheel to zoom, drag to pan, double click to fit the field"));
}

void FieldView::set_view(replay::FrameView view) {
  view_ = std::move(view);
  update();
}

void FieldView::set_overlays(OverlaySet overlays) {
  overlays_ = overlays;
  update();
}

void FieldView::home() {
  transform_.home();
  update();
}

void FieldView::set_placeholder(const QString& text) {
  placeholder_ = text;
  view_.reset();
  update();
}

void FieldView::fit() {
  transform_.fit(view_ ? view_->frame.field : world::FieldGeometry::division_b(), QRectF(rect()));
}

void FieldView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  fit();
  if (!view_) {
    p.fillRect(rect(), kPanelDark);
    p.setPen(kLineWhite);
    p.drawText(
        rect(), Qt::AlignCenter,
        placeholder_.isEmpty() ? tr("Open a log (File > Open, or drop it here)") : placeholder_);
    return;
  }
  paint_frame(p, QRectF(rect()), *view_, PaintContext{transform_, cfg_, overlays_}, &layer_,
              devicePixelRatioF());
}

void FieldView::wheelEvent(QWheelEvent* e) {
  fit();
  transform_.zoom_at(std::pow(1.0015, e->angleDelta().y()), e->position());
  update();
}

void FieldView::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) drag_ = e->position();
}

void FieldView::mouseMoveEvent(QMouseEvent* e) {
  if (!drag_) return;
  transform_.pan(e->position() - *drag_);
  drag_ = e->position();
  update();
}

void FieldView::mouseReleaseEvent(QMouseEvent*) { drag_.reset(); }

void FieldView::mouseDoubleClickEvent(QMouseEvent*) { home(); }

}  // namespace skillscope::ui
