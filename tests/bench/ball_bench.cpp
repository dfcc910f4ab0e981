// The fused ball against the simulator's truth, per camera layout: how close the ball the
// analyzers read comes to the noise floor. Not run by ctest.
//   ball_bench [--duration S=60] [--seeds 5,6,7] [--keep DIR] [--layouts quadrants,wide]
// Each seed's match is recorded twice with the same physics: once with the layout's
// cameras as configured (3 mm noise, 3% missed detections) and once with noiseless,
// never-missing cameras. The noiseless detections are the truth (the ball at each capture
// time); the noisy log is fused by each estimator and every fused ball is compared with
// the truth interpolated at its capture time:
//   causal      the live filter (fusion.ball_smoothing_lag_s: 0)
//   lag L       the fixed-lag smoother the log commands use, at lag L
//   offline     the same smoother with the whole log as its future, its model's jerk swept
//               over a grid and the best RMS kept (0.25 to 16 m/s^3; tuned on the truth: the best
//               offline smoother this model can give, the reference of the 10% goal)
// Figures: per-axis RMS (sqrt of the mean of dx^2 and dy^2), in mm and in noise sigmas, on
// all frames, on frames where the ball lies where two cameras overlap, and on frames where
// it moves (truth speed >= 0.5 m/s); 2-D median and p99. Frames within 30 ms of a truth
// jump (the referee placing the ball by hand) or without truth on both sides within 30 ms
// are left out and counted.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/log/log_reader.h"
#include "core/log/message_decoder.h"
#include "core/sim/match/match_runner.h"
#include "core/world/world_stream.h"
#include "ssl_vision_wrapper.pb.h"

namespace {

using namespace skillscope;

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "ball_bench: %s\n", message.c_str());
  std::exit(1);
}

struct Layout {
  std::string name;
  double overlap = 0.25;  // m past the centre lines (four quadrant cameras)
};

struct TruthSample {
  double t = 0;
  Eigen::Vector2d pos;
};

// The noiseless log's ball detections, one per capture time, in time order.
std::vector<TruthSample> read_truth(const std::string& path) {
  auto reader = log::LogReader::open(path);
  if (!reader) fail(reader.error().to_string());
  log::MessageDecoder decoder;
  std::map<double, Eigen::Vector2d> by_time;
  while (auto rec = reader->next()) {
    auto msg = decoder.decode(*rec, path);
    if (!msg) continue;
    const auto* const* packet = std::get_if<const SSL_WrapperPacket*>(&*msg);
    if (packet == nullptr || !(*packet)->has_detection()) continue;
    const auto& d = (*packet)->detection();
    if (d.balls_size() == 0) continue;
    by_time[d.t_capture()] = Eigen::Vector2d(d.balls(0).x(), d.balls(0).y()) / 1000.0;
  }
  std::vector<TruthSample> out;
  out.reserve(by_time.size());
  for (const auto& [t, p] : by_time) out.push_back({t, p});
  return out;
}

struct Errors {
  std::vector<double> all, overlap, moving;  // squared per-axis errors (dx^2 + dy^2) / 2
  std::vector<double> dist;                  // 2-D distances
  std::size_t left_out = 0;
};

