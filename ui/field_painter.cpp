#include "ui/field_painter.h"

#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "ui/palette.h"

namespace skillscope::ui {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// A robot's outline: a circle with the flat front of its dribbler, at the origin facing +x
// in metres; the painter's transform places it.
QPainterPath robot_outline(double radius, double front) {
  const double cut = std::acos(std::clamp(front / radius, 0.0, 1.0)) * kDeg;
  QPainterPath path;
  path.arcMoveTo(QRectF(-radius, -radius, 2 * radius, 2 * radius), cut);
  path.arcTo(QRectF(-radius, -radius, 2 * radius, 2 * radius), cut, 360 - 2 * cut);
  path.closeSubpath();
  return path;
}

void goal(QPainter& p, const world::FieldGeometry& f, const FieldTransform& t, int side,
          const QColor& c) {
  const double x = side * f.length / 2;
  const double d = side * f.goal_depth;
  const double hw = f.goal_width / 2;
  QPolygonF poly;
  poly << t.to_screen({x, hw}) << t.to_screen({x + d, hw}) << t.to_screen({x + d, -hw})
       << t.to_screen({x, -hw});
  p.setPen(QPen(c, std::max(2.0, 0.02 * t.scale())));
  p.setBrush(Qt::NoBrush);
  p.drawPolyline(poly);
}

void defense_area(QPainter& p, const world::FieldGeometry& f, const FieldTransform& t, int side) {
  const double x = side * f.length / 2;
  if (f.defense_shape == world::FieldGeometry::DefenseShape::kRectangle) {
    const double d = side * f.penalty_area_depth;
    const double hw = f.penalty_area_width / 2;
    QPolygonF poly;
    poly << t.to_screen({x, hw}) << t.to_screen({x - d, hw}) << t.to_screen({x - d, -hw})
         << t.to_screen({x, -hw});
    p.drawPolyline(poly);
    return;
  }
  // Quarter circles of radius r round each goal post, joined by a straight stretch.
  const double r = f.defense_radius;
  const double hs = f.defense_stretch / 2;
  QPainterPath path;
  const int steps = 24;
  for (int i = 0; i <= steps; ++i) {
    const double a = std::numbers::pi / 2 * i / steps;
    const Eigen::Vector2d q{x - side * r * std::sin(a), hs + r * std::cos(a)};
    i == 0 ? path.moveTo(t.to_screen(q)) : path.lineTo(t.to_screen(q));
  }
  for (int i = 0; i <= steps; ++i) {
    const double a = std::numbers::pi / 2 * (steps - i) / steps;
    path.lineTo(t.to_screen({x - side * r * std::sin(a), -hs - r * std::cos(a)}));
  }
  p.drawPath(path);
}

}  // namespace

void paint_field(QPainter& p, const QRectF& area, const world::FieldGeometry& f,
                 const world::RefereeState& referee, const FieldTransform& t) {
  p.fillRect(area, kPanelDark);
  const double b = f.boundary_width;
  const QRectF carpet(t.to_screen({-f.length / 2 - b, f.width / 2 + b}),
                      t.to_screen({f.length / 2 + b, -f.width / 2 - b}));
  p.fillRect(carpet, kFieldGreen);
  const double lw = std::max(1.0, f.line_thickness * t.scale());
  p.setPen(QPen(kLineWhite, lw));
  p.setBrush(Qt::NoBrush);
  p.drawRect(
      QRectF(t.to_screen({-f.length / 2, f.width / 2}), t.to_screen({f.length / 2, -f.width / 2})));
  p.drawLine(t.to_screen({0, f.width / 2}), t.to_screen({0, -f.width / 2}));
  const double r = f.center_circle_radius * t.scale();
  p.drawEllipse(t.to_screen({0, 0}), r, r);
  defense_area(p, f, t, +1);
  defense_area(p, f, t, -1);
  // Each goal in the colour of the team defending it, once the referee says which side.
  QColor pos_goal = kLineWhite, neg_goal = kLineWhite;
  if (referee.blue_on_positive_half) {
    pos_goal = team_color(*referee.blue_on_positive_half ? world::TeamColor::kBlue
                                                         : world::TeamColor::kYellow);
    neg_goal = team_color(*referee.blue_on_positive_half ? world::TeamColor::kYellow
                                                         : world::TeamColor::kBlue);
  }
  goal(p, f, t, +1, pos_goal);
  goal(p, f, t, -1, neg_goal);
}

void paint_robots(QPainter& p, const world::WorldFrame& frame, const PaintContext& ctx) {
  const FieldTransform& t = ctx.transform;
  const double radius = frame.field.max_robot_radius > 0 ? frame.field.max_robot_radius : 0.09;
  const QPainterPath outline = robot_outline(radius, std::min(ctx.cfg.center_to_dribbler, radius));
  QFont font = p.font();
  font.setBold(true);
  font.setPixelSize(std::max(8, static_cast<int>(radius * 1.1 * t.scale())));
  for (const auto& r : frame.robots) {
    // Unseen robots fade with their age: half opacity at once, a quarter after a second.
    const double alpha = r.seen ? 1.0 : std::max(0.25, 0.5 - 0.25 * r.age.to_seconds());
    p.save();
    p.setOpacity(alpha);
    const QPointF c = t.to_screen(r.pos);
    p.translate(c);
    p.scale(t.scale(), t.scale());
    p.setPen(QPen(QColor(20, 20, 20), 1.5 / t.scale()));
    p.setBrush(team_color(r.team));
    if (r.heading_known) {
      p.rotate(-r.heading * kDeg);
      p.drawPath(outline);
      p.setPen(QPen(QColor(20, 20, 20), 2.0 / t.scale()));
      p.drawLine(QPointF(0, 0), QPointF(radius * 0.95, 0));
    } else {
      // No orientation in the log: a plain disc, no front and no heading mark.
      p.drawEllipse(QPointF(0, 0), radius, radius);
    }
    p.restore();
    p.save();
    p.setOpacity(alpha);
    p.setFont(font);
    p.setPen(r.team == world::TeamColor::kYellow ? QColor(20, 20, 20) : QColor(250, 250, 250));
    const double rr = radius * t.scale();
    p.drawText(QRectF(c.x() - rr, c.y() - rr, 2 * rr, 2 * rr), Qt::AlignCenter,
               QString::number(r.id));
    if (!r.seen) {
      QFont small = font;
      small.setBold(false);
      small.setPixelSize(std::max(8, font.pixelSize() * 2 / 3));
      p.setFont(small);
      p.setPen(kLineWhite);
      p.drawText(QPointF(c.x() + rr, c.y() - rr),
                 QString::number(r.age.to_seconds(), 'f', 1) + " s");
    }
    p.restore();
  }
}

