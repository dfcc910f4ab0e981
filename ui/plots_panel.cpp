#include "ui/plots_panel.h"

#include <QLegendMarker>
#include <QMouseEvent>
#include <QFont>
#include <QValueAxis>
#include <QVBoxLayout>

#include "ui/palette.h"

namespace skillscope::ui {
namespace {

QList<QPointF> points(const replay::Points& p) {
  QList<QPointF> out;
  out.reserve(static_cast<qsizetype>(p.size()));
  for (const auto& [t, v] : p) out.append(QPointF(t, v));
  return out;
}

QValueAxis* axis(QChart* chart, Qt::Alignment where) {
  for (QAbstractAxis* a : chart->axes(where == Qt::AlignBottom ? Qt::Horizontal : Qt::Vertical)) {
    return static_cast<QValueAxis*>(a);
  }
  return nullptr;
}

}  // namespace

void SeekChartView::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton && chart()->plotArea().contains(e->position())) {
    Q_EMIT seekRequested(chart()->mapToValue(e->position()).x());
  }
  QChartView::mousePressEvent(e);
}

PlotsPanel::PlotsPanel(double m_exit, QWidget* parent) : QWidget(parent), m_exit_(m_exit) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  const QColor yellow = category_color(replay::Category::kYellow),
               blue = category_color(replay::Category::kBlue);
  add_plot(tr("E(pt) of the carrier"), {{tr("yellow"), yellow}, {tr("blue"), blue}}, 0, 1);
  add_plot(tr("ball speed (m/s)"), {{tr("ball"), QColor(255, 140, 30)}}, 0, 6);
  add_plot(tr("d_rho, d_T against M_exit (m)"),
           {{"d_rho", QColor(230, 230, 230)},
            {"d_T", category_color(replay::Category::kThreat)},
            {"M_exit", Qt::gray}},
           0, 1.5);
  add_plot(tr("possession (+1 yellow, -1 blue)"), {{tr("team"), QColor(120, 200, 120)}}, -1.2, 1.2);
  for (auto* v : views_) {
    layout->addWidget(v, 1);
    connect(v, &SeekChartView::seekRequested, this, &PlotsPanel::seekRequested);
  }
}

SeekChartView* PlotsPanel::add_plot(const QString& title,
                                    const std::vector<std::pair<QString, QColor>>& lines, double y0,
                                    double y1) {
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->setTheme(QChart::ChartThemeDark);
  chart->legend()->setAlignment(Qt::AlignRight);
  chart->setMargins(QMargins(2, 2, 2, 2));
  auto* x = new QValueAxis;
  auto* y = new QValueAxis;
  y->setRange(y0, y1);
  // Three short labels fit a plot a few lines high (four long ones were elided to "...").
  y->setTickCount(3);
  y->setLabelFormat("%.1f");
  QFont small = y->labelsFont();
  small.setPointSizeF(small.pointSizeF() * 0.8);
  y->setLabelsFont(small);
  x->setLabelFormat("%.0f");
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  for (const auto& [name, colour] : lines) {
    auto* s = new QLineSeries;
    s->setName(name);
    s->setPen(QPen(colour, 1.5));
    chart->addSeries(s);
    s->attachAxis(x);
    s->attachAxis(y);
  }
  auto* cursor = new QLineSeries;
  cursor->setPen(QPen(Qt::white, 1));
  chart->addSeries(cursor);
  cursor->attachAxis(x);
  cursor->attachAxis(y);
  chart->legend()->markers(cursor).front()->setVisible(false);
  const int k = static_cast<int>(views_.size());
  y_range_[k][0] = y0;
  y_range_[k][1] = y1;
  auto* view = new SeekChartView(chart);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumHeight(40);
  view->setToolTip(tr("Click to go to that time"));
  views_.push_back(view);
  cursors_.push_back(cursor);
  return view;
}

QLineSeries* PlotsPanel::series(int plot, int index) const {
  const auto list = views_[static_cast<std::size_t>(plot)]->chart()->series();
  return index < list.size() ? static_cast<QLineSeries*>(list[index]) : nullptr;
}

void PlotsPanel::set_series(const replay::PlotSeries& s) {
  const replay::Points* data[4][3] = {{&s.e_yellow, &s.e_blue, nullptr},
                                      {&s.ball_speed, nullptr, nullptr},
                                      {&s.d_rho, &s.d_t, nullptr},
                                      {&s.possession, nullptr, nullptr}};
  for (int p = 0; p < plot_count(); ++p) {
    for (int i = 0; i < 3 && data[p][i]; ++i) series(p, i)->replace(points(*data[p][i]));
    axis(views_[static_cast<std::size_t>(p)]->chart(), Qt::AlignBottom)
        ->setRange(s.t0, std::max(s.t1, s.t0 + 1e-3));
  }
  series(2, 2)->replace(QList<QPointF>{{s.t0, m_exit_}, {s.t1, m_exit_}});
  // The y axes fit what the window shows (possession keeps its fixed -1 .. +1).
  const replay::Points m_exit{{s.t0, m_exit_}};
  const std::pair<double, double> fits[3] = {
      replay::fit_y_range({&s.e_yellow, &s.e_blue}, 0, 1, 0.1, 0),
      replay::fit_y_range({&s.ball_speed}, 0, 6, 0.5, 0),
      replay::fit_y_range({&s.d_rho, &s.d_t, &m_exit}, 0, 1.5, 0.2, 0)};
  for (int p = 0; p < 3; ++p) {
    y_range_[p][0] = fits[p].first;
    y_range_[p][1] = fits[p].second;
    axis(views_[static_cast<std::size_t>(p)]->chart(), Qt::AlignLeft)
        ->setRange(fits[p].first, fits[p].second);
  }
  set_cursor(cursor_);
}

void PlotsPanel::set_cursor(double t) {
  cursor_ = t;
  for (std::size_t p = 0; p < cursors_.size(); ++p) {
    cursors_[p]->replace(QList<QPointF>{{t, y_range_[p][0]}, {t, y_range_[p][1]}});
  }
}

QPoint PlotsPanel::point_of(int plot, double t) const {
  auto* chart = views_[static_cast<std::size_t>(plot)]->chart();
  const double y = (y_range_[plot][0] + y_range_[plot][1]) / 2;
  return views_[static_cast<std::size_t>(plot)]->mapFromScene(chart->mapToPosition(QPointF(t, y)));
}

}  // namespace skillscope::ui
