// The skill overlays of the field view (docs/gui.md lists each with its paper reference).
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/skills/skills.h"
#include "ui/field_painter.h"
#include "ui/palette.h"

namespace skillscope::ui {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

QString num(double v, int decimals = 2) { return QString::number(v, 'f', decimals); }

void label(OverlayLabels& out, const QPointF& at, const QString& text, const QColor& accent) {
  out.push_back(OverlayLabel{at, text, accent});
}

void arrow(QPainter& p, const QPointF& from, const QPointF& to, double head) {
  p.drawLine(from, to);
  const QPointF d = to - from;
  const double len = std::hypot(d.x(), d.y());
  if (len < 1e-6) return;
  const QPointF u = d / len, n(-u.y(), u.x());
  QPolygonF tip;
  tip << to << to - u * head + n * head * 0.5 << to - u * head - n * head * 0.5;
  p.setBrush(p.pen().color());
  p.drawPolygon(tip);
  p.setBrush(Qt::NoBrush);
}

const world::RobotState* find_robot(const world::WorldFrame& f, world::TeamColor team,
                                    std::uint32_t id) {
  for (const auto& r : f.robots) {
    if (r.team == team && r.id == id) return &r;
  }
  return nullptr;
}

// P of eq. (2): the carrier's and the closest opponent's distances to the ball.
void paint_threat(QPainter& p, OverlayLabels& labels, const world::RobotState& rho,
                  const world::WorldFrame& f, const skills::Decision& d, const PaintContext& ctx) {
  const FieldTransform& t = ctx.transform;
  const QPointF ball = t.to_screen(f.ball->pos);
  const QColor threat = d.threat.threat ? QColor(235, 50, 80) : QColor(200, 200, 200);
  p.setPen(QPen(team_color(rho.team), 2));
  p.drawLine(t.to_screen(rho.pos), ball);
  if (d.threat.opponent) {
    if (const auto* opp = find_robot(f, world::opponent(rho.team), *d.threat.opponent)) {
      p.setPen(QPen(threat, 2, Qt::DashLine));
      p.drawLine(t.to_screen(opp->pos), ball);
    }
  }
  const double m = ctx.cfg.m_exit * t.scale();
  p.setPen(QPen(threat, 1.5, Qt::DotLine));
  p.drawEllipse(ball, m, m);
  QString text = "d_rho " + num(d.threat.d_rho) + " m";
  if (d.threat.d_t) text += "  d_T " + num(*d.threat.d_t) + " m";
  text += d.threat.threat ? "  P" : "  not P";
  label(labels, ball + QPointF(m + 6, m + 6), text, threat);
}

// The cone of eq. (1): headings within acos(a) of the target count as aligned.
void paint_alignment(QPainter& p, const world::RobotState& rho, const skills::Decision& d,
                     const PaintContext& ctx) {
  const FieldTransform& t = ctx.transform;
  const double half = std::acos(std::clamp(ctx.cfg.align_cos, -1.0, 1.0));
  const double reach = std::clamp((d.target.point - rho.pos).norm(), 0.5, 3.0) * t.scale();
  const QPointF c = t.to_screen(rho.pos);
  QPainterPath cone;
  cone.moveTo(c);
  cone.arcTo(QRectF(c.x() - reach, c.y() - reach, 2 * reach, 2 * reach),
             (rho.heading - half) * kDeg, 2 * half * kDeg);
  cone.closeSubpath();
  const QColor col = d.alignment.aligned ? QColor(90, 220, 120) : QColor(220, 220, 220);
  p.setPen(QPen(col, 1));
  p.setBrush(QColor(col.red(), col.green(), col.blue(), 45));
  p.drawPath(cone);
  p.setBrush(Qt::NoBrush);
}

void paint_target(QPainter& p, OverlayLabels& labels, const world::WorldFrame& f,
                  const skills::Decision& d, const PaintContext& ctx) {
  const FieldTransform& t = ctx.transform;
  const QPointF pt = t.to_screen(d.target.point);
  const QPointF ball = t.to_screen(f.ball->pos);
  const QColor col(255, 235, 120);
  p.setPen(QPen(col, 1.5, Qt::DashLine));
  p.drawLine(ball, pt);
  p.setPen(QPen(col, 2));
  p.drawLine(pt + QPointF(-7, -7), pt + QPointF(7, 7));
  p.drawLine(pt + QPointF(-7, 7), pt + QPointF(7, -7));
  const auto& e = d.evaluation;
  label(labels, pt + QPointF(10, -26),
        QString("%1  E %2 = %3 x %4 x %5")
            .arg(skills::target_kind_name(d.target.kind))
            .arg(num(e.e))
            .arg(num(e.f_angle))
            .arg(num(e.f_intercept))
            .arg(num(e.f_distance)),
        col);
}

// D_R's circle: the robot turns round the ball at R = centre-to-dribbler + r_b, its heading
// offset by phi of eq. (5).
void paint_rotate(QPainter& p, OverlayLabels& labels, const world::RobotState& rho,
                  const world::WorldFrame& f, const skills::DecisionRow& row,
                  const PaintContext& ctx) {
  const FieldTransform& t = ctx.transform;
  const double R = ctx.cfg.dribble_radius();
  const QPointF ball = t.to_screen(f.ball->pos);
  const QColor col = skill_color(skills::Skill::kDribbleRotate);
  p.setPen(QPen(col, 1.5, Qt::DashLine));
  p.drawEllipse(ball, R * t.scale(), R * t.scale());
  const double omega =
      row.command.angular_velocity ? std::abs(*row.command.angular_velocity) : ctx.cfg.rotate_omega;
  const double phi = skills::dribble_heading_offset(omega, R, ctx.cfg.mu, ctx.cfg.g);
  label(labels, t.to_screen(rho.pos) + QPointF(14, 14), "phi " + num(phi * kDeg, 1) + " deg", col);
}

void paint_path(QPainter& p, const skills::DecisionRow& row, const world::RobotState& rho,
                const PaintContext& ctx) {
  const auto& path = row.command.path;
  if (path.empty()) return;
  const FieldTransform& t = ctx.transform;
  const QColor col = skill_color(row.decision.skill);
  QPolygonF line;
  line << t.to_screen(rho.pos);
  for (const auto& w : path) line << t.to_screen(w);
  p.setPen(QPen(col, 2));
  p.drawPolyline(line);
  p.setBrush(col);
  for (const auto& w : path) p.drawEllipse(t.to_screen(w), 3, 3);
  p.setBrush(Qt::NoBrush);
}

void paint_command(QPainter& p, OverlayLabels& labels, const skills::DecisionRow& row,
                   const world::WorldFrame& f, const PaintContext& ctx) {
  const FieldTransform& t = ctx.transform;
  const auto& c = row.command;
  const QColor col(230, 230, 255);
  const QPointF at = t.to_screen(c.target_location);
  const double r = 0.09 * t.scale();
  p.setPen(QPen(col, 1.5, Qt::DotLine));
  p.drawEllipse(at, r, r);
  p.drawLine(at, at + QPointF(std::cos(c.target_angle), -std::sin(c.target_angle)) * r * 1.6);
  if (c.kick_speed && f.ball) {
    const QPointF ball = t.to_screen(f.ball->pos);
    const double len = *c.kick_speed * 0.15 * t.scale();
    p.setPen(QPen(skill_color(skills::Skill::kKick), 2.5));
    arrow(p, ball, ball + QPointF(std::cos(c.target_angle), -std::sin(c.target_angle)) * len, 9);
    label(labels, ball + QPointF(8, 8), "kick " + num(*c.kick_speed, 1) + " m/s",
          skill_color(skills::Skill::kKick));
  }
}

// Config B's decision as a ghost beside A's: its target, the pass or shot line and the
// skill's path, dashed and translucent in one colour, with its skill and E.
void paint_variant_ghost(QPainter& p, OverlayLabels& labels, const replay::FrameView& view,
                         const PaintContext& ctx) {
  const auto& row = *view.variant_decision;
  const auto* rho = find_robot(view.frame, row.team, row.robot);
  if (!rho || !view.frame.ball) return;
  const FieldTransform& t = ctx.transform;
  QColor col = variant_ghost_color();
  QColor faint = col;
  faint.setAlpha(150);
  const QPointF pt = t.to_screen(row.decision.target.point);
  const QPointF ball = t.to_screen(view.frame.ball->pos);
  p.setPen(QPen(faint, 2, Qt::DashDotLine));
  p.drawLine(ball, pt);
  p.drawEllipse(pt, 8, 8);
  p.drawLine(pt + QPointF(-5, 0), pt + QPointF(5, 0));
  p.drawLine(pt + QPointF(0, -5), pt + QPointF(0, 5));
  if (!row.command.path.empty()) {
    QPolygonF line;
    line << t.to_screen(rho->pos);
    for (const auto& w : row.command.path) line << t.to_screen(w);
    p.setPen(QPen(faint, 2, Qt::DashLine));
    p.drawPolyline(line);
    for (const auto& w : row.command.path) p.drawEllipse(t.to_screen(w), 3, 3);
  }
  const double r = 0.17 * t.scale();
  const QPointF c = t.to_screen(rho->pos);
  p.setPen(QPen(faint, 2, Qt::DashLine));
  p.drawEllipse(c, r, r);
  label(labels, pt + QPointF(10, 8),
        QString("B: %1  %2  E %3")
            .arg(skills::skill_name(row.decision.skill))
            .arg(skills::sda_branch_reason(row.decision.branch))
            .arg(num(row.decision.evaluation.e)),
        col);
}

}  // namespace

