// The paper's Table 1 (uses and kicks per observed skill, passes under a possession threat),
// the SDA agreement and the match figures of one team, counted from an analysis' events.
//
// This is the one implementation of those counts. `skillscope stats` reads a stored run
// back and calls it (store::query_stats), the GUI's Table 1 panel calls it over the whole
// log or a time range (replay::range_stats), and every report format prints what it
// returns (report/stats_format.h). The database's `table1`, `sda_agreement` and
// `match_figures` views (store/schema.h) say the same in SQL for those who query the file
// directly; they are part of the stored schema, and a test checks them against this code
// on a sample log (docs/database.md).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analyzers/events.h"
#include "analyzers/match_analyzer.h"

namespace skillscope::analyzers {

struct SkillStats {
  std::string skill;  // K, AnotD, DR, DM
  int uses_success = 0, uses_total = 0;
  int threat_pass_success = 0, threat_pass_total = 0;
  int threat_unknown = 0;  // episodes whose threat at start was not evaluated
  int low_confidence = 0;  // uses labelled with low confidence (is_low_confidence)
};

struct Agreement {
  int agree_total = 0, agree_success = 0, differ_total = 0, differ_success = 0;
};

struct MatchFigures {
  double possession_s = 0, running_s = 0;
  int passes = 0, passes_completed = 0, interceptions = 0, steals = 0, shots = 0, goals = 0;
};

struct TeamStats {
  std::string color;                   // yellow | blue
  std::string name;                    // as the referee gives it; empty when unknown
  std::vector<SkillStats> skills;      // in the order K, AnotD, DR, DM
  std::optional<Agreement> agreement;  // nullopt: no counted episode has an SDA choice
  MatchFigures figures;
};

// The columns of a Table 1 row, as the GUI lists the episodes behind a count.
enum class Table1Column {
  kUsesSuccess,
  kUsesTotal,
  kThreatPassSuccess,
  kThreatPassTotal,
  kThreatUnknown
};
inline constexpr int kTable1Columns = 5;
const char* table1_column_name(Table1Column c);

// An episode's label is low confidence when the model gave it a probability under this
// (docs/analyzers.md: about one label in N is, and those are right less often).
inline constexpr double kLowConfidence = 0.6;
bool is_low_confidence(const PossessionEpisode& e);

// Table 1 counts an episode that is no set piece and whose skill was observed.
bool counts_in_table1(const PossessionEpisode& e);
// Whether an episode Table 1 counts falls in `column`: a use succeeds when it ended in the
// robot's kick; a threatened pass began under a threat (eq. (2)) and ended in a pass (no
// shot), a success when completed. `pass` is the episode's pass (pass_of), or nullptr.
bool in_table1_cell(const PossessionEpisode& e, const PassEvent* pass, Table1Column column);
// The pass an episode's kick made (its pass_index into `passes`), or nullptr.
const PassEvent* pass_of(const PossessionEpisode& e, const std::vector<PassEvent>& passes);

// Which events to count, by when they start (an episode's start, a pass's kick, a steal);
// an empty window counts them all.
using EventWindow = std::function<bool(Timestamp)>;

// One team's Table 1, agreement and figures over the events inside `window`. The figures'
// possession and running seconds are the analysis' own (the whole log's); a caller that
// counts a time range puts that range's in their place. `name` is left empty.
TeamStats team_stats(const AnalysisResult& result, world::TeamColor team,
                     const EventWindow& window = {});

// Adds `from`'s counts, agreement and figures to `into` (one team over several matches, as
// a tournament page shows it); the skills are matched by name, in `into`'s order.
void add_team_stats(TeamStats& into, const TeamStats& from);

}  // namespace skillscope::analyzers
