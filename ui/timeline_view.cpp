#include "ui/timeline_view.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "ui/palette.h"

namespace skillscope::ui {
namespace {

constexpr int kHeader = 112;  // lane names
constexpr int kRuler = 18;    // time ticks
constexpr int kRow = 17;
constexpr double kMarkHalfWidth = 3;

QString clock(double t) {
  const int s = static_cast<int>(std::floor(std::max(0.0, t)));
  return QString("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QChar('0'));
}

}  // namespace

TimelineView::TimelineView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setMinimumHeight(kRuler + replay::kLaneCount * kRow + 4);
  setToolTip(
      tr("Timeline: click or drag to seek, Shift+drag to select a range (Shift+click clears it), "
         "hover for details, wheel to zoom, Shift+wheel to pan"));
}

QSize TimelineView::sizeHint() const { return {800, kRuler + row_count() * kRow + 6}; }

void TimelineView::set_variant_lanes(std::vector<replay::Lane> lanes) {
  variant_ = std::move(lanes);
  setMinimumHeight(kRuler + row_count() * kRow + 4);
  updateGeometry();
  update();
}

const replay::Lane* TimelineView::lane_at_row(int row) const {
  if (row < 0) return nullptr;
  if (row < replay::kLaneCount)
    return lanes_ ? &lanes_->lane(replay::kLanes[static_cast<std::size_t>(row)]) : nullptr;
  const auto v = static_cast<std::size_t>(row - replay::kLaneCount);
  return v < variant_.size() ? &variant_[v] : nullptr;
}

void TimelineView::set_lanes(std::shared_ptr<const replay::Lanes> lanes) {
  lanes_ = std::move(lanes);
  if (follow_end_) view1_ = end();
  update();
}

void TimelineView::set_selection(std::optional<std::pair<double, double>> range) {
  if (range && range->first > range->second) std::swap(range->first, range->second);
  selection_ = range;
  update();
  Q_EMIT selectionChanged();
}

void TimelineView::set_cursor(double t) {
  cursor_ = t;
  // Keep the cursor in view when zoomed in: page along with it.
  const double span = view1_ - view0_;
  if (!follow_end_ && span > 0 && (t < view0_ || t > view1_)) {
    view0_ = std::max(0.0, t - span * 0.1);
    view1_ = view0_ + span;
  }
  update();
}

void TimelineView::set_visible_range(double t0, double t1) {
  view0_ = std::max(0.0, t0);
  view1_ = std::max(view0_ + 0.5, t1);
  follow_end_ = view0_ <= 0 && view1_ >= end();
  update();
}

double TimelineView::x_of(double t) const {
  const double v1 = view1_ > view0_ ? view1_ : end();
  return kHeader + (t - view0_) / (v1 - view0_) * (width() - kHeader - 4);
}

double TimelineView::t_of(double x) const {
  const double v1 = view1_ > view0_ ? view1_ : end();
  return std::clamp(view0_ + (x - kHeader) / (width() - kHeader - 4) * (v1 - view0_), 0.0, end());
}

int TimelineView::lane_y(replay::LaneKind k) const {
  const auto at = std::find(replay::kLanes.begin(), replay::kLanes.end(), k);
  int row = static_cast<int>(at - replay::kLanes.begin());
  if (at == replay::kLanes.end()) {
    row = replay::kLaneCount;
    for (const auto& l : variant_) {
      if (l.kind == k) break;
      ++row;
    }
  }
  return kRuler + row * kRow + kRow / 2;
}

void TimelineView::paint_lane(QPainter& p, const replay::Lane& lane, int y) const {
  const int top = y - kRow / 2 + 2, h = kRow - 4;
  const double left = kHeader, right = width() - 4;
  // An hour holds tens of thousands of spans: start at the first one in view, and give
  // each pixel column one fill however many spans fall in it.
  const double t_left = t_of(left);
  auto first = std::lower_bound(lane.spans.begin(), lane.spans.end(), t_left,
                                [](const replay::Span& s, double t) { return s.t0 < t; });
  if (first != lane.spans.begin()) --first;  // a span that began before the view may reach into it
  int last_px = -1;
  for (auto it = first; it != lane.spans.end(); ++it) {
    const auto& s = *it;
    const double x0 = std::max(left, x_of(s.t0)), x1 = std::min(right, x_of(s.t1));
    if (x0 > right) break;
    if (x1 < left) continue;
    if (x1 - x0 < 1 && static_cast<int>(x0) == last_px) continue;
    last_px = static_cast<int>(x1);
    const QRectF r(x0, top, std::max(1.0, x1 - x0), h);
    p.fillRect(r, category_color(s.category));
    if (r.width() > 40 && !s.label.empty()) {
      p.setPen(QColor(15, 15, 15));
      p.drawText(r.adjusted(3, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft,
                 QString::fromStdString(s.label));
    }
  }
  last_px = -1;
  for (const auto& m : lane.marks) {
    const double x = x_of(m.t);
    if (x < left || static_cast<int>(x) == last_px) continue;
    if (x > right) break;
    last_px = static_cast<int>(x);
    p.fillRect(QRectF(x - 1, top, 3, h), category_color(m.category));
  }
}

void TimelineView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(26, 28, 32));
  QFont f = font();
  f.setPixelSize(11);
  p.setFont(f);
  // Ruler: ticks at a round step that leaves ~90 px between labels.
  const double v1 = view1_ > view0_ ? view1_ : end();
  const double per_px = (v1 - view0_) / std::max(1, width() - kHeader - 4);
  double step = 1;
  for (double s : {1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 60.0, 120.0, 300.0, 600.0, 1200.0}) {
    step = s;
    if (s / per_px >= 90) break;
  }
  p.setPen(QColor(150, 150, 150));
  for (double t = std::ceil(view0_ / step) * step; t <= v1; t += step) {
    const double x = x_of(t);
    p.drawLine(QPointF(x, kRuler - 5), QPointF(x, kRuler));
    p.drawText(QPointF(x + 2, kRuler - 6), clock(t));
  }
  for (int i = 0; i < row_count(); ++i) {
    const auto* lane = lane_at_row(i);
    const auto kind = i < replay::kLaneCount
                          ? replay::kLanes[static_cast<std::size_t>(i)]
                          : variant_[static_cast<std::size_t>(i - replay::kLaneCount)].kind;
    const int y = kRuler + i * kRow + kRow / 2;
    const bool variant = i >= replay::kLaneCount;
    p.fillRect(QRectF(0, y - kRow / 2, width(), kRow),
               variant ? (i % 2 ? QColor(30, 36, 44) : QColor(34, 40, 50))
                       : (i % 2 ? QColor(32, 34, 39) : QColor(36, 38, 44)));
    p.setPen(QColor(200, 200, 200));
    p.drawText(QRectF(4, y - kRow / 2, kHeader - 8, kRow), Qt::AlignVCenter | Qt::AlignLeft,
               replay::lane_name(kind));
    if (lane) paint_lane(p, *lane, y);
  }
  if (selection_) {
    const double x0 = std::max<double>(kHeader, x_of(selection_->first));
    const double x1 = std::min<double>(width() - 4, x_of(selection_->second));
    if (x1 >= x0) {
      const QRectF r(x0, 0, std::max(1.0, x1 - x0), height());
      p.fillRect(r, QColor(120, 170, 255, 55));
      p.setPen(QPen(QColor(140, 190, 255), 1));
      p.drawLine(r.topLeft(), r.bottomLeft());
      p.drawLine(r.topRight(), r.bottomRight());
    }
  }
  const double cx = x_of(cursor_);
  p.setPen(QPen(QColor(255, 255, 255), 1.5));
  p.drawLine(QPointF(cx, 0), QPointF(cx, height()));
}

