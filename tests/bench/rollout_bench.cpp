// Counterfactual rollouts' speed (docs/compare.md, "Speed"): seconds per rollout and the
// wall time of N starts x 2 variants x K rollouts, on starts drawn around a carrier at the
// ball with R robots a side (6: 12 robots on the Division B field; 11: 22 on Division A),
// the opponents on the match's team play (or the older takers with --opponent mix).
// `rollout_bench [--spans N] [--rollouts K] [--jobs J] [--horizon S] [--robots R]
//                [--opponent play|mix]`
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/common/angles.h"
#include "core/sim/random.h"
#include "core/sim/rollout/rollout_batch.h"

namespace skillscope::bench {
namespace {

using Clock = std::chrono::steady_clock;

// Start s: the ball somewhere on the Division B field, the yellow carrier at it, the
// others scattered over the field, one blue robot close to the ball.
sim::RolloutStart start(std::uint64_t s, std::uint32_t robots) {
  sim::Random rng = sim::Random::stream(42, s, sim::Stream::kStartLayout);
  sim::RolloutStart out;
  out.frame.field =
      robots > 6 ? world::FieldGeometry::division_a() : world::FieldGeometry::division_b();
  const auto& f = out.frame.field;
  world::BallState ball;
  ball.pos = {rng.uniform(-f.length / 2 + 0.5, f.length / 2 - 0.5),
              rng.uniform(-f.width / 2 + 0.5, f.width / 2 - 0.5)};
  out.frame.ball = ball;
  for (auto team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    for (std::uint32_t id = 0; id < robots; ++id) {
      world::RobotState r;
      r.team = team;
      r.id = id;
      r.pos = {rng.uniform(-f.length / 2, f.length / 2), rng.uniform(-f.width / 2, f.width / 2)};
      r.heading = rng.uniform(-kPi, kPi);
      if (team == world::TeamColor::kYellow && id == 1) {  // the carrier, facing the ball
        r.pos = ball.pos - Eigen::Vector2d(0.12, 0);
        r.heading = 0;
      }
      if (team == world::TeamColor::kBlue && id == 1) r.pos = ball.pos + Eigen::Vector2d(0.4, 0.1);
      out.frame.robots.push_back(r);
    }
  }
  out.carrier = {world::TeamColor::kYellow, 1};
  return out;
}

}  // namespace
}  // namespace skillscope::bench

int main(int argc, char** argv) {
  using namespace skillscope;
  int spans = 100, rollouts = 20;
  unsigned jobs = 2;
  double horizon = 15.0;
  std::uint32_t robots = 6;
  std::string opponent = "play";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--spans")
      spans = std::atoi(argv[i + 1]);
    else if (a == "--rollouts")
      rollouts = std::atoi(argv[i + 1]);
    else if (a == "--jobs")
      jobs = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else if (a == "--horizon")
      horizon = std::atof(argv[i + 1]);
    else if (a == "--robots")
      robots = static_cast<std::uint32_t>(std::atoi(argv[i + 1]));
    else if (a == "--opponent")
      opponent = argv[i + 1];
    else {
      std::fprintf(stderr,
                   "usage: rollout_bench [--spans N] [--rollouts K] [--jobs J] [--horizon S] "
                   "[--robots R] [--opponent play|mix]\n");
      return 2;
    }
  }
  sim::RolloutBatch batch;
  for (int s = 0; s < spans; ++s)
    batch.starts.push_back(bench::start(static_cast<std::uint64_t>(s), robots));
  skills::SkillsConfig k_only = skills::SkillsConfig::defaults();
  k_only.kick_only = true;
  batch.variants = {skills::SkillsConfig::defaults(), k_only};
  batch.rollouts = rollouts;
  batch.params.horizon = horizon;
  batch.params.opponent =
      opponent == "mix" ? sim::RolloutOpponent::kMix : sim::RolloutOpponent::kPlay;
  batch.params.opponent_skills = skills::SkillsConfig::defaults();
  const auto t0 = bench::Clock::now();
  const auto results = sim::run_rollouts(batch, jobs);
  const double wall = std::chrono::duration<double>(bench::Clock::now() - t0).count();
  std::uint64_t n = 0, steps = 0;
  double simulated = 0;
  int ends[world::kRolloutEndCount] = {};
  for (const auto& s : results)
    for (const auto& v : s)
      for (const auto& r : v) {
        ++n;
        steps += r.physics_steps;
        simulated += r.duration;
        ++ends[static_cast<int>(r.end)];
      }
  std::printf(
      "%d spans x 2 variants x %d rollouts, %u robots a side (%u in all), opponents %s, horizon "
      "%.1f s, --jobs %u: %llu rollouts\n",
      spans, rollouts, robots, 2 * robots, opponent.c_str(), horizon, jobs,
      static_cast<unsigned long long>(n));
  std::printf(
      "wall %.2f s; %.4f s per rollout (wall / rollouts), %.4f core-s per rollout; %.2f "
      "simulated s per rollout\n",
      wall, wall / static_cast<double>(n), wall * jobs / static_cast<double>(n),
      simulated / static_cast<double>(n));
  std::printf("ends:");
  for (int e = 0; e < world::kRolloutEndCount; ++e)
    std::printf(" %s %d", world::to_string(static_cast<world::RolloutEnd>(e)), ends[e]);
  std::printf("; physics steps %llu\n", static_cast<unsigned long long>(steps));
  return 0;
}
