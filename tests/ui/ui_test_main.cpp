// GoogleTest main for the widget tests: one QApplication on the offscreen platform, with
// settings kept in a temporary folder so that tests never touch the user's.
#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <cstdlib>

#include "tests/support/temp_dir.h"

namespace {

// Every test starts from fresh settings, as a test run by itself does: the layout, the
// overlays and the events panel's filters a test leaves behind are not the next one's.
class FreshSettings : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo&) override { QSettings().clear(); }
};

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  skillscope::testing::TempDir config;
  setenv("XDG_CONFIG_HOME", config.path().c_str(), 1);
  setenv("XDG_DATA_HOME", config.path().c_str(), 1);  // bookmark sidecars
  QApplication app(argc, argv);
  QApplication::setOrganizationName("skillscope-tests");
  QApplication::setApplicationName("ui_tests");
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::UnitTest::GetInstance()->listeners().Append(new FreshSettings);
  return RUN_ALL_TESTS();
}
