// The events panel's filters and its query box over the rows' fields, e.g.
// `kind = pass and outcome = intercepted and threat_at_start` (docs/gui.md lists the
// grammar). Qt-free, so the same query gives the same rows in the GUI and the tests.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analyzers/replay/event_rows.h"
#include "core/common/result.h"

namespace skillscope::replay {

// A parsed query; the empty query matches every row.
class EventQuery {
 public:
  struct Node;
  EventQuery() = default;
  // Errors name the column (1-based) and what was expected there, and list the fields
  // when one is unknown.
  static Result<EventQuery> parse(const std::string& text);
  bool matches(const EventRow& row) const;
  bool empty() const { return !root_; }

 private:
  std::shared_ptr<const Node> root_;
};

// The fields a query may name, in the order the error message lists them.
const std::vector<std::string>& query_fields();

struct EventFilter {
  std::vector<RowKind> kinds;  // empty: every kind
  std::optional<world::TeamColor> team;
  std::optional<int> robot;
  std::optional<std::string> outcome, skill, half;
  std::optional<double> from, to;  // t within [from, to], s
  EventQuery query;
};

// The indices of the rows the filter keeps, in row order.
std::vector<std::size_t> filter_rows(const std::vector<EventRow>& rows, const EventFilter& filter);

// The columns the table sorts by.
enum class RowColumn {
  kTime,
  kKind,
  kTeam,
  kRobot,
  kOutcome,
  kSkill,
  kSkillConfidence,
  kSdaSkill,
  kThreat,
  kE,
  kHalf,
  kDuration
};
// Sorts `indices` (into rows) by a column, stably, so ties keep time order.
void sort_rows(const std::vector<EventRow>& rows, std::vector<std::size_t>& indices,
               RowColumn column, bool ascending);

}  // namespace skillscope::replay