std::optional<QString> TimelineView::detail_at(const QPointF& pos) const {
  if (pos.x() < kHeader || pos.y() < kRuler) return std::nullopt;
  const auto* found = lane_at_row(static_cast<int>((pos.y() - kRuler) / kRow));
  if (!found) return std::nullopt;
  const replay::Lane& lane = *found;
  const double t = t_of(pos.x());
  const double tol = kMarkHalfWidth * (t_of(pos.x() + 1) - t);
  const replay::Mark* best = nullptr;
  for (const auto& m : lane.marks) {
    if (std::abs(m.t - t) <= tol && (!best || std::abs(m.t - t) < std::abs(best->t - t))) best = &m;
  }
  if (best) return QString("%1  %2").arg(clock(best->t), QString::fromStdString(best->detail));
  for (const auto& s : lane.spans) {
    if (s.t0 <= t && t <= s.t1) {
      return QString("%1-%2  %3").arg(clock(s.t0), clock(s.t1), QString::fromStdString(s.detail));
    }
  }
  return std::nullopt;
}

void TimelineView::mousePressEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton || e->position().x() < kHeader) return;
  if (e->modifiers() & Qt::ShiftModifier) {
    anchor_ = t_of(e->position().x());
    return;
  }
  // A click on a mark lands on the mark itself, not a pixel beside it.
  double t = t_of(e->position().x());
  const int row = static_cast<int>((e->position().y() - kRuler) / kRow);
  if (const auto* lane = e->position().y() >= kRuler ? lane_at_row(row) : nullptr) {
    const double tol = kMarkHalfWidth * (t_of(e->position().x() + 1) - t);
    for (const auto& m : lane->marks) {
      if (std::abs(m.t - t) <= tol) {
        t = m.t;
        break;
      }
    }
  }
  Q_EMIT seekRequested(t);
}

