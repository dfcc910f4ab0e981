// The timeline's lanes: what happened when, as spans and marks in seconds since the log's
// first record, built from the frames, the SDA decisions and the analyzers' events.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analyzers/analyzer_config.h"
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
// The lanes of Lanes, top to bottom as the timeline draws them.
inline constexpr std::array<LaneKind, kLaneCount> kLanes = {
    LaneKind::kPossession, LaneKind::kSdaYellow, LaneKind::kSdaBlue, LaneKind::kEpisodes,
    LaneKind::kThreats,    LaneKind::kKicks,     LaneKind::kReferee, LaneKind::kDataQuality};
const char* lane_name(LaneKind k);

// One value per lane of Lanes, indexed by its kind (one of kLanes, not a variant lane).
template <typename T>
struct PerLane {
  std::array<T, kLaneCount> values{};
  T& operator[](LaneKind k) { return values[static_cast<std::size_t>(k)]; }
  const T& operator[](LaneKind k) const { return values[static_cast<std::size_t>(k)]; }
};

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
  // The referee lane's spans: the stage they show (the halves are found by it).
  std::optional<world::Stage> stage = std::nullopt;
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
  Lanes();  // every lane empty, each with its kind
  PerLane<Lane> lanes;
  double end_s = 0;  // the last frame's time
  // Stretches of the frames that count as play (analyzers::counts_as_play with the
  // session's analyzer config: while the referee says play is running, or always when
  // only_running_play is off or no referee message has come yet).
  std::vector<std::pair<double, double>> running;
  const Lane& lane(LaneKind k) const { return lanes[k]; }
  Lane& lane(LaneKind k) { return lanes[k]; }
};

Category skill_category(skills::Skill s);
Category pass_category(const analyzers::PassEvent& p);

// Builds lanes from frames and decisions as they come (in frame order) and from an
// analysis result, which replaces the event lanes each time it is given. `config` is the
// analyzers' (the session's): which frames count as play.
class LaneBuilder {
 public:
  LaneBuilder(Timestamp origin, const analyzers::AnalyzerConfig& config)
      : origin_(origin), config_(config) {}
  void add_frame(const world::WorldFrame& frame);
  void add_decision(const skills::DecisionRow& row);
  void set_events(const analyzers::AnalysisResult& result,
                  const std::vector<analyzers::ThreatEpisode>& threats);
  // The lanes so far (open spans end at the last frame seen).
  Lanes snapshot() const;

 private:
  double rel(Timestamp t) const { return (t - origin_).to_seconds(); }
  Timestamp origin_;
  analyzers::AnalyzerConfig config_;
  double last_t_ = 0;
  std::optional<double> last_frame_t_;
  PerLane<Lane> lanes_;  // the closed spans and the marks
  // The span still growing: the referee's stage, the ball unseen, each SDA lane's skill.
  PerLane<std::optional<Span>> open_;
  PerLane<std::optional<std::uint64_t>> last_decision_frame_;  // of the SDA lanes
  std::vector<std::pair<double, double>> running_;
  std::optional<double> open_running_;
  std::optional<std::pair<world::Command, std::uint32_t>> last_command_;
};

// The time of the next (forward) or previous event of `kind` strictly after / before t.
std::optional<double> next_event(const Lanes& lanes, EventKind kind, double t, bool forward);

}  // namespace skillscope::replay
