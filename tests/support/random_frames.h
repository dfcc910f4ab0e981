// Varied, realistic 6-against-6 frames with a ball carrier, for tests and the benchmark.
#pragma once

#include <cmath>

#include "core/common/angles.h"
#include "core/skills/rng.h"
#include "core/skills/skills_config.h"
#include "tests/support/frame_builder.h"

namespace skillscope::testing {

// Yellow 0 carries the ball somewhere on the field; its teammates spread out; blue
// defends with one to three robots pressing the carrier from 0.15 to 1.2 m.
inline world::WorldFrame random_match_frame(std::uint64_t seed, const skills::SkillsConfig& cfg,
                                            std::uint64_t index = 1) {
  skills::Rng rng(seed);
  const double heading = rng.uniform(-kPi, kPi);
  const skills::Vec2 carrier(rng.uniform(-3.8, 3.8), rng.uniform(-2.6, 2.6));
  const skills::Vec2 ball =
      carrier + skills::Vec2(std::cos(heading), std::sin(heading)) * cfg.dribble_radius();
  FrameBuilder fb(ball, index);
  fb.yellow(0, carrier, heading);
  auto free_spot = [&](double x_lo, double x_hi) {
    for (;;) {
      const skills::Vec2 p(rng.uniform(x_lo, x_hi), rng.uniform(-2.8, 2.8));
      if ((p - carrier).norm() > 0.4) return p;
    }
  };
  for (std::uint32_t id = 1; id < 6; ++id)
    fb.yellow(id, free_spot(-4.2, 4.2), rng.uniform(-kPi, kPi));
  fb.blue(0, {4.35, rng.uniform(-0.3, 0.3)}, kPi);  // keeper
  const std::uint32_t pressing = 1 + rng.below(3);
  for (std::uint32_t id = 1; id < 6; ++id) {
    skills::Vec2 p;
    if (id <= pressing) {
      const double a = rng.uniform(-kPi, kPi), d = rng.uniform(0.15, 1.2);
      p = ball + skills::Vec2(std::cos(a), std::sin(a)) * d;
      if ((p - carrier).norm() < 0.19) p = carrier + (p - carrier).normalized() * 0.19;
    } else {
      p = free_spot(-4.2, 4.2);
    }
    const skills::Vec2 v(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
    fb.robot(world::TeamColor::kBlue, id, p, rng.uniform(-kPi, kPi), v);
  }
  return fb.build();
}

}  // namespace skillscope::testing
