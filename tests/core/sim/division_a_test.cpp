// Division A in the simulator: eleven a side on 12 x 9 m under eight overlapping cameras
// (issue 25, part 2).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/log/log_summary.h"
#include "core/sim/match/match_runner.h"
#include "core/sim/match/team_controller.h"
#include "core/sim/vision_cameras.h"
#include "core/world/world_stream.h"
#include "tests/support/temp_dir.h"

namespace skillscope::sim {
namespace {

// Which cameras of `rig` see a ball lying still at `p`.
std::set<std::uint32_t> cameras_seeing(CameraRig& rig, const Eigen::Vector2d& p, double& t) {
  world::WorldFrame truth;
  world::BallState b;
  b.pos = p;
  truth.ball = b;
  std::set<std::uint32_t> seen;
  // A tenth of a second: every camera captures a few frames (a miss in all is unlikely).
  for (int i = 0; i < 6; ++i) {
    t += 1.0 / 60;
    truth.t_capture = t;
    for (const auto& cf : rig.capture(truth, 0))
      if (cf.frame.balls_size() > 0) seen.insert(cf.frame.camera_id());
  }
  return seen;
}

TEST(DivisionACameras, EightCamerasCoverTheFieldAndOverlapOnTheLinesBetweenTheirCells) {
  const auto field = world::FieldGeometry::division_a();
  CameraParams cp;
  cp.count = 8;
  cp.miss_probability = 0;
  CameraRig rig(field, cp, 1, 0);
  double t = 0;
  for (double x = -6.2; x <= 6.2; x += 0.775) {
    for (double y = -4.7; y <= 4.7; y += 0.94)
      EXPECT_FALSE(cameras_seeing(rig, {x, y}, t).empty()) << x << ", " << y;
  }
  // The lines between cells: x = -3, 0, 3 and y = 0 are each seen by two cameras, and the
  // points where four cells meet by four.
  for (double x : {-3.0, 0.0, 3.0}) EXPECT_EQ(cameras_seeing(rig, {x, 2.0}, t).size(), 2u) << x;
  EXPECT_EQ(cameras_seeing(rig, {-4.5, 0.0}, t).size(), 2u);
  EXPECT_EQ(cameras_seeing(rig, {3.0, 0.0}, t).size(), 4u);
  EXPECT_EQ(cameras_seeing(rig, {-4.5, 2.0}, t).size(), 1u);
}

TEST(DivisionACameras, GeometryCarriesTheFieldAndEightCalibrationsWhoseImagesHoldTheirCells) {
  CameraParams cp;
  cp.count = 8;
  CameraRig rig(world::FieldGeometry::division_a(), cp, 1, 0);
  const auto g = rig.geometry(-3000, -260, 0.64);
  EXPECT_EQ(g.field().field_length(), 12000);
  EXPECT_EQ(g.field().field_width(), 9000);
  EXPECT_EQ(g.field().goal_width(), 1800);
  EXPECT_EQ(g.field().penalty_area_depth(), 1800);
  EXPECT_EQ(g.field().penalty_area_width(), 3600);
  ASSERT_EQ(g.calib_size(), 8);
  std::set<std::pair<int, int>> centres;
  for (const auto& c : g.calib()) {
    centres.insert({static_cast<int>(c.derived_camera_world_tx()),
                    static_cast<int>(c.derived_camera_world_ty())});
    // The cell (about 3.3-3.55 x 5.05 m) fits 780 x 580 px at this height and focal length.
    const double half_w =
        0.5 * c.pixel_image_width() * c.derived_camera_world_tz() / c.focal_length();
    const double half_h =
        0.5 * c.pixel_image_height() * c.derived_camera_world_tz() / c.focal_length();
    EXPECT_GE(2 * half_w, 3300.0);
    EXPECT_GE(2 * half_h, 5050.0 - 1);
  }
  EXPECT_EQ(centres.size(), 8u);
  // Four cameras on division A still cover it, from higher up.
  cp.count = 4;
  CameraRig four(world::FieldGeometry::division_a(), cp, 1, 0);
  const auto g4 = four.geometry(-3000, -260, 0.64);
  ASSERT_EQ(g4.calib_size(), 4);
  EXPECT_GT(g4.calib(0).derived_camera_world_tz(), 4000.0f);
}

TEST(DivisionATeam, ElevenStartInTheirOwnHalfOutsideTheCircleAndAllButTheKeeperOutOfTheBox) {
  const auto field = world::FieldGeometry::division_a();
  for (auto team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    TeamController tc(team, 11, SimParams{}, skills::SkillsConfig::defaults(), field, 1);
    const auto spots = tc.start_positions();
    ASSERT_EQ(spots.size(), 11u);
    const int own = team == world::TeamColor::kBlue ? -1 : 1;  // the own goal's side
    std::set<std::pair<long, long>> distinct;
    for (const auto& [ref, pos] : spots) {
      EXPECT_GT(own * pos.x(), 0.0) << ref.id;  // in the own half
      EXPECT_GT(pos.norm(), field.center_circle_radius) << ref.id;
      EXPECT_TRUE(field.inside(pos)) << ref.id;
      EXPECT_EQ(field.in_defense_area(pos, own), ref.id == 0) << ref.id;
      distinct.insert({std::lround(pos.x() * 10), std::lround(pos.y() * 10)});
    }
    EXPECT_EQ(distinct.size(), 11u);
  }
}

TEST(DivisionAMatch, ElevenASideUnderEightCamerasIsRecordedWithItsFieldAndTruth) {
  testing::TempDir dir;
  MatchParams p;
  p.duration = 8;
  p.division = Division::kA;
  p.field = division_field(p.division);
  p.robots_per_team = 11;
  p.recorder.cameras.count = 8;
  auto r = run_match(p, skills::SkillsConfig::defaults(), dir.file("m.log.gz"), dir.file("m.json"));
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  auto s = log::summarize_log(dir.file("m.log.gz"));
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(s->clean());
  EXPECT_EQ(s->cameras.size(), 8u);
  std::ifstream in(dir.file("m.json"));
  const auto truth = nlohmann::json::parse(in);
  EXPECT_EQ(truth["division"], "A");
  EXPECT_EQ(truth["cameras"], 8);
  EXPECT_EQ(truth["robots_per_team"], 11);
  EXPECT_DOUBLE_EQ(truth["field"]["length_m"].get<double>(), 12.0);
  auto stream = world::WorldStream::open(dir.file("m.log.gz"), {});
  ASSERT_TRUE(stream.ok());
  std::size_t most = 0;
  double length = 0;
  stream->for_each([&](const world::WorldFrame& f) {
    most = std::max(most, f.robots.size());
    length = f.field.length;
  });
  EXPECT_EQ(most, 22u);
  EXPECT_DOUBLE_EQ(length, 12.0);
}

TEST(DivisionAMatch, RefusesTwelveInDivisionAAndSevenInDivisionBAndOtherCameraCounts) {
  testing::TempDir dir;
  MatchParams p;
  p.division = Division::kA;
  p.field = division_field(p.division);
  p.robots_per_team = 12;
  auto r = run_match(p, skills::SkillsConfig::defaults(), dir.file("m.log"), dir.file("m.json"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().to_string().find("1 to 11"), std::string::npos) << r.error().to_string();
  p.division = Division::kB;
  p.robots_per_team = 7;
  EXPECT_FALSE(
      run_match(p, skills::SkillsConfig::defaults(), dir.file("m.log"), dir.file("m.json")).ok());
  p.robots_per_team = 6;
  p.recorder.cameras.count = 6;
  EXPECT_FALSE(
      run_match(p, skills::SkillsConfig::defaults(), dir.file("m.log"), dir.file("m.json")).ok());
}

}  // namespace
}  // namespace skillscope::sim
