// The window's layout: the field takes most of a 1600x1000 window by default, the panels
// share a column as tabs, and a layout the user saves comes back (and a reset undoes it).
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QSettings>

#include "tests/analyzers/replay/replay_test_support.h"
#include "ui/main_window.h"
#include "ui/window_layout.h"

namespace skillscope::ui {
namespace {

GuiOptions options() {
  GuiOptions o;
  o.replay = testing::default_options();
  o.dialogs = false;
  return o;
}

QDockWidget* dock(MainWindow& w, const char* name) { return w.findChild<QDockWidget*>(name); }

void show_at(MainWindow& w, int width, int height) {
  w.resize(width, height);
  w.show();
  QApplication::processEvents();
}

TEST(WindowLayout, FieldTakesAtLeastSixtyPercentOfA1600By1000WindowByDefault) {
  MainWindow w(options());
  show_at(w, 1600, 1000);
  // The panels' minimum heights do not add up: the window is the size asked for.
  EXPECT_EQ(w.size(), QSize(1600, 1000));
  EXPECT_GE(w.field_view()->width(), 0.6 * 1600) << w.field_view()->width();
  // And most of the height: no panel sits under the field.
  EXPECT_GE(w.field_view()->height(), 0.5 * 1000) << w.field_view()->height();
  for (const char* name : {"legend_dock", "events_dock", "table1_dock", "plots_dock",
                           "bookmarks_dock", "variant_dock"}) {
    ASSERT_TRUE(dock(w, name)) << name;
    EXPECT_EQ(w.dockWidgetArea(dock(w, name)), Qt::RightDockWidgetArea) << name;
  }
  // Tabbed, the events in front.
  EXPECT_TRUE(w.tabifiedDockWidgets(dock(w, "legend_dock")).contains(dock(w, "events_dock")));
  EXPECT_FALSE(dock(w, "events_dock")->visibleRegion().isEmpty());
  EXPECT_TRUE(dock(w, "table1_dock")->visibleRegion().isEmpty());
}

TEST(WindowLayout, SavedLayoutIsRestoredAndResetGivesTheDefaultBack) {
  MainWindow w(options());
  show_at(w, 1600, 1000);
  QDockWidget* events = dock(w, "events_dock");
  w.addDockWidget(Qt::BottomDockWidgetArea, events);
  dock(w, "plots_dock")->hide();
  QApplication::processEvents();
  w.save_layout();

  w.reset_layout();
  QApplication::processEvents();
  EXPECT_EQ(w.dockWidgetArea(events), Qt::RightDockWidgetArea);
  EXPECT_TRUE(dock(w, "plots_dock")->isVisible());
  EXPECT_GE(w.field_view()->width(), 0.6 * 1600);

  ASSERT_TRUE(w.restore_layout());
  QApplication::processEvents();
  EXPECT_EQ(w.dockWidgetArea(events), Qt::BottomDockWidgetArea);
  EXPECT_FALSE(dock(w, "plots_dock")->isVisible());
}

TEST(WindowLayout, LayoutLeftAtCloseComesBackInTheNextWindow) {
  {
    MainWindow w(options());
    show_at(w, 1600, 1000);
    w.addDockWidget(Qt::LeftDockWidgetArea, dock(w, "table1_dock"));
    w.close();
  }
  MainWindow next(options());
  show_at(next, 1600, 1000);
  EXPECT_EQ(next.dockWidgetArea(dock(next, "table1_dock")), Qt::LeftDockWidgetArea);
}

TEST(WindowLayout, LayoutOfAnotherVersionIsNotRestored) {
  {
    MainWindow w(options());
    show_at(w, 1600, 1000);
    w.addDockWidget(Qt::BottomDockWidgetArea, dock(w, "events_dock"));
    QSettings().setValue(kLastLayoutKey, w.saveState(0));  // as the earlier default saved it
  }
  MainWindow next(options());
  show_at(next, 1600, 1000);
  EXPECT_EQ(next.dockWidgetArea(dock(next, "events_dock")), Qt::RightDockWidgetArea);
  EXPECT_GE(next.field_view()->width(), 0.6 * 1600);
}

TEST(WindowLayout, NoSavedLayoutLeavesTheLayoutAsItIs) {
  MainWindow w(options());
  show_at(w, 1600, 1000);
  EXPECT_FALSE(w.restore_layout());
  EXPECT_EQ(w.dockWidgetArea(dock(w, "events_dock")), Qt::RightDockWidgetArea);
}

TEST(WindowLayout, HidePanelsGivesTheFieldTheWholeWidthAndShowsThemAgain) {
  MainWindow w(options());
  show_at(w, 1600, 1000);
  w.action("panels_toggle")->trigger();
  QApplication::processEvents();
  EXPECT_FALSE(dock(w, "events_dock")->isVisible());
  EXPECT_GE(w.field_view()->width(), 1600 - 20);
  w.action("panels_toggle")->trigger();
  QApplication::processEvents();
  EXPECT_TRUE(dock(w, "events_dock")->isVisible());
  EXPECT_TRUE(dock(w, "legend_dock")->isVisible());
}

}  // namespace
}  // namespace skillscope::ui
