// Plots synced to the replay cursor (Qt Charts): E(pt) of each team's carrier, the ball's
// speed, d_rho and d_T against M_exit, and possession, over the range the timeline shows.
// The cursor line follows the clock; clicking a plot seeks there.
#pragma once

#include <QChartView>
#include <QLineSeries>
#include <QWidget>
#include <vector>

#include "analyzers/replay/plot_series.h"

namespace skillscope::ui {

// A chart view whose clicks seek.
class SeekChartView : public QChartView {
  Q_OBJECT

 public:
  using QChartView::QChartView;

 Q_SIGNALS:
  void seekRequested(double t);

 protected:
  void mousePressEvent(QMouseEvent* e) override;
};

class PlotsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlotsPanel(double m_exit, QWidget* parent = nullptr);
  void set_series(const replay::PlotSeries& series);
  void set_cursor(double t);
  // The y axis' range of a plot (0 E, 1 ball speed, 2 d_rho and d_T, 3 possession).
  std::pair<double, double> y_range(int plot) const {
    return {y_range_[plot][0], y_range_[plot][1]};
  }
  double cursor() const { return cursor_; }
  const std::vector<SeekChartView*>& views() const { return views_; }
  // The x of time t in a plot's view coordinates (tests click there).
  QPoint point_of(int plot, double t) const;
  int plot_count() const { return static_cast<int>(views_.size()); }
  QLineSeries* series(int plot, int index) const;

 Q_SIGNALS:
  void seekRequested(double t);

 private:
  SeekChartView* add_plot(const QString& title,
                          const std::vector<std::pair<QString, QColor>>& lines, double y0,
                          double y1);
  std::vector<SeekChartView*> views_;
  std::vector<QLineSeries*> cursors_;
  double m_exit_;
  double cursor_ = 0;
  double y_range_[4][2] = {};
};

}  // namespace skillscope::ui