void paint_ball(QPainter& p, const replay::FrameView& view, const PaintContext& ctx) {
  if (!view.frame.ball) return;
  const auto& b = *view.frame.ball;
  const double r = std::max(3.0, view.frame.field.ball_radius * ctx.transform.scale());
  p.save();
  p.setOpacity(b.seen ? 1.0 : 0.45);
  p.setPen(QPen(QColor(60, 20, 0), 1));
  p.setBrush(QColor(255, 120, 0));
  const QPointF c = ctx.transform.to_screen(b.pos);
  p.drawEllipse(c, r, r);
  if (!b.seen) {
    p.setPen(kLineWhite);
    p.drawText(QPointF(c.x() + r + 2, c.y() - r),
               QString::number(b.age.to_seconds(), 'f', 1) + " s");
  }
  p.restore();
}

void paint_placement(QPainter& p, const replay::FrameView& view, const PaintContext& ctx) {
  const auto& ref = view.frame.referee;
  if (!ref.designated_position) return;
  // The placing team's colour (BALL_PLACEMENT_YELLOW / _BLUE), white if the command says
  // neither.
  QColor c = kLineWhite;
  if (ref.command == world::Command::kBallPlacementYellow)
    c = team_color(world::TeamColor::kYellow);
  if (ref.command == world::Command::kBallPlacementBlue) c = team_color(world::TeamColor::kBlue);
  const QPointF spot = ctx.transform.to_screen(*ref.designated_position);
  const double tol = std::max(4.0, 0.15 * ctx.transform.scale());  // the rules' 0.15 m
  p.save();
  if (view.frame.ball) {
    QPen way(c, 1.5, Qt::DashLine);
    p.setPen(way);
    p.drawLine(ctx.transform.to_screen(view.frame.ball->pos), spot);
  }
  p.setPen(QPen(c, 2));
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(spot, tol, tol);
  const double arm = tol * 0.6;
  p.drawLine(spot - QPointF(arm, arm), spot + QPointF(arm, arm));
  p.drawLine(spot - QPointF(arm, -arm), spot + QPointF(arm, -arm));
  // The label to the left of the spot: the ball usually lies beyond it, toward a line.
  const QString label = QStringLiteral("placement");
  const double w = p.fontMetrics().horizontalAdvance(label);
  p.drawText(QPointF(spot.x() - tol - 4 - w, spot.y() + p.fontMetrics().ascent() / 2.0), label);
  p.restore();
}

void FieldLayer::paint(QPainter& p, const QRectF& area, const world::FieldGeometry& field,
                       const world::RefereeState& referee, const FieldTransform& t,
                       qreal device_pixel_ratio) {
  const bool same = !image_.isNull() && area_ == area && transform_ == t && field_ == field &&
                    blue_on_positive_ == referee.blue_on_positive_half &&
                    ratio_ == device_pixel_ratio;
  if (!same) {
    image_ =
        QImage((area.size() * device_pixel_ratio).toSize(), QImage::Format_ARGB32_Premultiplied);
    image_.setDevicePixelRatio(device_pixel_ratio);
    QPainter ip(&image_);
    ip.setRenderHint(QPainter::Antialiasing, true);
    ip.translate(-area.topLeft());
    paint_field(ip, area, field, referee, t);
    area_ = area;
    transform_ = t;
    field_ = field;
    blue_on_positive_ = referee.blue_on_positive_half;
    ratio_ = device_pixel_ratio;
  }
  p.drawImage(area.topLeft(), image_);
}

void paint_frame(QPainter& p, const QRectF& area, const replay::FrameView& view,
                 const PaintContext& ctx, FieldLayer* layer, qreal device_pixel_ratio) {
  p.setRenderHint(QPainter::Antialiasing, true);
  if (layer) {
    layer->paint(p, area, view.frame.field, view.frame.referee, ctx.transform, device_pixel_ratio);
  } else {
    paint_field(p, area, view.frame.field, view.frame.referee, ctx.transform);
  }
  if (ctx.overlays.has(Overlay::kTrail)) paint_trail(p, view, ctx);
  if (ctx.overlays.has(Overlay::kPasses)) paint_passes(p, view, ctx);
  OverlayLabels labels;
  paint_decision(p, view, ctx, labels);
  paint_placement(p, view, ctx);
  paint_robots(p, view.frame, ctx);
  paint_ball(p, view, ctx);
  paint_labels(p, labels);
}

}  // namespace skillscope::ui
