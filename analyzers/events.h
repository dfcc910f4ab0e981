// Event value types the analyzers produce: kicks, passes, possession, steals, episodes.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "core/common/time.h"
#include "core/skills/skill.h"
#include "core/world/pass_outcome.h"
#include "core/world/world_frame.h"
#include "analyzers/skill_features.h"

namespace skillscope::analyzers {

using skillscope::RobotId;  // core/common/robot_id.h
// The former name, kept for analyzers/kick_detector.* until the reliability branch is merged.
using RobotRef = RobotId;

struct KickEvent {
  RobotId kicker;
  Timestamp time;  // contact frame (back-tracked)
  double t_capture = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // ball at the kick
  double speed = 0;                                    // m/s, fastest window sample
  double direction = 0;                                // rad, of the ball's travel
  bool chip = false;                                   // ball seen above ground in the window
  bool set_piece = false;  // play was not running (kick-off, free kick...)
};

// A kick's identity: its time and kicker (two kicks are kick.min_separation apart). A pass
// holds a copy of its kick; the store finds the pass's kick row by this key, the events
// panel and the lanes a kick's pass. An episode names its pass by index, not by key.
using KickKey = std::pair<std::int64_t, RobotId>;
inline KickKey kick_key(const KickEvent& k) { return {k.time.ns(), k.kicker}; }

using world::PassOutcome;  // core/world/pass_outcome.h, shared with the simulator's truth
using world::to_string;

struct PassEvent {
  KickEvent kick;
  bool shot = false;  // aimed at the opponent goal mouth
  PassOutcome outcome = PassOutcome::kOther;
  std::optional<RobotId> receiver;  // who got the ball (teammate or opponent)
  Timestamp end_time;
  Eigen::Vector2d end_position = Eigen::Vector2d::Zero();
  double length = 0;            // m, kick point to where it ended
  bool goal_confirmed = false;  // a referee goal event (or score) agreed, own goals too
};

struct PossessionChange {
  Timestamp time;
  std::optional<world::TeamColor> from, to;  // nullopt: nobody
  std::optional<RobotId> robot;              // the new holder
};

struct StealEvent {
  Timestamp time;  // when the opponent first had the ball close
  RobotId by;
  world::TeamColor from = world::TeamColor::kYellow;
};

// The skill a robot was seen to use: one of the SDA's four (skills::Skill), or none.
enum class ObservedSkill { kKick, kAlignNonDribbling, kDribblingRotate, kDribblingMove, kNone };
std::optional<skills::Skill> as_skill(ObservedSkill s);  // nullopt for kNone
const char* to_string(ObservedSkill s);  // skills::skill_name ("K", "AnotD", "DR", "DM"), or "none"

enum class EpisodeEnd { kKicked, kLost, kStopped };
const char* to_string(EpisodeEnd e);

// One robot's time with the ball, from gaining it to its kick or its loss.
struct PossessionEpisode {
  RobotId robot;
  Timestamp start, end;
  // When the robot first controlled the ball: on its dribbler, or the ball at rest near it
  // (a loose ball it was still chasing is not under control). `end` when it never did.
  Timestamp control_start;
  EpisodeEnd end_reason = EpisodeEnd::kStopped;
  ObservedSkill observed = ObservedSkill::kNone;
  double contact_fraction = 0;   // share of frames with the ball on the dribbler
  double ball_displacement = 0;  // m
  double heading_change = 0;     // rad, total absolute
  double orbit_angle = 0;        // rad the robot travelled around the ball
  // s from control_start until the robot stood set as it ended (within set_distance of the
  // ball, facing within set_angle of its last heading: eq. (1) for the kick's direction)
  // and stayed so. A robot set from the start did not align before its kick. Not stored.
  double set_after = 0;
  // rad the robot turned (total absolute) between frames with the ball on its dribbler:
  // D_R's quick rotation with the ball. Not stored.
  double contact_turn = 0;
  // Share of the controlled frames with an opponent pressing the holder or the ball
  // (within press_radius): a contested ball. Not stored.
  double contested_share = 0;
  // The label's confidence: the model's probability of `observed` (1 from the hand rules,
  // or for "none"). Stored.
  double confidence = 1;
  // What the model read (skill_features.h). Not stored.
  SkillFeatures features;
  // The pass its kick made, once resolved: an index into AnalysisResult::passes.
  std::optional<std::size_t> pass_index;
  bool set_piece = false;
  // Filled by the skills replay when available, on the episode's first frame: the threat
  // P (eq. (2)) and the SDA's choice for the hindsight target (the episode's own kick) and
  // for the planner's target. sda_skill is the hindsight choice where the episode ended
  // in a kick, else the planner's.
  std::optional<bool> threat_at_start;
  std::optional<double> d_rho_at_start, d_t_at_start;
  std::optional<std::string> sda_skill, sda_skill_planner, sda_skill_hindsight;
  std::optional<double> e_at_start, e_planner, e_hindsight;
};

struct ThreatEpisode {
  RobotId carrier;
  Timestamp start, end;
  double min_d_t = 0;  // closest opponent distance to the ball during the threat, m
};

}  // namespace skillscope::analyzers
