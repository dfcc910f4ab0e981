// Follows a kicked ball to its outcome: received, intercepted, out, goal, or other.
#pragma once

#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "analyzers/analyzer_config.h"
#include "analyzers/events.h"
#include "analyzers/field_sides.h"
#include "core/world/world_frame.h"

namespace skillscope::analyzers {

class PassTracker {
 public:
  explicit PassTracker(const PassConfig& config) : cfg_(config) {}

  // Starts following a kick. A pass still in flight ends received by the new kicker
  // (completed or intercepted), or as "other" when its own kicker kicked again. A kick is a shot
  // when its line crosses the mouth of the goal the kicker attacks (per `sides`) and no
  // teammate stands on that line to receive it.
  void start(const KickEvent& kick, const world::WorldFrame& frame, const FieldSides& sides);
  // Feeds a frame at or after the kick.
  void update(const world::WorldFrame& frame);
  // Ends whatever is open (end of the log).
  void flush();

  bool in_flight() const { return active_.has_value(); }
  // Passes and shots that ended, at least min_length long (shorter ones are touches).
  std::vector<PassEvent> take_passes() { return std::exchange(done_, {}); }

 private:
  struct Active {
    PassEvent pass;
    std::optional<int> attacked_side;
    std::optional<Timestamp> slow_since;
    Timestamp last_time;
    Eigen::Vector2d last_ball;
    // A robot within the receive radius; it receives the ball once the ball's motion
    // shows it (slowed or turned), and not if the ball runs past it unchanged.
    struct Candidate {
      RobotId robot;
      Eigen::Vector2d incoming = Eigen::Vector2d::Zero();  // ball velocity as it arrived
    };
    std::optional<Candidate> candidate;
    bool launched = false;  // the ball has left the kick point
    Eigen::Vector2d last_vel = Eigen::Vector2d::Zero();
    // Recent ball positions: the ball's velocity for receptions is taken from how it
    // moved, which a filter glitch beside a robot does not fake.
    std::deque<std::pair<Timestamp, Eigen::Vector2d>> trail;
  };
  // The steps of update(); a try_ step returns true when it finished the pass.
  void confirm_pending_goal(const world::WorldFrame& f);
  const world::RobotState* nearest_receiver(const world::WorldFrame& f, const Active& a,
                                            double since) const;
  Eigen::Vector2d trail_velocity(Active& a, const world::WorldFrame& f) const;
  bool try_reception(const world::WorldFrame& f, Active& a, const Eigen::Vector2d& vel);
  bool try_out_of_field(const world::WorldFrame& f, const Active& a);
  bool try_stopped(const world::WorldFrame& f, Active& a);
  void finish(PassOutcome outcome, std::optional<RobotId> receiver, Timestamp t,
              const Eigen::Vector2d& where);
  void emit(PassEvent p);

  PassConfig cfg_;
  std::optional<Active> active_;
  // A goal waits here for the referee to confirm it.
  std::optional<PassEvent> pending_goal_;
  std::optional<std::uint32_t> score_before_;
  std::vector<PassEvent> done_;
};

}  // namespace skillscope::analyzers
