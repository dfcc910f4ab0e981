// The clear-ball taker (section 4.2: "T would stay on facing direction until rho rotated
// to a side and then T would kick it away"): when the ball counts as exposed, and what T
// does while it is shielded and once it is not.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "core/sim/taker_actor.h"
#include "tests/support/sim_test_util.h"

namespace skillscope::sim {
namespace {
using namespace testing;

Eigen::Vector2d on_dribbler(const SimParams& p, const Eigen::Vector2d& robot, double heading) {
  return robot + contact(p) * Eigen::Vector2d(std::cos(heading), std::sin(heading));
}

const std::vector<Eigen::Vector2d> kRhoAtOrigin = {{0, 0}};

TEST(ClearView, BallBehindTheRobotThatHoldsItIsNotReachable) {
  const SimParams p;
  const ClearView v = clear_view({0.3, 0}, on_dribbler(p, {0, 0}, kPi), kRhoAtOrigin, p, 0.48);
  EXPECT_FALSE(v.reachable);
  EXPECT_FALSE(v.exposed());
}

TEST(ClearView, BallFacingTheTakerIsReachableButAKickWouldDriveItIntoTheRobot) {
  const SimParams p;
  const ClearView v = clear_view({0.3, 0}, on_dribbler(p, {0, 0}, 0), kRhoAtOrigin, p, 0.48);
  EXPECT_TRUE(v.reachable);
  EXPECT_FALSE(v.clears);
  EXPECT_FALSE(v.exposed());
}

TEST(ClearView, BallTurnedToASideIsExposedAndKickedAlongTheTakersLine) {
  const SimParams p;
  const Eigen::Vector2d ball = on_dribbler(p, {0, 0}, 30 * kPi / 180);
  const ClearView v = clear_view({0.4, 0}, ball, kRhoAtOrigin, p, 0.48);
  EXPECT_TRUE(v.reachable);
  EXPECT_TRUE(v.clears);
  EXPECT_NEAR(v.dir.dot((ball - Eigen::Vector2d(0.4, 0)).normalized()), 1.0, 1e-12);
  EXPECT_NEAR((v.strike - ball).norm(), contact(p), 1e-12);
  // A wider glance than the incidence there (about 39 deg) is not enough.
  EXPECT_FALSE(clear_view({0.4, 0}, ball, kRhoAtOrigin, p, 0.8).clears);
}

TEST(ClearView, AFreeBallWithNoRobotOnItsWayIsExposed) {
  const SimParams p;
  const std::vector<Eigen::Vector2d> aside = {{0, 1}};
  EXPECT_TRUE(clear_view({0.5, 0}, {0, 0}, aside, p, 0.48).exposed());
  EXPECT_FALSE(clear_view({0.5, 0}, {0, 0}, kRhoAtOrigin, p, 0.48).exposed());  // into it
}

// rho stands 0.15 m from the free ball, beside the spot where T's face would meet it: T's
// body there would overlap rho's by about 3 cm. Reachable only for a taker that shoves.
TEST(ClearView, AFreeBallBesideARobotIsReachableOnlyForATakerThatShoves) {
  const SimParams p;
  const Eigen::Vector2d ball(0, 0), rho(0.05, 0.14), taker(0.3, 0);
  const std::vector<Eigen::Vector2d> others = {rho};
  const double overlap =
      2 * p.robot.radius - (rho - (ball + Eigen::Vector2d(contact(p), 0))).norm();
  ASSERT_GT(overlap, 0.0);
  ASSERT_LT(overlap, 0.04);
  EXPECT_FALSE(clear_view(taker, ball, others, p, 0.48).reachable);
  EXPECT_FALSE(clear_view(taker, ball, others, p, 0.48, overlap - 0.005).reachable);
  EXPECT_TRUE(clear_view(taker, ball, others, p, 0.48, overlap + 0.005).reachable);
}

// rho at the origin, the ball on its running dribbler; it turns in place at `omega`.
class TurnInPlace : public Actor {
 public:
  explicit TurnInPlace(double omega) : omega_(omega) {}
  RobotCommand act(const ActorContext& ctx) override {
    RobotCommand c;
    c.target_pos = ctx.self.pos;
    c.target_heading = ctx.self.heading;
    c.dribbler = true;
    c.velocity = Eigen::Vector2d::Zero();
    c.angular_velocity = omega_;
    return c;
  }
  std::string_view name() const override { return "turn_in_place"; }

