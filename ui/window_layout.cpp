#include "ui/window_layout.h"

#include <QDockWidget>
#include <QSettings>
#include <algorithm>

namespace skillscope::ui {
namespace {

// The default order of the tabs; docks of other names follow in the order they were made.
const char* const kOrder[] = {"legend_dock", "events_dock",    "table1_dock",
                              "plots_dock",  "bookmarks_dock", "variant_dock"};
// Shown by default; the variant dock opens with a variant.
const char* const kShown[] = {"legend_dock", "events_dock", "table1_dock", "plots_dock",
                              "bookmarks_dock"};

bool listed(const char* const* begin, const char* const* end, const QString& name) {
  return std::any_of(begin, end, [&](const char* n) { return name == n; });
}

}  // namespace

void apply_default_layout(QMainWindow& window) {
  QList<QDockWidget*> docks;
  for (const char* name : kOrder)
    if (auto* d = window.findChild<QDockWidget*>(name)) docks.push_back(d);
  for (QDockWidget* d : window.findChildren<QDockWidget*>())
    if (!docks.contains(d)) docks.push_back(d);
  if (docks.isEmpty()) return;
  // Straight into the first one's tabs: docks side by side in a column, even for a moment,
  // would make the window as tall as their minimum heights added up.
  for (QDockWidget* d : docks) d->setFloating(false);
  window.addDockWidget(Qt::RightDockWidgetArea, docks.front());
  for (int i = 1; i < docks.size(); ++i) window.tabifyDockWidget(docks.front(), docks[i]);
  for (QDockWidget* d : docks) {
    const QString name = d->objectName();
    d->setVisible(listed(std::begin(kShown), std::end(kShown), name) ||
                  !listed(std::begin(kOrder), std::end(kOrder), name));
  }
  if (auto* events = window.findChild<QDockWidget*>("events_dock")) events->raise();
  const int width = std::clamp(static_cast<int>(window.width() * 0.28), 340, 520);
  window.resizeDocks({docks.front()}, {width}, Qt::Horizontal);
}

void save_layout(QMainWindow& window, const QString& key) {
  QSettings().setValue(key, window.saveState(kLayoutVersion));
}

bool restore_layout(QMainWindow& window, const QString& key) {
  const QByteArray state = QSettings().value(key).toByteArray();
  return !state.isEmpty() && window.restoreState(state, kLayoutVersion);
}

}  // namespace skillscope::ui
