// What a camera sees of one possession episode, as the numbers the observed-skill model
// reads (analyzers/skill_model.h). Filled by EpisodeTracker over the controlled part of the
// episode; docs/analyzers.md ("Observed skill") defines each one.
#pragma once

#include <array>
#include <cstddef>

namespace skillscope::analyzers {

// The model's inputs, in the model file's order (kSkillFeatureNames).
enum class SkillFeature : std::size_t {
  kDuration,             // s from control to the end (the kick)
  kApproach,             // s from the episode's start to control
  kContactFraction,      // share of controlled frames with the ball on the dribbler
  kBallDisplacement,     // m, the ball's own travel under control, pushed steps left out
  kBallPath,             // m, length of that travel's path
  kBallStraightness,     // displacement over path (1: a straight push), 0 without a path
  kBallRawDisplacement,  // m, start to end under control, pushed steps included
  kHeadingChange,        // rad, the largest heading change from control
  kOrbitAngle,           // rad travelled around the ball
  kContactTurn,          // rad turned with the ball on the dribbler
  kContestedShare,       // share of in-hand frames with an opponent pressing
  kSetAfter,             // s from control until set for the kick (eq. (1) seen from outside)
  kRobotPath,            // m the robot travelled under control
  kRobotSpeedContact,    // m/s, its mean speed while the ball was on the dribbler
  kOpponentMin,          // m, the closest opponent centre to the ball under control (capped)
  kOpponentMean,         // m, its mean over the controlled frames (capped)
  kSinceRegain,          // s from the last regain of the ball (after a break > holder gap)
  kLongestContact,       // s, the longest unbroken run with the ball on the dribbler
  kLastContact,          // s, the run on the dribbler that reached the end (0: none)
  kSetPiece,             // 1 at a set piece
  kSinceHandled,         // s from the start of the last handling stretch (see below)
  kRobotDisplacement,    // m, the robot's start to end under control
  kOmegaContact,         // rad/s, its mean turn rate while the ball was on the dribbler
  kSpeedContactMax,      // m/s, its fastest speed then
  kContactTime,          // s with the ball on the dribbler (share times duration)
  kBallSpeedAtControl,   // m/s, the ball's speed as control began
  kCount
};

inline constexpr std::size_t kSkillFeatureCount = static_cast<std::size_t>(SkillFeature::kCount);
inline constexpr std::array<const char*, kSkillFeatureCount> kSkillFeatureNames = {
    "duration",
    "approach",
    "contact_fraction",
    "ball_displacement",
    "ball_path",
    "ball_straightness",
    "ball_raw_displacement",
    "heading_change",
    "orbit_angle",
    "contact_turn",
    "contested_share",
    "set_after",
    "robot_path",
    "robot_speed_contact",
    "opponent_min",
    "opponent_mean",
    "since_regain",
    "longest_contact",
    "last_contact",
    "set_piece",
    "since_handled",
    "robot_displacement",
    "omega_contact",
    "speed_contact_max",
    "contact_time",
    "ball_speed_at_control"};

// A robot handles the ball while it is on its dribbler or lies within reach of its centre
// moving slowly relative to it (approach_distance, approach_speed); a stretch of handling
// ends after kHandlingGap without. The simulator's truth times its skills the same way
// (sim.match.truth: reach, slow, gap), so since_handled is the camera's view of the time
// the truth's "kicked at once" reads.
inline constexpr double kHandlingGap = 0.25;  // s

struct SkillFeatures {
  std::array<double, kSkillFeatureCount> v{};
  double& operator[](SkillFeature f) { return v[static_cast<std::size_t>(f)]; }
  double operator[](SkillFeature f) const { return v[static_cast<std::size_t>(f)]; }
};

}  // namespace skillscope::analyzers