void TimelineView::mouseMoveEvent(QMouseEvent* e) {
  if (!(e->buttons() & Qt::LeftButton)) return;
  if (anchor_) {
    const double t = t_of(e->position().x());
    selection_ = std::pair{std::min(*anchor_, t), std::max(*anchor_, t)};
    update();
    return;
  }
  if (e->position().x() >= kHeader) Q_EMIT seekRequested(t_of(e->position().x()));
}

void TimelineView::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton || !anchor_) return;
  const double t = t_of(e->position().x());
  const double a = *anchor_;
  anchor_.reset();
  // A Shift+click without a drag (under 3 px) clears the selection.
  if (std::abs(x_of(t) - x_of(a)) < 3) {
    set_selection(std::nullopt);
  } else {
    set_selection(std::pair{std::min(a, t), std::max(a, t)});
  }
}

void TimelineView::wheelEvent(QWheelEvent* e) {
  const double v1 = view1_ > view0_ ? view1_ : end();
  const double span = v1 - view0_;
  if (e->modifiers() & Qt::ShiftModifier) {
    const double shift = -e->angleDelta().y() / 1200.0 * span;
    set_visible_range(std::max(0.0, view0_ + shift), std::max(0.0, view0_ + shift) + span);
    return;
  }
  const double at = t_of(e->position().x());
  const double factor = std::pow(0.998, e->angleDelta().y());
  const double new_span = std::clamp(span * factor, 2.0, end());
  const double frac = (at - view0_) / span;
  const double n0 = std::clamp(at - frac * new_span, 0.0, std::max(0.0, end() - new_span));
  set_visible_range(n0, n0 + new_span);
}

bool TimelineView::event(QEvent* e) {
  if (e->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(e);
    if (auto text = detail_at(help->pos())) {
      QToolTip::showText(help->globalPos(), *text, this);
    } else {
      QToolTip::showText(help->globalPos(), toolTip(), this);
    }
    return true;
  }
  return QWidget::event(e);
}

}  // namespace skillscope::ui
