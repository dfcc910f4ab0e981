// `skillscope events --db DB [--type TYPE] [--log PATTERN] [--csv|--json]`: stored events.
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "analyzers/report/escape.h"
#include "analyzers/store/database.h"
#include "app/commands/commands.h"

namespace skillscope::app {
namespace {

// Event type -> table and its time column.
const std::map<std::string, std::pair<const char*, const char*>> kTypes = {
    {"kicks", {"kicks", "t_ns"}},
    {"passes", {"passes", "t_ns"}},
    {"possession", {"possession_changes", "t_ns"}},
    {"steals", {"steals", "t_ns"}},
    {"threats", {"threats", "start_t_ns"}},
    {"episodes", {"episodes", "start_t_ns"}},
    {"decisions", {"frame_decisions", "t_ns"}},
    {"comparisons", {"comparisons", ""}},
    {"divergences", {"divergences", ""}},
    {"rollouts", {"rollouts", ""}}};

// The query of one type: the run tables join their run and log; the comparison tables
// (schema version 3, `skillscope compare --db`) and the rollouts (version 4, `compare
// --rollouts K --db`) their comparison and log.
std::string events_sql(const std::string& type, const char* table, const char* time_col) {
  const std::string where = " WHERE (?1 IS NULL OR l.path GLOB ?1) ORDER BY l.path, ";
  if (type == "comparisons") {
    return "SELECT l.path AS log, e.* FROM comparisons e JOIN logs l ON l.id = e.log_id" + where +
           "e.id";
  }
  if (type == "divergences") {
    return "SELECT l.path AS log, c.baseline_name, c.variant_name, e.* FROM divergences e JOIN "
           "comparisons c ON "
           "c.id = e.comparison_id JOIN logs l ON l.id = c.log_id" +
           where + "e.comparison_id, e.rank";
  }
  if (type == "rollouts") {
    return "SELECT l.path AS log, c.baseline_name, c.variant_name, e.* FROM rollouts e JOIN "
           "comparisons c ON c.id = e.comparison_id JOIN logs l ON l.id = c.log_id" +
           where + "e.comparison_id, e.span_rank, e.side";
  }
  return std::string("SELECT l.path AS log, e.* FROM ") + table +
         " e JOIN runs r ON r.id = e.run_id JOIN logs l ON l.id = r.log_id" + where +
         "e.run_id, e." + time_col + ", e.id";
}

}  // namespace

void add_events_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("events",
                                 "List stored events: kicks, passes, possession, steals, threats, "
                                 "episodes, decisions, comparisons, divergences, rollouts");
  struct Args {
    std::string db, type = "passes";
    std::optional<std::string> log;
    bool csv = false, json = false;
  };
  auto a = std::make_shared<Args>();
  std::vector<std::string> names;
  for (const auto& [k, v] : kTypes) names.push_back(k);
  cmd->add_option("--db", a->db, "Analysis database")->required()->check(CLI::ExistingFile);
  cmd->add_option("--type", a->type, "Event type")->check(CLI::IsMember(names));
  cmd->add_option("--log", a->log, "Only logs whose path matches this glob");
  auto* csv = cmd->add_flag("--csv", a->csv, "CSV (the default)");
  cmd->add_flag("--json", a->json, "JSON: an array of objects")->excludes(csv);
  cmd->callback([a, &exit_code] {
    auto db = analyzers::store::Database::open_read_only(a->db);
    if (!db) {
      std::cerr << "skillscope events: " << db.error().to_string() << "\n";
      exit_code = kExitFailed;
      return;
    }
    const auto& [table, time_col] = kTypes.at(a->type);
    // A database from before version 3 (4), opened read-only, has no comparison (rollouts)
    // tables: no rows.
    if (!db->has_table(table)) {
      if (a->json) std::cout << "[]\n";
      exit_code = kExitOk;
      return;
    }
    auto st = db->prepare(events_sql(a->type, table, time_col));
    if (!st) {
      std::cerr << "skillscope events: " << st.error().to_string() << "\n";
      exit_code = kExitFailed;
      return;
    }
    st->bind(1, a->log);
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    bool header = false;
    for (;;) {
      auto more = st->step();
      if (!more) {
        std::cerr << "skillscope events: " << more.error().to_string() << "\n";
        exit_code = kExitFailed;
        return;
      }
      if (!more.value()) break;
      const int n = st->columns();
      if (!a->json && !header) {
        for (int c = 0; c < n; ++c) std::cout << (c ? "," : "") << st->column_name(c);
        std::cout << "\n";
        header = true;
      }
      nlohmann::ordered_json row;
      for (int c = 0; c < n; ++c) {
        if (a->json) {
          if (st->is_null(c))
            row[st->column_name(c)] = nullptr;
          else if (st->is_integer(c))
            row[st->column_name(c)] = st->int64(c);
          else if (st->is_real(c))
            row[st->column_name(c)] = st->real(c);
          else
            row[st->column_name(c)] = st->text(c);
        } else {
          std::cout << (c ? "," : "")
                    << (st->is_null(c) ? "" : analyzers::report::csv_cell(st->text(c)));
        }
      }
      if (a->json)
        rows.push_back(row);
      else
        std::cout << "\n";
    }
    if (a->json) std::cout << analyzers::report::json_text(rows);
    exit_code = kExitOk;
  });
}

}  // namespace skillscope::app
