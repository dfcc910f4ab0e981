#include "ui/window_shot.h"

#include <QApplication>
#include <QDockWidget>
#include <QLayout>
#include <QPixmap>

namespace skillscope::ui {
namespace {

// The first Table 1 cell that counts some episodes: the shot shows its drill-down.
void click_first_cell(Table1Panel& t) {
  for (int row = 0; row < 8; ++row) {
    const int col = Table1Panel::column_of(analyzers::Table1Column::kUsesTotal);
    if (t.table()->item(row, col) && t.table()->item(row, col)->text().toInt() > 0) {
      t.click_cell(row, col);
      return;
    }
  }
}

// A top-level window never shrinks below its layout's minimum, and the docks' minimum sizes
// can add up to more than the size asked for (1600x1000 gave 1600x1181): let the layout go
// below it, so that the picture has exactly the asked size.
void fit_to(MainWindow& window, QSize size) {
  if (auto* l = window.layout()) l->setSizeConstraint(QLayout::SetNoConstraint);
  window.setMinimumSize(0, 0);
  window.resize(size);
}

}  // namespace

QStringList panel_names() {
  return {"window", "events", "table1", "plots", "bookmarks", "variant"};
}

bool save_window_shot(MainWindow& window, const WindowShot& shot, const QString& path,
                      QString* error) {
  fit_to(window, shot.size);
  // The default layout, whatever the user's settings keep: the pictures are reproducible.
  window.reset_layout();
  window.show();
  if (!window.open_log(shot.log)) {
    *error = window.status_text();
    return false;
  }
  if (!shot.variant.isEmpty() && !window.open_variant(shot.variant)) {
    *error = window.status_text();
    return false;
  }
  // An image of the finished state: wait for the workers, then take what the timers would.
  window.host()->session()->wait();
  window.host()->poll();
  if (auto* run = window.variant_panel()->run()) {
    run->wait();
    window.variant_panel()->poll();
  }
  QApplication::processEvents();
  auto* panels = window.panels();
  panels->refresh(true);
  if (!shot.query.isEmpty() && !panels->events()->set_query(shot.query)) {
    *error = panels->events()->query_error();
    return false;
  }
  window.seek(shot.at);
  const QString dock = shot.panel == "window" ? "" : shot.panel + "_dock";
  if (!dock.isEmpty()) {
    auto* d = window.findChild<QDockWidget*>(dock);
    if (!d) {
      *error = QString("unknown panel '%1' (known: %2)").arg(shot.panel, panel_names().join(", "));
      return false;
    }
    d->show();
    d->raise();
  }
  if (shot.panel == "table1") click_first_cell(*panels->table1());
  window.seek(shot.at);
  if (shot.panel == "variant") {
    // The first divergence from `at` on, selected in the table and shown on the field with
    // B's ghost; the legend (which names the ghost) in front on the right.
    window.variant_panel()->step(shot.at - 1e-6, true);
    if (auto* legend = window.findChild<QDockWidget*>("legend_dock")) legend->raise();
  }
  fit_to(window, shot.size);
  QApplication::processEvents();
  if (!window.grab().save(path)) {
    *error = QString("%1: cannot be written").arg(path);
    return false;
  }
  return true;
}

}  // namespace skillscope::ui
