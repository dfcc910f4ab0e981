// `skillscope stats --db DB [--format md|csv|latex|json] [--log PATTERN] [--team NAME]`.
#include <algorithm>
#include <iostream>
#include <set>

#include "analyzers/compare/comparison_store.h"
#include "analyzers/compare/rollout_store.h"
#include "analyzers/report/stats_format.h"
#include "analyzers/store/stats_query.h"
#include "app/commands/commands.h"

namespace skillscope::app {

void add_stats_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "stats", "Print the paper's Table 1 and the match figures from an analysis database");
  struct Args {
    std::string db, format = "md";
    std::optional<std::string> log, team;
    bool comparisons = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--db", a->db, "Analysis database")->required()->check(CLI::ExistingFile);
  cmd->add_option("--format", a->format, "md, csv, latex or json")
      ->check(CLI::IsMember({"md", "csv", "latex", "json"}));
  cmd->add_option("--log", a->log, "Only logs whose path matches this glob, e.g. '*final*'");
  auto* team = cmd->add_option("--team", a->team, "Only this team (its name, or yellow/blue)");
  cmd->add_flag(
         "--comparisons", a->comparisons,
         "The stored variant comparisons (skillscope compare --db), and their rollouts, instead")
      ->excludes(team);
  cmd->callback([a, &exit_code] {
    auto db = analyzers::store::Database::open_read_only(a->db);
    if (!db) {
      std::cerr << "skillscope stats: " << db.error().to_string() << "\n";
      exit_code = kExitFailed;
      return;
    }
    const auto format = *analyzers::report::parse_format(a->format);
    if (a->comparisons) {
      auto t = analyzers::stored_comparisons(*db, a->log);
      auto r = analyzers::stored_rollouts(*db, a->log);
      if (!t || !r) {
        std::cerr << "skillscope stats: " << (t ? r.error() : t.error()).to_string() << "\n";
        exit_code = kExitFailed;
        return;
      }
      std::vector<analyzers::report::Table> tables{t.value()};
      if (!r->rows.empty()) tables.push_back(r.value());  // only with stored rollouts
      std::cout << analyzers::report::format_tables(tables, format);
      exit_code = kExitOk;
      return;
    }
    auto stats = analyzers::store::query_stats(*db, {a->log, a->team});
    if (!stats) {
      std::cerr << "skillscope stats: " << stats.error().to_string() << "\n";
      exit_code = kExitFailed;
      return;
    }
    const bool any_team =
        std::any_of(stats->begin(), stats->end(), [](const auto& m) { return !m.teams.empty(); });
    if (a->team && !any_team) {
      // An unknown team is a usage error naming the teams there are.
      auto all = analyzers::store::query_stats(*db, {a->log, std::nullopt});
      std::set<std::string> known{"yellow", "blue"};
      if (all) {
        for (const auto& m : *all)
          for (const auto& t : m.teams)
            if (!t.name.empty()) known.insert(t.name);
      }
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      std::cerr << "skillscope stats: --team: no team \"" << *a->team << "\" in " << a->db
                << (a->log ? " (among logs matching " + *a->log + ")" : std::string())
                << "; known teams: " << list << "\n";
      exit_code = kExitUsage;
      return;
    }
    std::cout << analyzers::report::format_stats(*stats, format);
    exit_code = kExitOk;
  });
}

}  // namespace skillscope::app
