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

class TeamController {
 public:
  TeamController(world::TeamColor team, int robots, const SimParams& sim,
                 const skills::SkillsConfig& skills, const world::FieldGeometry& field,
                 std::uint64_t seed, const TeamParams& params = {});

  // Where each robot starts (kick-off formation in its own half).
  std::vector<std::pair<RobotId, Eigen::Vector2d>> start_positions() const;
  // Commands for every robot of the team this control step.
  std::vector<std::pair<RobotId, RobotCommand>> control(const world::WorldFrame& frame,
                                                        const MatchReferee& referee, double t);

 private:
  Eigen::Vector2d home(std::uint32_t id) const;  // formation spot in the own half
  // The supporters' zones on the side the team attacks now.
  void assign_zones();
  // The side the team attacks from the referee's flag (it flips at half time).
  void follow_sides(const world::RefereeState& ref);
  RobotCommand keep_clear(const world::RobotState& r, const Eigen::Vector2d& spot,
                          const Eigen::Vector2d& ball, double clearance) const;
  RobotCommand keeper(const world::RobotState& r, const Eigen::Vector2d& ball) const;
  // A robot's command while a team places the ball (ours: the restart team is this one).
  RobotCommand placement(const world::RobotState& r, const Eigen::Vector2d& ball,
                         const MatchReferee& referee, bool ours,
                         const std::vector<const world::RobotState*>& mine) const;

  world::TeamColor team_;
  int robots_;
  int side_;  // +1: attacks the +x goal (blue in the first half)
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
