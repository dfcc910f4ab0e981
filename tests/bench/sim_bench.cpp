// Simulator throughput: raw physics steps per second, and the wall time of 100-episode
// cells of the paper's Tables 2 and 3 with the baseline policy, on one core.
#include <chrono>
#include <cstdio>

#include "core/sim/approaches.h"
#include "core/sim/episode_runner.h"
#include "core/sim/sim_world.h"

namespace {
using namespace skillscope;
using namespace skillscope::sim;
using Clock = std::chrono::steady_clock;

class StandStill : public Actor {
 public:
  RobotCommand act(const ActorContext& ctx) override {
    RobotCommand c;
    c.target_pos = ctx.self.pos;
    c.target_heading = ctx.self.heading;
    return c;
  }
  std::string_view name() const override { return "stand_still"; }
};

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Three robots chasing a rolling ball, commands changed at 100 Hz.
void bench_physics() {
  SimWorld w;
  const RobotId robots[3] = {kRho, kRho2, kTaker};
  w.add_robot(kRho, {-1, 0}, 0);
  w.add_robot(kRho2, {1, 0.5}, 3.1);
  w.add_robot(kTaker, {0.5, -0.5}, 1.5);
  w.place_ball({0, 0}, {2.0, 1.0});
  const int steps = 200000;
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) {
    if (i % 2 == 0) {
      const auto ball = w.ball();
      for (int r = 0; r < 3; ++r) {
        RobotCommand c;
        c.target_pos = ball.pos + Eigen::Vector2d(0.2 * r - 0.2, 0.1 * r);
        c.target_heading = 0.3 * r;
        c.dribbler = r == 0;
        w.set_command(robots[r], c);
      }
    }
    if (i % 1000 == 0) w.place_ball({0, 0}, {2.0 * ((i / 1000) % 3 - 1), 1.0});
    w.step();
  }
  const double s = seconds_since(t0);
  std::printf("physics: %d steps in %.3f s = %.0f steps/s (%.1f x real time at %.0f Hz)\n", steps,
              s, steps / s, steps / s * w.params().physics_dt, 1 / w.params().physics_dt);
}

void bench_cells() {
  const ExperimentParams p;
  const PolicyFactory kick = policy_for(Approach::kKick).value();
  struct Cell {
    Experiment e;
    TakerMode m;
    double d;
  };
  const Cell cells[] = {{Experiment::kExp1, TakerMode::kDriveToBall, 0.26},
                        {Experiment::kExp1, TakerMode::kDriveToBall, 0.36},
                        {Experiment::kExp1, TakerMode::kDriveToBall, 0.46},
                        {Experiment::kExp1, TakerMode::kDriveToBall, 0.86},
                        {Experiment::kExp1, TakerMode::kClearBall, 0.26},
                        {Experiment::kExp2, TakerMode::kDriveToBall, 0.59},
                        {Experiment::kExp2, TakerMode::kClearBall, 0.59},
                        {Experiment::kExp2, TakerMode::kClearBall, 0.69}};
  double worst = 0;
  for (const Cell& c : cells) {
    const auto t0 = Clock::now();
    const CellResult r = run_cell(c.e, c.m, c.d, 100, 1, kick, p);
    const double s = seconds_since(t0);
    std::uint64_t steps = 0;
    double simulated = 0;
    for (const auto& e : r.results) {
      steps += e.physics_steps;
      simulated += e.duration;
    }
    worst = std::max(worst, s);
    std::printf(
        "cell %s %-13s dT=%3.0fmm kick: %3d/100 in %.3f s (%.1f s simulated, %.0f steps/s "
        "with actors)\n",
        experiment_name(c.e), taker_mode_name(c.m), c.d * 1000, r.successes, s, simulated,
        static_cast<double>(steps) / s);
  }
  std::printf("slowest 100-episode cell: %.3f s (goal: under 10 s)\n", worst);
  // The worst case: every episode runs to the 15 s timeout (a passer that never moves,
  // a taker that cannot get past it to the ball).
  const PolicyFactory idle = [](const ExperimentParams&) -> std::unique_ptr<Actor> {
    return std::make_unique<StandStill>();
  };
  const auto t0 = Clock::now();
  const CellResult r = run_cell(Experiment::kExp1, TakerMode::kDriveToBall, -4.0, 100, 1, idle, p);
  std::printf("worst case, 100 episodes to the timeout (%d of 100 timed out): %.3f s\n", r.timeouts,
              seconds_since(t0));
}

}  // namespace

int main() {
  bench_physics();
  bench_cells();
  return 0;
}
