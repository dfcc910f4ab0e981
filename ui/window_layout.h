// The window's dock layout: the default one, where the field takes most of the window and
// the panels share one column on its right as tabs, and the user's own, kept in QSettings.
#pragma once

#include <QMainWindow>
#include <QString>

namespace skillscope::ui {

// The version saveState() stamps on a layout; a layout saved by another version (the
// earlier default put the events under the field) is not restored.
inline constexpr int kLayoutVersion = 1;
// The QSettings keys: the layout kept between runs, and the one View > Save layout keeps.
inline constexpr const char* kLastLayoutKey = "window/state";
inline constexpr const char* kSavedLayoutKey = "layout/saved";

// Every dock of `window` in the right-hand column, tabbed (the legend, events, Table 1,
// plots, bookmarks, variant, then any other), about 28% of the window wide (340 to 520
// pixels), the events in front; the legend, events, Table 1, plots and bookmarks shown.
void apply_default_layout(QMainWindow& window);
// Saves the docks' places, sizes and visibility under `key`.
void save_layout(QMainWindow& window, const QString& key);
// Restores what save_layout kept under `key`; false when there is none (or of another
// version), and the layout stays as it is.
bool restore_layout(QMainWindow& window, const QString& key);

}  // namespace skillscope::ui
