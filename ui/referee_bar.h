// The strip over the field: team names and score, stage, command, stage time left, which
// half each team defends, and the replay clock.
#pragma once

#include <QPainter>
#include <QWidget>

#include "core/world/referee_state.h"

namespace skillscope::ui {

// Shared by the widget and --screenshot.
void paint_referee_bar(QPainter& p, const QRectF& area, const world::RefereeState& referee,
                       double t);

class RefereeBar : public QWidget {
  Q_OBJECT

 public:
  explicit RefereeBar(QWidget* parent = nullptr);
  void set_state(const world::RefereeState& referee, double t);
  QSize sizeHint() const override { return {800, 26}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  world::RefereeState referee_;
  double t_ = 0;
};

}  // namespace skillscope::ui
