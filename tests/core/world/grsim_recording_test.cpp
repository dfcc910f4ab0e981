// The fusion on a third-party recording (grSim) against grSim's noiseless positions.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/world_test_util.h"

namespace skillscope::world {
namespace {

// ${PROJECT_SOURCE_DIR}/../shared/data unless configured otherwise.
const std::string kData = std::string(SKILLSCOPE_SHARED_DATA_DIR) + "/";
const std::string kLog = kData + "grsim_divB_s1_seed11.log.gz";
const std::string kTruth = kData + "grsim_divB_s1_seed11.truth.csv.gz";

struct TruthRow {
  std::optional<Eigen::Vector2d> ball;
  std::map<std::pair<int, int>, Eigen::Vector2d> robots;  // (team, id)
};

// Rows keyed by t_capture in tenths of a millisecond, as the file prints it.
std::map<long, TruthRow> read_truth(const std::string& path) {
  std::map<long, TruthRow> out;
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) return out;
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header: frame,t_ns,t_capture_s,ball_x_m,ball_y_m,b0_x_m,...,y5_y_m
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    cells.resize(29);
    TruthRow row;
    auto cell_pair = [&](std::size_t i) -> std::optional<Eigen::Vector2d> {
      if (cells[i].empty() || cells[i + 1].empty()) return std::nullopt;
      return Eigen::Vector2d(std::stod(cells[i]), std::stod(cells[i + 1]));
    };
    row.ball = cell_pair(3);
    for (int team = 0; team < 2; ++team) {
      for (int id = 0; id < 6; ++id) {
        // Columns: blue robots b0..b5 first, then yellow y0..y5.
        const std::size_t col = 5 + 2 * (static_cast<std::size_t>(team == 1 ? 0 : 6) + id);
        if (auto p = cell_pair(col)) row.robots[{team, id}] = *p;
      }
    }
    out[std::lround(std::stod(cells[2]) * 1e4)] = row;
  }
  return out;
}

double rms(const std::vector<double>& e) {
  double s = 0;
  for (double v : e) s += v * v;
  return e.empty() ? 0 : std::sqrt(s / static_cast<double>(e.size()));
}
double percentile(std::vector<double> e, double p) {
  if (e.empty()) return 0;
  std::sort(e.begin(), e.end());
  return e[static_cast<std::size_t>(p * static_cast<double>(e.size() - 1))];
}

TEST(GrsimRecording, FusedPositionsMatchNoiselessTruth) {
  if (!std::filesystem::exists(kLog) || !std::filesystem::exists(kTruth)) {
    GTEST_SKIP() << "no grSim recording at " << kData;
  }
  const auto truth = read_truth(kTruth);
  ASSERT_GT(truth.size(), 1000u);
  auto run = testing::run_world(kLog);
  ASSERT_GT(run.frames.size(), 1000u);
  EXPECT_EQ(run.frames.back().field.length, 9.0);  // from the geometry packets
  EXPECT_TRUE(run.frames.back().field.from_packet);

  std::vector<double> ball_err, robot_err;
  std::size_t matched = 0, ball_missing = 0, ball_teleport_frames = 0;
  for (const auto& f : run.frames) {
    const auto it = truth.find(std::lround(f.t_capture * 1e4));
    if (it == truth.end()) continue;
    ++matched;
    const TruthRow& row = it->second;
    if (row.ball) {
      if (f.ball) {
        ball_err.push_back((f.ball->pos - *row.ball).norm());
        // The log has two ball teleports (placements): the first frame after each one
        // still shows the old ball. Count those apart.
        if (ball_err.back() > 0.5) {
          ball_err.pop_back();
          ++ball_teleport_frames;
        }
      } else {
        ++ball_missing;
      }
    }
    for (const auto& [key, pos] : row.robots) {
      const auto r =
          f.robot(static_cast<TeamColor>(key.first), static_cast<std::uint32_t>(key.second));
      if (r) robot_err.push_back(((*r)->pos - pos).norm());
    }
  }
  std::printf(
      "grSim: %zu frames matched to truth; ball error RMS %.2f mm, median %.2f, p99 %.1f mm "
      "(%zu frames without a ball, %zu teleport frames left out); robot error RMS %.2f mm, "
      "median %.2f, p99 %.1f mm\n",
      matched, rms(ball_err) * 1000, percentile(ball_err, 0.5) * 1000,
      percentile(ball_err, 0.99) * 1000, ball_missing, ball_teleport_frames, rms(robot_err) * 1000,
      percentile(robot_err, 0.5) * 1000, percentile(robot_err, 0.99) * 1000);
  EXPECT_GT(matched, truth.size() * 9 / 10);
  EXPECT_LT(percentile(ball_err, 0.5), 0.003);  // grSim noise is 3 mm
  EXPECT_LT(percentile(robot_err, 0.5), 0.003);
  EXPECT_LT(rms(robot_err), 0.006);
  EXPECT_LT(ball_missing, matched / 100);
  EXPECT_LE(ball_teleport_frames, 4u);
  EXPECT_LT(rms(ball_err), 0.006);
}

}  // namespace
}  // namespace skillscope::world
