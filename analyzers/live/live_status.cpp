#include "analyzers/live/live_status.h"

#include <cstdio>

#include "core/skills/skill.h"

namespace skillscope::live {

std::string format_team_line(const TeamLive& t) {
  std::string line = t.color;
  if (!t.name.empty()) line += " " + t.name;
  line += ": ";
  {
    char buf[48];
    std::snprintf(buf, sizeof buf, "possession %.1f s, ", t.stats.figures.possession_s);
    line += buf;
  }
  if (t.carrier) {
    line += "ball #" + std::to_string(*t.carrier) + (t.holds ? " holds" : " approaches");
    if (t.threat) {
      char buf[48];
      if (t.d_t) {
        std::snprintf(buf, sizeof buf, ", threat (d_T %.2f s)", *t.d_t);
      } else {
        std::snprintf(buf, sizeof buf, ", threat");
      }
      line += buf;
    } else {
      line += ", no threat";
    }
    line += ", SDA ";
    line += t.choice ? skills::skill_name(*t.choice) : "-";
  } else {
    line += "no carrier";
  }
  const auto& f = t.stats.figures;
  line += " | passes " + std::to_string(f.passes) + ": " + std::to_string(f.passes_completed) +
          " completed, " + std::to_string(f.interceptions) + " intercepted";
  line += " | Table 1";
  for (const auto& s : t.stats.skills)
    line +=
        " " + s.skill + " " + std::to_string(s.uses_success) + "/" + std::to_string(s.uses_total);
  return line;
}

std::string format_run_line(const LiveStatus& s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.1f s, %llu frames, %llu packets (%llu undecodable)", s.seconds,
                static_cast<unsigned long long>(s.frames),
                static_cast<unsigned long long>(s.packets),
                static_cast<unsigned long long>(s.undecodable));
  std::string line = buf;
  if (!s.stage.empty()) line += ", " + s.stage;
  return line;
}

}  // namespace skillscope::live
