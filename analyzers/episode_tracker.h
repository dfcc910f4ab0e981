// Possession episodes of single robots and the skill each was seen to use.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "analyzers/analyzer_config.h"
#include "analyzers/events.h"
#include "analyzers/skill_model.h"
#include "core/world/world_frame.h"

namespace skillscope::analyzers {

// Called once an episode's outcome is known, with the frame the episode opened on and the
// pass its kick made (nullptr: none): fills its threat and SDA fields (the skills replay,
// which uses that pass as the hindsight target), or leaves them empty.
using EpisodeEvaluator =
    std::function<void(const world::WorldFrame&, const PassEvent*, PossessionEpisode&)>;

// The ball sits on r's dribbler: centre within contact_distance and within contact_angle
// of the heading.
bool ball_on_dribbler(const world::RobotState& r, const Eigen::Vector2d& ball,
                      const ObservedSkillConfig& c);

class EpisodeTracker {
 public:
  EpisodeTracker(const ObservedSkillConfig& config, EpisodeEvaluator evaluator = {})
      : cfg_(config),
        evaluate_(std::move(evaluator)),
        model_(config.use_model ? &SkillModel::built_in() : nullptr) {}

  // `holder`: the robot that holds the ball this frame (near it, its team in possession).
  void update(const world::WorldFrame& frame, const std::optional<RobotId>& holder, bool set_piece);
  void on_kick(const KickEvent& kick);
  // `index`: where the pass is kept (AnalysisResult::passes), for the episode's pass_index.
  void on_pass(const PassEvent& pass, std::size_t index);
  // Closes everything (end of the log or of play).
  void flush();
  // The robot of the episode still open, if any.
  std::optional<RobotId> current() const {
    return open_ ? std::optional<RobotId>(open_->ep.robot) : std::nullopt;
  }
  // Episodes whose outcome is known, in start order.
  std::vector<PossessionEpisode> take_done();

  // The hand rules of docs/analyzers.md (the model's fallback, and its comparison).
  static ObservedSkill classify(const PossessionEpisode& e, const ObservedSkillConfig& c);
  // PossessionEpisode::set_after: s from control_start to the first of the last run of
  // `poses` (the frames the ball was in hand) in which the robot was set: within
  // set_distance of the ball and facing within set_angle of its last heading. 0 when set
  // throughout or with no poses.
  struct SetPose {
    Timestamp t;
    double heading, ball_distance;  // rad, m
  };
  static double set_after(const std::vector<SetPose>& poses, Timestamp control_start,
                          const ObservedSkillConfig& c);

 private:
  static constexpr double kFarOpponent = 3.0;  // m: opponent distances are capped here
  struct Open {
    PossessionEpisode ep;
    world::WorldFrame start_frame;
    int frames = 0, contact_frames = 0, in_hand_frames = 0, pressed_frames = 0;
    Eigen::Vector2d ball_last = Eigen::Vector2d::Zero();  // last seen under control
    Eigen::Vector2d own_move = Eigen::Vector2d::Zero();   // its travel, unpushed steps only
    double heading_start = 0, last_orbit = 0;
    bool orbit_started = false;
    bool last_contact = false;   // the previous controlled frame had the ball on the dribbler
    double last_heading = 0;     // and the robot's heading then
    std::vector<SetPose> poses;  // the controlled frames', for set_after
    bool controlled = false;     // the maneuver has begun (see ObservedSkillConfig)
    Timestamp last_held;         // the last frame the robot held the ball
    // For the model's features (skill_features.h), over the controlled frames.
    Eigen::Vector2d ball_first = Eigen::Vector2d::Zero(), robot_last = Eigen::Vector2d::Zero();
    bool robot_seen = false;
    double ball_path = 0, robot_path = 0, speed_contact_sum = 0;
    double opp_min = kFarOpponent, opp_sum = 0;
    int opp_frames = 0, speed_contact_frames = 0;
    Timestamp last_in_hand, regain;            // the last in-hand frame; the last regain
    Timestamp contact_since, last_contact_at;  // the current run on the dribbler
    double longest_contact = 0;
    bool any_in_hand = false, any_contact = false;
    Timestamp handled_since, last_handled;  // the current handling stretch
    bool any_handled = false;
    Eigen::Vector2d robot_first = Eigen::Vector2d::Zero();
    double omega_contact_sum = 0, speed_contact_max = 0, ball_speed_at_control = 0;
  };
  struct Closed {
    PossessionEpisode ep;
    world::WorldFrame start_frame;
    std::optional<PassEvent> pass;  // ep.pass_index's pass, for the evaluator
    Timestamp closed_at;
    bool awaiting_pass = false;
    // The regain and the current run on the dribbler (skill_features.h), for a kick
    // reported after the close that moves the episode's end.
    Timestamp regain, contact_since, last_contact_at, handled_since;
    bool any_contact = false;
  };
  // Fills the features that depend on the episode's end, then its label and confidence.
  void label(Closed& c) const;
  void close(Timestamp now);
  // An opponent in contact with the holder or the ball.
  bool pressed(const world::WorldFrame& f, const world::RobotState& holder) const;
  // The steps of update().
  void track_contacts(const world::WorldFrame& f);
  void open_episode(const world::WorldFrame& f, const RobotId& holder, bool set_piece);
  void follow_maneuver(const world::WorldFrame& f);
  void track_features(Open& o, const world::WorldFrame& f, const world::RobotState& rs,
                      bool contact, bool in_hand) const;

  // Per robot: since when the ball has been on its dribbler with no break longer than
  // holder_gap. Two robots pinching the ball both handle it, though only one at a time
  // is its holder; the time the other spent on it before its episode opened is part of
  // its maneuver.
  struct ContactStretch {
    Timestamp since, last;
    int frames = 0;
    bool any = false;
  };
  static std::size_t slot(world::TeamColor team, std::uint32_t id) {
    return (team == world::TeamColor::kBlue ? 64 : 0) + (id & 63);
  }
  std::array<ContactStretch, 128> contact_{};

  ObservedSkillConfig cfg_;
  EpisodeEvaluator evaluate_;
  const SkillModel* model_;
  std::optional<Open> open_;
  std::vector<Closed> closed_;
  Timestamp now_;
};

}  // namespace skillscope::analyzers