void paint_labels(QPainter& p, const OverlayLabels& labels) {
  for (const auto& [at, text, accent] : labels) {
    const QFontMetricsF fm(p.font());
    const QRectF box = fm.boundingRect(text).adjusted(-4, -2, 4, 2).translated(at);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(20, 22, 26, 210));
    p.drawRoundedRect(box, 3, 3);
    p.setPen(QPen(accent, 1));
    p.setBrush(Qt::NoBrush);
    p.drawRoundedRect(box, 3, 3);
    p.setPen(QColor(240, 240, 240));
    p.drawText(box, Qt::AlignCenter, text);
  }
}

void paint_trail(QPainter& p, const replay::FrameView& view, const PaintContext& ctx) {
  for (std::size_t i = 1; i < view.trail.size(); ++i) {
    const double fade = 1.0 - std::min(1.0, view.trail[i].age);
    p.setPen(QPen(QColor(255, 140, 30, static_cast<int>(40 + 200 * fade)), 2));
    p.drawLine(ctx.transform.to_screen(view.trail[i - 1].pos),
               ctx.transform.to_screen(view.trail[i].pos));
  }
}

void paint_passes(QPainter& p, const replay::FrameView& view, const PaintContext& ctx) {
  for (const auto& rp : view.passes) {
    QColor col = category_color(replay::pass_category(rp.pass));
    col.setAlphaF(std::clamp(1.0 - rp.age / 5.0, 0.3, 1.0));
    p.setPen(QPen(col, 2.5));
    arrow(p, ctx.transform.to_screen(rp.pass.kick.position),
          ctx.transform.to_screen(rp.pass.end_position), 10);
  }
}

