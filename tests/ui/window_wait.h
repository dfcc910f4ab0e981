// Waits of the widget tests on a condition, never on a fixed time: the event loop runs
// (the host's and the panels' timers fire) until the window shows what a test checks.
#pragma once

#include <QTest>

#include "ui/main_window.h"

namespace skillscope::testing {

// Until every worker of the window's session has finished and the window has taken the
// last of it (its first frame shown, the progress bar gone); false after `timeout_ms`.
inline bool wait_until_settled(ui::MainWindow& w, int timeout_ms = 60000) {
  return QTest::qWaitFor(
      [&] {
        return w.host()->session() && w.host()->progress().all_done() &&
               w.current_index().has_value();
      },
      timeout_ms);
}

}  // namespace skillscope::testing
