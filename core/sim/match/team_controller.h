// One team of a simulated match: its robot closest to the ball runs the SDA toward the
// planner's target; the keeper guards the goal; the others get open in zones of the field
// and receive passes; at stops and kick-offs everyone takes a legal position. While the
// opponents hold the ball, the robot closest to it presses in a share of their spells of
// possession (closes it down, then tackles in some spells) and blocks otherwise, and the
// supporters mark (team_play.h). At the opponents' free kick all keep their distance from
// the ball until it is in play.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "core/sim/match/match_referee.h"
#include "core/sim/match/team_play.h"
#include "core/sim/random.h"
#include "core/sim/sim_config.h"
#include "core/sim/sim_world.h"
#include "core/sim/skill_actor.h"
#include "core/sim/teammate_actor.h"

namespace skillscope::sim {

// How a team shares the ball among its robots.
struct TeamParams {
  // Defaults: config::MatchConfig (proto/skillscope_sim.proto), their single source.
  static const config::MatchConfig& proto_defaults() {
    return config::MatchConfig::default_instance();
  }
  // m closer another robot must be to take over as the carrier
  double carrier_hysteresis = proto_defaults().carrier_hysteresis();
  double support_clearance =
      proto_defaults().support_clearance();  // m a supporter keeps from the ball
  TeammateParams teammate;                   // the supporters' (each gets its zone as the area)
  TeamPlay play;  // pressing and marking while the opponents hold the ball
};

// Who plays for a team and where: a simulated match's (robots 0..n-1, robot 0 in goal, blue
// attacking +x) or a logged frame's (its sides, its keepers, any robot ids; a rollout).
struct TeamLayout {
  int side = 1;                          // +1: attacks the +x goal
  std::uint32_t keeper = 0;              // robot id in goal
  std::uint32_t opponent_keeper = 0;     // left out of marking
  std::vector<std::uint32_t> robots;     // ids in slot order (zones, formation)
  std::optional<std::uint32_t> carrier;  // the carrier at the start (hand-over hysteresis)
};
// A simulated match's layout of `team`: ids 0..robots-1, robot 0 in goal, blue attacking +x.
TeamLayout match_layout(world::TeamColor team, int robots);
// The layout of `team` in a logged frame: the side it attacks from the referee's
// blue_on_positive_half (else from where a keeper stands, else blue attacking +x), the
// referee's goalkeeper ids, the frame's robots of the team in id order.
TeamLayout frame_layout(const world::WorldFrame& frame, world::TeamColor team);

class TeamController {
 public:
  TeamController(world::TeamColor team, int robots, const SimParams& sim,
                 const skills::SkillsConfig& skills, const world::FieldGeometry& field,
                 std::uint64_t seed, const TeamParams& params = {});
  TeamController(world::TeamColor team, const TeamLayout& layout, const SimParams& sim,
                 const skills::SkillsConfig& skills, const world::FieldGeometry& field,
                 std::uint64_t seed, const TeamParams& params = {});

  // Where each robot starts (kick-off formation in its own half).
  std::vector<std::pair<RobotId, Eigen::Vector2d>> start_positions() const;
  // Commands for every robot of the team this control step.
  std::vector<std::pair<RobotId, RobotCommand>> control(const world::WorldFrame& frame,
                                                        const MatchReferee& referee, double t);

 private:
  Eigen::Vector2d home(std::uint32_t id) const;  // formation spot in the own half
  // Actors and draws for a robot not yet known (a robot of any id seen in the frame).
  void add_robot(std::uint32_t id);
  // Field player `id`'s supporter, in the zone of its slot on the side the team attacks now.
  void add_supporter(std::uint32_t id, std::size_t slot);
  // More than six a side: the eleven-a-side formation (formation_eleven.h).
  bool eleven_a_side() const;
  // Follows a change of the referee's blue_on_positive_half (half time): side and zones.
  void follow_sides(const world::RefereeState& ref);
  RobotCommand keep_clear(const world::RobotState& r, const Eigen::Vector2d& spot,
                          const Eigen::Vector2d& ball, double clearance) const;
  RobotCommand keeper(const world::RobotState& r, const Eigen::Vector2d& ball) const;
  // A robot's command while a team places the ball (ours: the restart team is this one).
  RobotCommand placement(const world::RobotState& r, const Eigen::Vector2d& ball,
                         const MatchReferee& referee, bool ours,
                         const std::vector<const world::RobotState*>& mine) const;

  world::TeamColor team_;
  TeamLayout layout_;
  int side_;  // +1: attacks the +x goal
  std::uint32_t keeper_;
  std::map<std::uint32_t, std::size_t> slots_;  // field players' slots (zones, formation)
  std::uint64_t seed_;
  std::optional<bool> sides_flag_;  // the referee's blue_on_positive_half last seen
  SimParams sim_;
  skills::SkillsConfig skills_;
  world::FieldGeometry field_;
  std::map<std::uint32_t, std::unique_ptr<SkillActor>> carriers_;
  std::map<std::uint32_t, std::unique_ptr<TeammateActor>> supporters_;
  std::map<std::uint32_t, Random> rngs_;
  std::optional<std::uint32_t> last_carrier_;
  TeamParams params_;
  // The opponents' current spell of possession: its holder and whether we press it.
  std::optional<std::uint32_t> opponent_spell_;
  bool pressing_ = true;
  bool tackling_ = false;  // a pressed spell the presser tackles after tackle_delay
  double spell_start_ = 0;
  // The opponents' free kick not yet taken: where the ball lay when play resumed.
  std::optional<Eigen::Vector2d> free_kick_spot_;
  Random press_rng_;
  // The commands while the opponents' `holder` has the ball; false: play as usual.
  bool defend(const world::WorldFrame& f, const world::RobotState& r,
              const world::RobotState& holder, double t, const world::RobotState* carrier,
              const std::vector<std::pair<std::uint32_t, Eigen::Vector2d>>& marks,
              RobotCommand& c) const;
};

}  // namespace skillscope::sim