double rms(const std::vector<double>& e2) {
  if (e2.empty()) return NAN;
  double s = 0;
  for (double v : e2) s += v;
  return std::sqrt(s / static_cast<double>(e2.size()));
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void score(const std::string& log, const std::vector<TruthSample>& truth,
           const world::FusionConfig& fusion, double overlap, Errors& e) {
  world::WorldOptions options;
  options.fusion = fusion;
  options.on_problem = [](const Error&) {};
  auto stream = world::WorldStream::open(log, options);
  if (!stream) fail(stream.error().to_string());
  constexpr double kMaxGap = 0.03;   // s to the nearest truth sample on either side
  constexpr double kTeleport = 0.2;  // m between two truth samples: placed by hand
  stream->for_each([&](const world::WorldFrame& f) {
    if (!f.ball || !f.ball->seen) return;
    const double t = f.t_capture;
    auto it = std::lower_bound(truth.begin(), truth.end(), t,
                               [](const TruthSample& s, double v) { return s.t < v; });
    if (it == truth.end() || it == truth.begin()) return;
    const TruthSample& b = *it;
    const TruthSample& a = *(it - 1);
    if (b.t - t > kMaxGap || t - a.t > kMaxGap || (b.pos - a.pos).norm() > kTeleport) {
      ++e.left_out;
      return;
    }
    const double w = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
    const Eigen::Vector2d p = a.pos + w * (b.pos - a.pos);
    const double speed = b.t > a.t ? (b.pos - a.pos).norm() / (b.t - a.t) : 0.0;
    const Eigen::Vector2d d = f.ball->pos - p;
    const double e2 = d.squaredNorm() / 2;
    e.all.push_back(e2);
    e.dist.push_back(d.norm());
    if (std::abs(p.x()) < overlap || std::abs(p.y()) < overlap) e.overlap.push_back(e2);
    if (speed >= 0.5) e.moving.push_back(e2);
  });
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const auto comma = s.find(',', start);
    const auto end = comma == std::string::npos ? s.size() : comma;
    if (end > start) out.push_back(s.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fused ball against the simulator's truth, per camera layout"};
  double duration = 60;
  std::string seeds_arg = "5,6,7", keep, layouts_arg = "quadrants,wide";
  app.add_option("--duration", duration, "Simulated seconds per match");
  app.add_option("--seeds", seeds_arg, "Match seeds, comma separated");
  app.add_option("--keep", keep, "Folder to write (or reuse) the logs in");
  app.add_option("--layouts", layouts_arg, "quadrants (0.25 m overlap), wide (1 m overlap)");
  CLI11_PARSE(app, argc, argv);

  const std::filesystem::path dir =
      keep.empty() ? std::filesystem::temp_directory_path() / "skillscope_ball_bench"
                   : std::filesystem::path(keep);
  std::filesystem::create_directories(dir);
  std::vector<Layout> layouts;
  for (const auto& name : split(layouts_arg)) {
    if (name == "quadrants")
      layouts.push_back({name, 0.25});
    else if (name == "wide")
      layouts.push_back({name, 1.0});
    else
      fail("unknown layout " + name);
  }
  const world::FusionConfig defaults = world::default_fusion_config();
  const double sigma = config::CameraConfig::default_instance().sigma_position();

  std::printf("ball_bench: %.0f s matches, seeds %s, noise %.1f mm per axis\n", duration,
              seeds_arg.c_str(), sigma * 1000);
  std::printf(
      "| layout | estimator | per-axis RMS all | overlap | moving | 2-D median | 2-D p99 | frames "
      "(left out) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const Layout& layout : layouts) {
    std::vector<std::pair<std::string, std::vector<TruthSample>>> logs;
    for (const auto& s : split(seeds_arg)) {
      const std::string base = (dir / (layout.name + "_s" + s)).string();
      for (const bool noiseless : {false, true}) {
        const std::string path = base + (noiseless ? ".truth.log" : ".log");
        if (std::filesystem::exists(path)) continue;
        sim::MatchParams p;
        p.duration = duration;
        p.seed = std::stoull(s);
        p.recorder.cameras.overlap = layout.overlap;
        if (noiseless) {
          p.recorder.cameras.sigma_position = 0;
          p.recorder.cameras.sigma_orientation = 0;
          p.recorder.cameras.miss_probability = 0;
        }
        auto r = sim::run_match(p, skills::SkillsConfig{}, path, path + ".json");
        if (!r) fail(r.error().to_string());
      }
      logs.emplace_back(base + ".log", read_truth(base + ".truth.log"));
    }
    auto run = [&](const std::string& label, const world::FusionConfig& fusion) {
      Errors e;
      for (const auto& [log, truth] : logs) score(log, truth, fusion, layout.overlap, e);
      return std::pair{label, e};
    };
    auto print = [&](const std::string& label, const Errors& e) {
      auto cell = [&](const std::vector<double>& v) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.2f mm (%.2f sigma)", rms(v) * 1000, rms(v) / sigma);
        return std::string(buf);
      };
      std::printf("| %s | %s | %s | %s | %s | %.2f mm | %.1f mm | %zu (%zu) |\n",
                  layout.name.c_str(), label.c_str(), cell(e.all).c_str(), cell(e.overlap).c_str(),
                  cell(e.moving).c_str(), percentile(e.dist, 0.5) * 1000,
                  percentile(e.dist, 0.99) * 1000, e.all.size(), e.left_out);
    };
    world::FusionConfig causal = defaults;
    causal.ball_smoothing_lag_s = 0;
    const auto [cl, ce] = run("causal", causal);
    print(cl, ce);
    for (double lag : {0.05, 0.1, 0.2}) {
      world::FusionConfig f = defaults;
      f.ball_smoothing_lag_s = lag;
      char label[32];
      std::snprintf(label, sizeof label, "lag %.2f s%s", lag,
                    lag == defaults.ball_smoothing_lag_s ? " (default)" : "");
      const auto [l, e] = run(label, f);
      print(l, e);
    }
    double best = INFINITY;
    Errors best_e;
    double best_jerk = 0;
    for (double jerk : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0}) {
      world::FusionConfig f = defaults;
      f.ball_smoothing_lag_s = 1e6;
      f.ball_jerk_sigma = jerk;
      auto [l, e] = run("offline", f);
      if (rms(e.all) < best) {
        best = rms(e.all);
        best_e = e;
        best_jerk = jerk;
      }
    }
    char label[64];
    std::snprintf(label, sizeof label, "offline (jerk %.2f, best of 7)", best_jerk);
    print(label, best_e);
  }
  return 0;
}
