// The timeline under the field: one row per lane (possession, the SDA's skill per team,
// observed skills, threats, kicks and passes, referee, data quality) with the cursor.
// Clicking or dragging seeks; Shift+drag selects a time range (for Table 1 and clip
// export; a Shift+click clears it); hovering shows the span's or mark's details; the wheel
// zooms about the pointer and Shift+wheel pans.
#pragma once

#include <QWidget>
#include <memory>
#include <optional>

#include "analyzers/replay/lanes.h"

namespace skillscope::ui {

class TimelineView : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineView(QWidget* parent = nullptr);
  void set_lanes(std::shared_ptr<const replay::Lanes> lanes);
  // The variant view's lanes (A, B, divergence), drawn below the others; empty: none.
  void set_variant_lanes(std::vector<replay::Lane> lanes);
  const std::vector<replay::Lane>& variant_lanes() const { return variant_; }
  void set_cursor(double t);
  void set_visible_range(double t0, double t1);
  std::pair<double, double> visible_range() const { return {view0_, view1_}; }
  double cursor() const { return cursor_; }
  // The range selected with Shift+drag, t0 < t1; nullopt: none.
  std::optional<std::pair<double, double>> selection() const { return selection_; }
  void set_selection(std::optional<std::pair<double, double>> range);

  // Geometry, public for tests: the x of a time and the y centre of a lane's row.
  double x_of(double t) const;
  double t_of(double x) const;
  int lane_y(replay::LaneKind k) const;  // also of a variant lane that is shown
  // The detail text under a point, if a span or mark lies there.
  std::optional<QString> detail_at(const QPointF& pos) const;
  QSize sizeHint() const override;

 Q_SIGNALS:
  void seekRequested(double t);
  void selectionChanged();  // a Shift+drag ended, or the selection was cleared

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  bool event(QEvent*) override;

 private:
  double end() const { return lanes_ ? std::max(lanes_->end_s, 1.0) : 1.0; }
  void paint_lane(QPainter& p, const replay::Lane& lane, int y) const;
  int row_count() const { return replay::kLaneCount + static_cast<int>(variant_.size()); }
  // The lane drawn in row `row` (the base lanes, then the variant's); null if none.
  const replay::Lane* lane_at_row(int row) const;
  std::vector<replay::Lane> variant_;
  std::shared_ptr<const replay::Lanes> lanes_;
  double cursor_ = 0;
  double view0_ = 0, view1_ = 0;  // 0, 0: the whole log
  bool follow_end_ = true;        // the range grows with the log while indexing
  std::optional<std::pair<double, double>> selection_;
  std::optional<double> anchor_;  // while a Shift+drag selects
};

}  // namespace skillscope::ui
