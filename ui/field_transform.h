// World (metres, y up) to widget pixels (y down) for the field view, with zoom and pan.
#pragma once

#include <Eigen/Core>
#include <QPointF>
#include <QRectF>

#include "core/world/field_geometry.h"

namespace skillscope::ui {

class FieldTransform {
 public:
  // Fits the field and its boundary into `viewport` at zoom 1, centred, aspect kept.
  void fit(const world::FieldGeometry& field, const QRectF& viewport);
  QPointF to_screen(const Eigen::Vector2d& p) const;
  Eigen::Vector2d to_world(const QPointF& p) const;
  double scale() const { return base_scale_ * zoom_; }  // px per metre
  double zoom() const { return zoom_; }
  // Zooms by `factor` keeping the world point under `anchor` (pixels) in place.
  void zoom_at(double factor, const QPointF& anchor);
  void pan(const QPointF& delta_px);
  void home();  // zoom 1, centred
  bool operator==(const FieldTransform& o) const {
    return viewport_ == o.viewport_ && base_scale_ == o.base_scale_ && zoom_ == o.zoom_ &&
           center_ == o.center_;
  }

 private:
  QRectF viewport_;
  double base_scale_ = 1;
  double zoom_ = 1;
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero();  // world point at the viewport centre
};

}  // namespace skillscope::ui
