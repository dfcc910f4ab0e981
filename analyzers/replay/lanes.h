// The timeline's lanes: what happened when, as spans and marks in seconds since the log's
// first record, built from the frames, the SDA decisions and the analyzers' events.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analyzers/events.h"
#include "analyzers/match_analyzer.h"
#include "core/skills/decision_run.h"
#include "core/world/world_frame.h"

namespace skillscope::replay {

enum class LaneKind : std::uint8_t {
  kPossession,  // which team holds the ball
  kSdaYellow,   // the SDA's skill for yellow's ball carrier, per frame
  kSdaBlue,
  kEpisodes,     // observed-skill episodes
  kThreats,      // possession threats, eq. (2)
  kKicks,        // kicks and passes by outcome
  kReferee,      // stages (spans) and commands (marks)
  kDataQuality,  // ball not seen, camera gaps
  // The variant view's lanes (variant_lanes.h), drawn below the others only while a second
  // configuration is open; not part of Lanes::lanes, so not counted in kLaneCount.
  kVariantA,    // config A's skill per carrier frame (the session's own decisions)
  kVariantB,    // config B's
  kDivergence,  // spans where A and B chose differently
};
inline constexpr int kLaneCount = 8;
const char* lane_name(LaneKind k);

// What a colour stands for; the GUI maps each to one fixed colour.
enum class Category : std::uint8_t {
  kYellow,
  kBlue,
  kNobody,
  kSkillKick,
  kSkillAlign,
  kSkillRotate,
  kSkillMove,  // K, A-not-D, D_R, D_M
  kObservedNone,
  kThreat,
  kPassCompleted,
  kPassIntercepted,
  kPassOut,
  kGoal,
  kShotMissed,
  kPassOther,
  kKick,
  kStageRunning,
  kStageBreak,
  kCommand,
  kBallUnseen,
  kCameraGap,
  kDivergence,  // A and B of the variant view chose differently
};

struct Span {
  double t0 = 0, t1 = 0;  // s since the log's first record
  Category category = Category::kNobody;
  std::string label;   // short text drawn inside when there is room
  std::string detail;  // the hover text
};

struct Mark {
  double t = 0;
  Category category = Category::kKick;
  std::string label;
  std::string detail;
};

struct Lane {
  LaneKind kind = LaneKind::kPossession;
  std::vector<Span> spans;  // sorted by t0
  std::vector<Mark> marks;  // sorted by t
};

// The kinds of event that next/previous jump between.
enum class EventKind : std::uint8_t {
  kKick,
  kPassCompleted,
  kPassIntercepted,
  kPassFailed,
  kGoal,
  kRefereeCommand,
  kSkillChange,
};
const char* event_kind_name(EventKind k);

struct Lanes {
  std::vector<Lane> lanes;  // one per LaneKind, in enum order
  double end_s = 0;         // the last frame's time
  // Stretches of running play (the referee says so, or it has said nothing yet), as
  // counts_as_play takes them with only_running_play on.
  std::vector<std::pair<double, double>> running;
  const Lane& lane(LaneKind k) const { return lanes[static_cast<std::size_t>(k)]; }
};

Category skill_category(skills::Skill s);
Category pass_category(const analyzers::PassEvent& p);

// Builds lanes from frames and decisions as they come (in frame order) and from an
// analysis result, which replaces the event lanes each time it is given.
class LaneBuilder {
 public:
  explicit LaneBuilder(Timestamp origin) : origin_(origin) {}
  void add_frame(const world::WorldFrame& frame);
  void add_decision(const skills::DecisionRow& row);
  void set_events(const analyzers::AnalysisResult& result,
                  const std::vector<analyzers::ThreatEpisode>& threats);
  // The lanes so far (open spans end at the last frame seen).
  Lanes snapshot() const;

 private:
  double rel(Timestamp t) const { return (t - origin_).to_seconds(); }
  Timestamp origin_;
  double last_t_ = 0;
  std::optional<double> last_frame_t_;
  Lane frame_lanes_[2];  // referee, data quality
  std::optional<Span> open_stage_, open_unseen_;
  std::vector<std::pair<double, double>> running_;
  std::optional<double> open_running_;
  std::optional<std::pair<world::Command, std::uint32_t>> last_command_;
  Lane sda_[2];  // yellow, blue
  std::optional<Span> open_sda_[2];
  std::optional<std::uint64_t> last_decision_frame_[2];
  Lane events_[4];  // possession, episodes, threats, kicks
};

// The time of the next (forward) or previous event of `kind` strictly after / before t.
std::optional<double> next_event(const Lanes& lanes, EventKind kind, double t, bool forward);

}  // namespace skillscope::replay
