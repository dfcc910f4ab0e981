#include "analyzers/store/stats_query.h"

#include <array>

namespace skillscope::analyzers::store {
namespace {
constexpr std::array<const char*, 4> kSkills = {"K", "AnotD", "DR", "DM"};
}

Result<std::vector<MatchStats>> query_stats(Database& db, const StatsFilter& filter) {
  auto runs = db.prepare(
      "SELECT r.id, l.path, r.config_hash, r.tool_version, l.duration_s, l.yellow_team, "
      "l.blue_team "
      "FROM runs r JOIN logs l ON l.id = r.log_id WHERE (?1 IS NULL OR l.path GLOB ?1) ORDER BY "
      "l.path, r.id");
  if (!runs) return runs.error();
  runs->bind(1, filter.log_pattern);
  auto skills = db.prepare(
      "SELECT uses_success, uses_total, threat_pass_success, threat_pass_total, threat_unknown "
      "FROM table1 WHERE run_id = ?1 AND team = ?2 AND observed_skill = ?3");
  auto agree = db.prepare(
      "SELECT agree_total, agree_success, differ_total, differ_success FROM sda_agreement WHERE "
      "run_id = ?1 AND team = ?2");
  auto figs = db.prepare(
      "SELECT possession_s, running_s, passes, passes_completed, interceptions, steals, shots, "
      "goals "
      "FROM match_figures WHERE run_id = ?1 AND team = ?2");
  if (!skills) return skills.error();
  if (!agree) return agree.error();
  if (!figs) return figs.error();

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
    for (int t = 0; t < 2; ++t) {
      TeamStats ts;
      ts.color = t == 0 ? "yellow" : "blue";
      ts.name = names[t];
      if (filter.team && *filter.team != ts.name && *filter.team != ts.color) continue;
      for (const char* sk : kSkills) {
        SkillStats s;
        s.skill = sk;
        skills->bind(1, m.run_id).bind(2, ts.color).bind(3, sk);
        auto r = skills->step();
        if (!r) return r.error();
        if (r.value()) {
          s.uses_success = static_cast<int>(skills->int64(0));
          s.uses_total = static_cast<int>(skills->int64(1));
          s.threat_pass_success = static_cast<int>(skills->int64(2));
          s.threat_pass_total = static_cast<int>(skills->int64(3));
          s.threat_unknown = static_cast<int>(skills->int64(4));
        }
        skills->reset();
        ts.skills.push_back(s);
      }
      agree->bind(1, m.run_id).bind(2, ts.color);
      auto a = agree->step();
      if (!a) return a.error();
      if (a.value()) {
        ts.agreement =
            Agreement{static_cast<int>(agree->int64(0)), static_cast<int>(agree->int64(1)),
                      static_cast<int>(agree->int64(2)), static_cast<int>(agree->int64(3))};
      }
      agree->reset();
      figs->bind(1, m.run_id).bind(2, ts.color);
      auto f = figs->step();
      if (!f) return f.error();
      if (f.value()) {
        ts.figures = MatchFigures{figs->real(0),
                                  figs->real(1),
                                  static_cast<int>(figs->int64(2)),
                                  static_cast<int>(figs->int64(3)),
                                  static_cast<int>(figs->int64(4)),
                                  static_cast<int>(figs->int64(5)),
                                  static_cast<int>(figs->int64(6)),
                                  static_cast<int>(figs->int64(7))};
      }
      figs->reset();
      m.teams.push_back(ts);
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace skillscope::analyzers::store