 private:
  double omega_;
};

struct TakerScene {
  SimWorld world;
  TurnInPlace rho;
  TakerActor taker{TakerMode::kClearBall, world.params()};
  Random rng{7};
  std::vector<BallEvent> events;
  // T starts 0.59 m behind rho, facing it; rho faces away with the ball on its face.
  explicit TakerScene(double omega) : rho(omega) {
    world.add_robot(kBlue0, {0, 0}, kPi);
    world.add_robot(kYellow0, {0.59, 0.01}, kPi);
    world.place_ball(on_dribbler(world.params(), {0, 0}, kPi));
  }
  std::optional<double> first_taker_kick() const {
    for (const auto& e : events) {
      if (e.kind == BallEventKind::kKick && e.robot == kYellow0) return e.time;
    }
    return std::nullopt;
  }
  bool taker_kicked() const { return first_taker_kick().has_value(); }
  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds / 0.01); ++i) {
      const world::WorldFrame f = world.frame();
      for (auto [ref, actor] : {std::pair<RobotId, Actor*>{kBlue0, &rho}, {kYellow0, &taker}}) {
        world.set_command(ref, actor->act({f, *world.robot(ref), {2, 0}, world.time(), rng}));
      }
      world.step();
      world.step();
      for (const auto& e : world.take_events()) events.push_back(e);
    }
  }
};

TEST(TakerActor, ClearBallWaitsFacingTheBallWhileTheRobotShieldsIt) {
  TakerScene s(0.0);  // rho keeps the ball on its far side
  s.run(3.0);
  EXPECT_FALSE(s.taker_kicked());
  const auto t = *s.world.robot(kYellow0);
  const auto rho = *s.world.robot(kBlue0);
  const Eigen::Vector2d rel = t.pos - rho.pos;
  const double keep = 2 * s.world.params().robot.radius;   // bodies touching
  EXPECT_GE(rel.norm(), keep - 1e-3);                      // beside rho, not pushing through it
  EXPECT_LT(rel.norm(), 0.3);                              // pressing: it closed in from 0.59 m
  EXPECT_LT(std::abs(std::atan2(rel.y(), rel.x())), 0.3);  // on the side it came from
  const Eigen::Vector2d to_ball = s.world.ball().pos - t.pos;
  EXPECT_LT(std::abs(std::remainder(t.heading - std::atan2(to_ball.y(), to_ball.x()), 2 * kPi)),
            0.1);
  EXPECT_LT((s.world.ball().pos - on_dribbler(s.world.params(), {0, 0}, kPi)).norm(), 0.02);
}

TEST(TakerActor, ClearBallKicksTheBallAwayOnceTheRobotTurnsAndExposesIt) {
  TakerScene s(2.0);  // rho turns in place, the ball swinging round toward T
  bool out = false;
  for (int i = 0; i < 40 && !out; ++i) {
    s.run(0.1);
    const Eigen::Vector2d b = s.world.ball().pos;
    out =
        std::abs(b.x()) > s.world.field().length / 2 || std::abs(b.y()) > s.world.field().width / 2;
  }
  ASSERT_TRUE(s.taker_kicked());
  EXPECT_TRUE(out);
  // Not while the ball was still on rho's far side: rho had turned it more than 90 deg.
  EXPECT_GT(*s.first_taker_kick() * 2.0, kPi / 2);
}

// A free ball rolls across T's front. By default T strikes at the ball where it is; told to
// lead it, where it will be when T arrives (its time to cover the way from rest).
TEST(TakerActor, ClearBallLeadingTheBallStrikesWhereARollingBallWillBe) {
  for (const bool lead : {false, true}) {
    SimWorld world;
    world.add_robot(kYellow0, {0.25, 0}, kPi);
    world.place_ball({0, 0}, {0, 0.5});
    TakerParams tp;
    tp.clear_lead_ball = lead;
    TakerActor taker(TakerMode::kClearBall, world.params(), tp);
    Random rng{7};
    const world::WorldFrame f = world.frame();
    const RobotCommand c = taker.act({f, *world.robot(kYellow0), {2, 0}, world.time(), rng});
    ASSERT_TRUE(c.kick_speed.has_value()) << lead;
    const double way = 0.25 - contact(world.params());
    const double ahead = lead ? std::sqrt(2 * way / world.params().robot.a_max) : 0.0;
    EXPECT_NEAR(c.target_pos.y(), f.ball->pos.y() + f.ball->vel.y() * ahead, 1e-6) << lead;
  }
}

}  // namespace
}  // namespace skillscope::sim