void paint_decision(QPainter& p, const replay::FrameView& view, const PaintContext& ctx,
                    OverlayLabels& labels) {
  if (ctx.overlays.has(Overlay::kVariant) && view.variant_decision) {
    p.save();
    paint_variant_ghost(p, labels, view, ctx);
    p.restore();
  }
  if (!view.decision || !view.frame.ball) return;
  const auto& row = *view.decision;
  const auto* rho = find_robot(view.frame, row.team, row.robot);
  if (!rho) return;
  const auto& d = row.decision;
  const OverlaySet& o = ctx.overlays;
  p.save();
  if (o.has(Overlay::kAlignment)) paint_alignment(p, *rho, d, ctx);
  if (o.has(Overlay::kThreat)) paint_threat(p, labels, *rho, view.frame, d, ctx);
  if (o.has(Overlay::kRotate) && d.skill == skills::Skill::kDribbleRotate)
    paint_rotate(p, labels, *rho, view.frame, row, ctx);
  if (o.has(Overlay::kPath)) paint_path(p, row, *rho, ctx);
  if (o.has(Overlay::kCommand)) paint_command(p, labels, row, view.frame, ctx);
  if (o.has(Overlay::kTarget)) paint_target(p, labels, view.frame, d, ctx);
  if (o.has(Overlay::kSkill)) {
    const QColor col = skill_color(d.skill);
    const QPointF c = ctx.transform.to_screen(rho->pos);
    const double r = 0.13 * ctx.transform.scale();
    p.setPen(QPen(col, 3));
    p.drawEllipse(c, r, r);
    label(
        labels, c + QPointF(-r, -r - 22),
        QString("%1  %2").arg(skills::skill_name(d.skill)).arg(skills::sda_branch_reason(d.branch)),
        col);
  }
  p.restore();
}

}  // namespace skillscope::ui
