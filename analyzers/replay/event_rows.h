// The events panel's rows: every kick, pass, possession change, steal, threat, episode,
// goal and referee command of a replayed log in one flat, sortable list of value rows,
// in seconds since the log's first record (the timeline's clock).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analyzers/events.h"
#include "analyzers/match_analyzer.h"
#include "analyzers/replay/lanes.h"

namespace skillscope::replay {

enum class RowKind : std::uint8_t {
  kKick,
  kPass,
  kPossession,
  kSteal,
  kThreat,
  kEpisode,
  kGoal,
  kReferee
};
inline constexpr int kRowKindCount = 8;
const char* row_kind_name(RowKind k);  // "kick", "pass", ... as the query box spells them
std::optional<RowKind> parse_row_kind(const std::string& name);

struct EventRow {
  RowKind kind = RowKind::kKick;
  double t = 0, t_end = 0;  // s since the first record; t_end == t for an instant
  std::optional<world::TeamColor> team;
  int robot = -1;  // -1: no robot
  // pass: its outcome; episode: how it ended (kicked, lost, stopped); goal: goal or
  // own_goal; possession: the new holder's team or "nobody"; referee: the command.
  std::string outcome;
  // pass, kick and episode: the skill observed in the episode the kick ended (K, AnotD,
  // DR, DM, none); empty when no episode ended in it.
  std::string skill;
  // That label's confidence (PossessionEpisode::confidence); nullopt without an episode.
  std::optional<double> skill_confidence;
  std::string sda_skill;                // the SDA's choice at the episode's start
  std::optional<bool> threat_at_start;  // P of eq. (2) at the episode's start
  std::optional<double> e;              // E(pt) of the SDA's target at the episode's start
  bool shot = false, set_piece = false;
  std::string half;        // "first", "second", "extra_first", "extra_second", "shootout", ""
  std::size_t source = 0;  // index into its own list of the analysis (episodes, passes...)
  std::string detail;
};

// A half's name as the events panel's `half` field spells it: "first", "second",
// "extra_first", "extra_second", "shootout"; "" for a stage that is no half.
const char* half_name(world::Stage stage);

// The stretches of each half, from the stages of the referee lane's spans.
struct HalfSpan {
  double t0 = 0, t1 = 0;
  world::Stage stage = world::Stage::kNormalFirstHalf;
  std::string name;  // half_name(stage)
};
std::vector<HalfSpan> half_spans(const Lanes& lanes);
// The half t falls in, or "" (a break, or no referee).
std::string half_at(const std::vector<HalfSpan>& halves, double t);

// Every row, sorted by time (then kind). `origin` is the log's first record (t = 0).
std::vector<EventRow> build_event_rows(const analyzers::AnalysisResult& result,
                                       const std::vector<analyzers::ThreatEpisode>& threats,
                                       const Lanes& lanes, Timestamp origin);

}  // namespace skillscope::replay
