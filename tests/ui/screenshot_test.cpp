#include "ui/screenshot.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QImage>

#include "tests/support/temp_dir.h"

namespace skillscope::ui {
namespace {

replay::FrameView frame() {
  replay::FrameView v;
  v.frame.field = world::FieldGeometry::division_b();
  world::RobotState r;
  r.id = 5;
  v.frame.robots = {r};
  return v;
}

TEST(Screenshot, WritesAPngOfTheRequestedSize) {
  testing::TempDir dir;
  const QString path = QString::fromStdString(dir.file("f.png"));
  ASSERT_TRUE(
      save_frame(path, frame(), skills::SkillsConfig{}, OverlaySet::all(), QSize(640, 400)));
  QImage img(path);
  EXPECT_EQ(img.size(), QSize(640, 400));
}

TEST(Screenshot, WritesAnSvgDrawing) {
  testing::TempDir dir;
  const QString path = QString::fromStdString(dir.file("f.svg"));
  ASSERT_TRUE(
      save_frame(path, frame(), skills::SkillsConfig{}, OverlaySet::all(), QSize(640, 400)));
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_TRUE(f.readAll().contains("<svg"));
}

TEST(Screenshot, AnUnwritablePathIsAnErrorWithAMessage) {
  QString error;
  EXPECT_FALSE(save_frame("/nonexistent/dir/f.png", frame(), skills::SkillsConfig{},
                          OverlaySet::all(), QSize(64, 64), &error));
  EXPECT_FALSE(error.isEmpty());
}

}  // namespace
}  // namespace skillscope::ui
