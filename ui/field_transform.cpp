#include "ui/field_transform.h"

#include <algorithm>

namespace skillscope::ui {

void FieldTransform::fit(const world::FieldGeometry& field, const QRectF& viewport) {
  viewport_ = viewport;
  const double w = field.length + 2 * field.boundary_width + 2 * field.goal_depth;
  const double h = field.width + 2 * field.boundary_width;
  base_scale_ = std::max(1e-6, std::min(viewport.width() / w, viewport.height() / h));
}

QPointF FieldTransform::to_screen(const Eigen::Vector2d& p) const {
  const QPointF c = viewport_.center();
  return {c.x() + (p.x() - center_.x()) * scale(), c.y() - (p.y() - center_.y()) * scale()};
}

Eigen::Vector2d FieldTransform::to_world(const QPointF& p) const {
  const QPointF c = viewport_.center();
  return {center_.x() + (p.x() - c.x()) / scale(), center_.y() - (p.y() - c.y()) / scale()};
}

void FieldTransform::zoom_at(double factor, const QPointF& anchor) {
  const Eigen::Vector2d before = to_world(anchor);
  zoom_ = std::clamp(zoom_ * factor, 0.5, 40.0);
  const Eigen::Vector2d after = to_world(anchor);
  center_ += before - after;
}

void FieldTransform::pan(const QPointF& delta_px) {
  center_ += Eigen::Vector2d(-delta_px.x() / scale(), delta_px.y() / scale());
}

void FieldTransform::home() {
  zoom_ = 1;
  center_.setZero();
}

}  // namespace skillscope::ui
