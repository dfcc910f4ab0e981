// Shift+drag on the timeline selects a time range that Table 1 (Ctrl+T) and clip export
// use; a plain drag still seeks, a Shift+click clears the selection.
#include <gtest/gtest.h>

#include <algorithm>

#include <QApplication>
#include <QLineSeries>
#include <QMouseEvent>
#include <QTest>

#include "tests/analyzers/replay/replay_test_support.h"
#include "tests/ui/window_wait.h"
#include "ui/main_window.h"

namespace skillscope::ui {
namespace {

void send(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButtons buttons,
          Qt::KeyboardModifiers mods) {
  QMouseEvent e(type, at, w->mapToGlobal(at), Qt::LeftButton, buttons, mods);
  QApplication::sendEvent(w, &e);
}

void drag(QWidget* w, double x0, double x1, int y, Qt::KeyboardModifiers mods) {
  send(w, QEvent::MouseButtonPress, QPointF(x0, y), Qt::LeftButton, mods);
  send(w, QEvent::MouseMove, QPointF((x0 + x1) / 2, y), Qt::LeftButton, mods);
  send(w, QEvent::MouseMove, QPointF(x1, y), Qt::LeftButton, mods);
  send(w, QEvent::MouseButtonRelease, QPointF(x1, y), Qt::NoButton, mods);
}

class TimelineRange : public ::testing::Test {
 protected:
  void SetUp() override {
    GuiOptions o;
    o.replay = testing::default_options();
    o.replay.decisions = false;
    o.dialogs = false;
    w_ = std::make_unique<MainWindow>(o);
    w_->resize(1500, 950);
    w_->show();
    ASSERT_TRUE(w_->open_log(QString::fromStdString(testing::sample_log())));
    ASSERT_TRUE(testing::wait_until_settled(*w_));
    w_->timeline()->set_visible_range(0, 60);
  }
  std::unique_ptr<MainWindow> w_;
};

TEST_F(TimelineRange, ShiftDragSelectsARangeThatTable1AndClipExportUseWithoutSeeking) {
  auto* tl = w_->timeline();
  w_->seek(5);
  const int y = tl->lane_y(replay::LaneKind::kKicks);
  const double x0 = tl->x_of(30), x1 = tl->x_of(12);  // dragged leftwards
  drag(tl, x0, x1, y, Qt::ShiftModifier);
  const auto sel = tl->selection();
  ASSERT_TRUE(sel.has_value());
  EXPECT_NEAR(sel->first, tl->t_of(x1), 1e-9);
  EXPECT_NEAR(sel->second, tl->t_of(x0), 1e-9);
  EXPECT_NEAR(sel->first, 12, 0.2);
  EXPECT_NEAR(w_->playback()->time(), 5, 1e-9);  // selecting does not seek

  w_->action("table_view_range")->trigger();
  const auto range = w_->panels()->table1()->range();
  ASSERT_TRUE(range.has_value());
  ASSERT_EQ(range->spans.size(), 1u);
  EXPECT_DOUBLE_EQ(range->spans[0].first, sel->first);
  EXPECT_DOUBLE_EQ(range->spans[0].second, sel->second);

  const auto clips = w_->panels()->export_clips();
  ASSERT_EQ(clips.size(), 1u);
  EXPECT_DOUBLE_EQ(clips[0].t0, sel->first);
  EXPECT_DOUBLE_EQ(clips[0].t1, sel->second);
}

TEST_F(TimelineRange, APlainDragSeeksAndAShiftClickClearsTheSelection) {
  auto* tl = w_->timeline();
  const int y = tl->lane_y(replay::LaneKind::kKicks);
  drag(tl, tl->x_of(10), tl->x_of(20), y, Qt::ShiftModifier);
  ASSERT_TRUE(tl->selection().has_value());
  drag(tl, tl->x_of(40), tl->x_of(44), y, Qt::NoModifier);
  EXPECT_NEAR(w_->playback()->time(), tl->t_of(tl->x_of(44)), 0.05);
  EXPECT_TRUE(tl->selection().has_value());  // a plain drag keeps it
  drag(tl, tl->x_of(30), tl->x_of(30) + 1, y, Qt::ShiftModifier);
  EXPECT_FALSE(tl->selection().has_value());
  // Without a selection, Ctrl+T takes the range the timeline shows again.
  w_->action("table_view_range")->trigger();
  const auto range = w_->panels()->table1()->range();
  ASSERT_TRUE(range.has_value());
  EXPECT_DOUBLE_EQ(range->spans.at(0).first, tl->visible_range().first);
}

// The plots' y axes follow the values of the window the timeline shows.
TEST_F(TimelineRange, PlotYAxesFitTheValuesInView) {
  auto* plots = w_->panels()->plots();
  auto max_speed = [&] {
    double m = 0;
    for (const QPointF& p : plots->series(1, 0)->points()) m = std::max(m, p.y());
    return m;
  };
  for (auto [t0, t1] : {std::pair{0.0, 60.0}, std::pair{20.0, 24.0}}) {
    w_->timeline()->set_visible_range(t0, t1);
    w_->panels()->refresh_plots();
    const double top = max_speed();
    ASSERT_GT(top, 0) << t0;
    const auto [lo, hi] = plots->y_range(1);
    EXPECT_GE(lo, 0);
    EXPECT_GT(hi, top) << t0;                    // every value inside
    EXPECT_LT(hi, top + 0.2 * top + 0.5) << t0;  // and no fixed 6 m/s ceiling
    const auto [dlo, dhi] = plots->y_range(2);
    EXPECT_GT(dhi, w_->host()->session()->skills_config().m_exit);  // M_exit stays in view
    EXPECT_EQ(plots->y_range(3), std::make_pair(-1.2, 1.2));        // possession keeps its axis
  }
}

}  // namespace
}  // namespace skillscope::ui
