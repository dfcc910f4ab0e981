#include "ui/referee_bar.h"

#include <cmath>
#include <cstdlib>

#include "ui/palette.h"

namespace skillscope::ui {
namespace {

QString clock(double t) {
  const bool neg = t < 0;
  const long s = static_cast<long>(std::floor(std::abs(t)));
  return QString("%1%2:%3").arg(neg ? "-" : "").arg(s / 60).arg(s % 60, 2, 10, QChar('0'));
}

QString team(const world::TeamInfo& info, const char* fallback) {
  return info.name.empty() ? QString(fallback) : QString::fromStdString(info.name);
}

}  // namespace

void paint_referee_bar(QPainter& p, const QRectF& area, const world::RefereeState& r, double t) {
  p.fillRect(area, QColor(22, 24, 28));
  QFont f = p.font();
  f.setPixelSize(std::max(11, static_cast<int>(area.height() * 0.5)));
  p.setFont(f);
  const QFontMetricsF fm(f);
  double x = area.left() + 8;
  const double cy = area.center().y();
  auto text = [&](const QString& s, const QColor& c) {
    p.setPen(c);
    p.drawText(QPointF(x, cy + fm.ascent() / 2 - 1), s);
    x += fm.horizontalAdvance(s) + 14;
  };
  text(clock(t), QColor(255, 255, 255));
  if (!r.known) {
    text(QObject::tr("no referee messages yet"), QColor(150, 150, 150));
    return;
  }
  text(team(r.yellow, "Yellow") + "  " + QString::number(r.yellow.score),
       team_color(world::TeamColor::kYellow));
  text(":", QColor(200, 200, 200));
  text(QString::number(r.blue.score) + "  " + team(r.blue, "Blue"),
       team_color(world::TeamColor::kBlue));
  text(world::stage_name(r.stage), QColor(200, 200, 200));
  text(world::command_name(r.command), r.running ? QColor(90, 220, 120) : QColor(240, 170, 60));
  if (r.stage_time_left_us)
    text(QObject::tr("%1 left").arg(clock(*r.stage_time_left_us * 1e-6)), QColor(200, 200, 200));
  if (r.blue_on_positive_half) {
    text(*r.blue_on_positive_half ? QObject::tr("blue defends +x")
                                  : QObject::tr("yellow defends +x"),
         QColor(170, 170, 170));
  }
}

RefereeBar::RefereeBar(QWidget* parent) : QWidget(parent) {
  setFixedHeight(26);
  setToolTip(tr(
      "Referee: score, stage, command (green while the ball is in play), stage time left, sides"));
}

void RefereeBar::set_state(const world::RefereeState& referee, double t) {
  referee_ = referee;
  t_ = t;
  update();
}

void RefereeBar::paintEvent(QPaintEvent*) {
  QPainter p(this);
  paint_referee_bar(p, QRectF(rect()), referee_, t_);
}

}  // namespace skillscope::ui
