#include "tests/analyzers/live/live_test_util.h"

#include <sstream>

#include "analyzers/table1.h"
#include "core/config/project_config.h"
#include "core/log/log_reader.h"

namespace skillscope::testing {

std::vector<LoggedRecord> read_records(const std::string& path) {
  std::vector<LoggedRecord> out;
  auto reader = log::LogReader::open(path);
  if (!reader) return out;
  while (auto r = reader->next())
    out.push_back({r->timestamp.ns(), r->type, {r->payload.begin(), r->payload.end()}});
  return out;
}

analyzers::LogAnalysisOptions default_analysis_options() {
  auto cfg = project::load_project_config("");
  analyzers::LogAnalysisOptions o;
  o.config = cfg->analyzers;
  o.skills = cfg->skills;
  o.world.fusion = cfg->fusion;
  return o;
}

std::string analysis_summary(const analyzers::LogAnalysis& a) {
  std::ostringstream s;
  const auto& r = a.result;
  s << "frames " << r.frames << " running " << r.running_frames << " segments " << r.segments
    << " possession " << r.yellow_possession_s << " " << r.blue_possession_s << " " << r.running_s
    << "\n";
  for (const auto& k : r.kicks) s << "kick " << k.time.ns() << " " << k.kicker.id << "\n";
  for (const auto& p : r.passes)
    s << "pass " << p.kick.time.ns() << " " << static_cast<int>(p.outcome) << "\n";
  for (const auto& e : r.episodes)
    s << "episode " << e.start.ns() << " " << e.end.ns() << " " << e.robot.id << " "
      << static_cast<int>(e.observed) << "\n";
  for (const auto& c : r.possession_changes) s << "change " << c.time.ns() << "\n";
  for (const auto& st : r.steals) s << "steal " << st.time.ns() << "\n";
  for (const auto& t : a.threats) s << "threat " << t.start.ns() << " " << t.end.ns() << "\n";
  for (auto team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    const auto ts = analyzers::team_stats(r, team);
    for (const auto& k : ts.skills)
      s << ts.color << " " << k.skill << " " << k.uses_success << "/" << k.uses_total << " "
        << k.threat_pass_success << "/" << k.threat_pass_total << "\n";
  }
  s << "teams " << a.log.yellow_team << " " << a.log.blue_team << " " << a.log.duration_s << "\n";
  return s.str();
}

}  // namespace skillscope::testing
