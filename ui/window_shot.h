// The whole replay window with one analysis panel in front, rendered off screen to an
// image (skillscope-gui --screenshot OUT --panel NAME): the docs' pictures of each panel.
#pragma once

#include <QSize>
#include <QString>
#include <QStringList>

#include "ui/main_window.h"

namespace skillscope::ui {

// "window", "events", "table1", "plots", "bookmarks", "variant".
QStringList panel_names();

struct WindowShot {
  QString log, panel = "window", query;  // query: the events panel's filter
  QString variant;                       // config B for the variant view; empty: none
  double at = 0;
  QSize size{1600, 1000};
};

// Opens the log in `window`, waits for every worker, shows `at` with the panel raised and
// writes the window to `path`; false with the reason in `error`.
bool save_window_shot(MainWindow& window, const WindowShot& shot, const QString& path,
                      QString* error);

}  // namespace skillscope::ui
