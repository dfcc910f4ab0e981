#include "analyzers/store/stats_query.h"

#include "analyzers/store/run_reader.h"

namespace skillscope::analyzers::store {

Result<std::vector<MatchStats>> query_stats(Database& db, const StatsFilter& filter) {
  auto runs = db.prepare(
      "SELECT r.id, l.path, r.config_hash, r.tool_version, l.duration_s, l.yellow_team, "
      "l.blue_team "
      "FROM runs r JOIN logs l ON l.id = r.log_id WHERE (?1 IS NULL OR l.path GLOB ?1) ORDER BY "
      "l.path, r.id");
  if (!runs) return runs.error();
  runs->bind(1, filter.log_pattern);

  std::vector<MatchStats> out;
  for (;;) {
    auto row = runs->step();
    if (!row) return row.error();
    if (!row.value()) break;
    MatchStats m;
    m.run_id = runs->int64(0);
    m.log_path = runs->text(1);
    m.config_hash = runs->text(2);
    m.tool_version = runs->text(3);
    m.duration_s = runs->real(4);
    const std::string names[2] = {runs->text(5), runs->text(6)};
    std::optional<StoredRun> run;  // read once a team is wanted
    for (world::TeamColor team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
      const std::string& name = names[team == world::TeamColor::kYellow ? 0 : 1];
      const std::string color = world::team_name(team);
      if (filter.team && *filter.team != name && *filter.team != color) continue;
      if (!run) {
        auto read = read_run_by_id(db, m.run_id);
        if (!read) return read.error();
        run = std::move(*read);
      }
      TeamStats ts = team_stats(run->result, team);
      ts.name = name;
      m.teams.push_back(std::move(ts));
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace skillscope::analyzers::store
