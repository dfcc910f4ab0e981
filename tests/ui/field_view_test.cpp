// The field view draws what the frame holds where the frame says.
#include "ui/field_view.h"

#include <gtest/gtest.h>

#include <QImage>

#include "ui/palette.h"

namespace skillscope::ui {
namespace {

bool close_to(QColor a, QColor b, int tol = 40) {
  return std::abs(a.red() - b.red()) <= tol && std::abs(a.green() - b.green()) <= tol &&
         std::abs(a.blue() - b.blue()) <= tol;
}

replay::FrameView known_frame() {
  replay::FrameView v;
  v.frame.field = world::FieldGeometry::division_b();
  auto robot = [](world::TeamColor team, std::uint32_t id, double x, double y) {
    world::RobotState r;
    r.team = team;
    r.id = id;
    r.pos = {x, y};
    r.heading = 0;
    return r;
  };
  v.frame.robots = {robot(world::TeamColor::kYellow, 1, -2.0, 1.0),
                    robot(world::TeamColor::kYellow, 2, 3.0, -2.0),
                    robot(world::TeamColor::kBlue, 4, 1.5, 0.5)};
  v.frame.ball = world::BallState{};
  v.frame.ball->pos = {0.5, -1.0};
  return v;
}

TEST(FieldView, RobotsAndBallAreDrawnAtTheirPositionsInTeamColours) {
  FieldView view;
  view.resize(1600, 1100);
  view.set_view(known_frame());
  const QImage img = view.grab().toImage();
  const FieldTransform& t = view.transform();
  for (const auto& r : known_frame().frame.robots) {
    // Behind the centre (heading 0 faces +x), clear of the id drawn in the middle.
    const QPointF p = t.to_screen(r.pos - Eigen::Vector2d(0.065, 0));
    EXPECT_TRUE(close_to(img.pixelColor(p.toPoint()), team_color(r.team)))
        << "robot " << r.id << " at " << p.x() << "," << p.y() << " is "
        << img.pixelColor(p.toPoint()).name().toStdString();
  }
  const QPointF ball = t.to_screen(known_frame().frame.ball->pos);
  EXPECT_TRUE(close_to(img.pixelColor(ball.toPoint()), QColor(255, 120, 0)));
  // Open field elsewhere.
  EXPECT_TRUE(close_to(img.pixelColor(t.to_screen({-3.0, -2.0}).toPoint()), kFieldGreen, 10));
}

TEST(FieldView, ABallPlacementShowsTheSpotInThePlacingTeamsColour) {
  auto frame = known_frame();
  frame.frame.referee.known = true;
  frame.frame.referee.command = world::Command::kBallPlacementBlue;
  frame.frame.referee.designated_position = Eigen::Vector2d(-1.0, -2.0);
  FieldView view;
  view.resize(1600, 1100);
  view.set_view(frame);
  const QImage img = view.grab().toImage();
  const FieldTransform& t = view.transform();
  // The cross at the spot, and the 0.15 m circle around it.
  EXPECT_TRUE(close_to(img.pixelColor(t.to_screen({-1.0, -2.0}).toPoint()),
                       team_color(world::TeamColor::kBlue)));
  bool ring = false;
  for (int dx = -2; dx <= 2 && !ring; ++dx) {
    const QPoint q = t.to_screen({-1.0 + 0.15, -2.0}).toPoint() + QPoint(dx, 0);
    ring = close_to(img.pixelColor(q), team_color(world::TeamColor::kBlue));
  }
  EXPECT_TRUE(ring);
  // Without a placement nothing is drawn there.
  FieldView plain;
  plain.resize(1600, 1100);
  plain.set_view(known_frame());
  EXPECT_TRUE(close_to(plain.grab().toImage().pixelColor(t.to_screen({-1.0, -2.0}).toPoint()),
                       kFieldGreen, 10));
}

TEST(FieldView, TheFieldKeepsItsAspectRatio) {
  FieldView view;
  view.resize(1600, 500);  // wide: the height limits the scale
  view.set_view(known_frame());
  (void)view.grab();
  const FieldTransform& t = view.transform();
  const QPointF a = t.to_screen({-4.5, -3.0}), b = t.to_screen({4.5, 3.0});
  EXPECT_NEAR(std::abs(b.x() - a.x()) / std::abs(b.y() - a.y()), 9.0 / 6.0, 1e-6);
  EXPECT_LE(std::abs(b.y() - a.y()), 500.0);
}

TEST(FieldView, ZoomKeepsThePointUnderTheCursor) {
  FieldTransform t;
  t.fit(world::FieldGeometry::division_b(), QRectF(0, 0, 1000, 700));
  const QPointF anchor(300, 200);
  const Eigen::Vector2d before = t.to_world(anchor);
  t.zoom_at(3.0, anchor);
  EXPECT_NEAR((t.to_world(anchor) - before).norm(), 0.0, 1e-9);
  t.home();
  EXPECT_DOUBLE_EQ(t.zoom(), 1.0);
}

}  // namespace
}  // namespace skillscope::ui
