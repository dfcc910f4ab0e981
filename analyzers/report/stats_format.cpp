#include "analyzers/report/stats_format.h"

#include "analyzers/report/escape.h"
#include "analyzers/report/stats_tables.h"
#include "analyzers/report/table_format.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace skillscope::analyzers::report {
namespace {

std::string frac(int s, int t) { return std::to_string(s) + "/" + std::to_string(t); }

std::string pct(double part, double whole) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f%%", whole > 0 ? 100.0 * part / whole : 0.0);
  return b;
}

// "P + Pass" is unknown when no episode had its threat evaluated.
std::string threat_cell(const SkillStats& s) {
  if (s.uses_total > 0 && s.threat_unknown == s.uses_total) return "n/a";
  return frac(s.threat_pass_success, s.threat_pass_total);
}

const char* latex_skill(const std::string& s) {
  if (s == "AnotD") return "$A\\neg D$";
  if (s == "DR") return "$D_R$";
  if (s == "DM") return "$D_M$";
  return "$K$";
}

std::string markdown(const std::vector<store::MatchStats>& all) {
  std::ostringstream o;
  for (const auto& m : all) {
    o << "## " << markdown_escape(m.log_path) << "\n\n";
    for (const auto& t : m.teams) {
      o << "### " << markdown_escape(t.name.empty() ? t.color : t.name) << " (" << t.color
        << ")\n\n";
      o << "| Skill | Total # of uses (Success/Total) | P + Pass (Success/Total) | Low "
           "confidence |\n|---|---|---|---|\n";
      for (const auto& s : t.skills)
        o << "| " << s.skill << " | " << frac(s.uses_success, s.uses_total) << " | "
          << threat_cell(s) << " | " << s.low_confidence << " |\n";
      o << "\n";
      if (t.agreement) {
        o << "SDA agreement: agrees " << frac(t.agreement->agree_success, t.agreement->agree_total)
          << " successful, differs " << frac(t.agreement->differ_success, t.agreement->differ_total)
          << " successful\n\n";
      }
      const auto& f = t.figures;
      o << "| possession | passes (completed) | interceptions | steals | shots | goals "
           "|\n|---|---|---|---|---|---|\n";
      o << "| " << pct(f.possession_s, f.running_s) << " | " << f.passes << " ("
        << f.passes_completed << ") | " << f.interceptions << " | " << f.steals << " | " << f.shots
        << " | " << f.goals << " |\n\n";
    }
  }
  return o.str();
}

std::string csv(const std::vector<store::MatchStats>& all) {
  std::ostringstream o;
  o << "log,team_color,team_name,skill,uses_success,uses_total,threat_pass_success,threat_pass_"
       "total,threat_evaluated,low_confidence\n";
  for (const auto& m : all)
    for (const auto& t : m.teams)
      for (const auto& s : t.skills)
        o << csv_cell(m.log_path) << "," << t.color << "," << csv_cell(t.name) << "," << s.skill
          << "," << s.uses_success << "," << s.uses_total << "," << s.threat_pass_success << ","
          << s.threat_pass_total << "," << (s.threat_unknown == 0 ? 1 : 0) << ","
          << s.low_confidence << "\n";
  o << "\nlog,team_color,team_name,possession_s,running_s,passes,passes_completed,interceptions,"
       "steals,shots,goals\n";
  for (const auto& m : all)
    for (const auto& t : m.teams) {
      const auto& f = t.figures;
      char num[64];
      std::snprintf(num, sizeof num, "%.3f,%.3f", f.possession_s, f.running_s);
      o << csv_cell(m.log_path) << "," << t.color << "," << csv_cell(t.name) << "," << num << ","
        << f.passes << "," << f.passes_completed << "," << f.interceptions << "," << f.steals << ","
        << f.shots << "," << f.goals << "\n";
    }
  return o.str();
}

std::string latex(const std::vector<store::MatchStats>& all) {
  std::ostringstream o;
  for (const auto& m : all)
    for (const auto& t : m.teams) {
      o << "\\begin{tabular}{lccc}\n\\hline\n\\multicolumn{4}{c}{"
        << latex_escape(t.name.empty() ? t.color : t.name) << " --- " << latex_escape(m.log_path)
        << "}\\\\\n\\hline\n"
        << "Skill & Total \\# of Uses & P + Pass & Low \\\\\n & (Success/Total) & "
           "(Success/Total) & confidence \\\\\n\\hline\n";
      for (const auto& s : t.skills)
        o << latex_skill(s.skill) << " & " << frac(s.uses_success, s.uses_total) << " & "
          << threat_cell(s) << " & " << s.low_confidence << " \\\\\n";
      o << "\\hline\n\\end{tabular}\n\n";
    }
  return o.str();
}

std::string json(const std::vector<store::MatchStats>& all) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& m : all) {
    nlohmann::ordered_json jm{{"log", m.log_path},
                              {"run_id", m.run_id},
                              {"config_hash", m.config_hash},
                              {"tool_version", m.tool_version},
                              {"duration_s", m.duration_s}};
    nlohmann::ordered_json teams = nlohmann::ordered_json::array();
    for (const auto& t : m.teams) {
      nlohmann::ordered_json jt{{"color", t.color}, {"name", t.name}};
      nlohmann::ordered_json rows = nlohmann::ordered_json::array();
      for (const auto& s : t.skills) {
        rows.push_back({{"skill", s.skill},
                        {"uses_success", s.uses_success},
                        {"uses_total", s.uses_total},
                        {"threat_pass_success", s.threat_pass_success},
                        {"threat_pass_total", s.threat_pass_total},
                        {"threat_evaluated", s.threat_unknown == 0},
                        {"low_confidence", s.low_confidence}});
      }
      jt["table1"] = rows;
      if (t.agreement) {
        jt["sda_agreement"] = {{"agree_total", t.agreement->agree_total},
                               {"agree_success", t.agreement->agree_success},
                               {"differ_total", t.agreement->differ_total},
                               {"differ_success", t.agreement->differ_success}};
      } else {
        jt["sda_agreement"] = nullptr;
      }
      const auto& f = t.figures;
      jt["figures"] = {{"possession_s", f.possession_s},
                       {"running_s", f.running_s},
                       {"passes", f.passes},
                       {"passes_completed", f.passes_completed},
                       {"interceptions", f.interceptions},
                       {"steals", f.steals},
                       {"shots", f.shots},
                       {"goals", f.goals}};
      teams.push_back(jt);
    }
    jm["teams"] = teams;
    out.push_back(jm);
  }
  return json_text(out);
}

}  // namespace

Table table1_table(const TeamStats& t) {
  Table out{
      "table1",
      "Table 1",
      {"Skill", "Total # of uses (Success/Total)", "P + Pass (Success/Total)", "Low confidence"},
      {},
      {}};
  for (const auto& s : t.skills)
    out.rows.push_back({s.skill, frac(s.uses_success, s.uses_total), threat_cell(s),
                        std::to_string(s.low_confidence)});
  return out;
}

std::string agreement_text(const TeamStats& t) {
  if (!t.agreement) return "n/a";
  return "agrees " + frac(t.agreement->agree_success, t.agreement->agree_total) +
         " successful, differs " + frac(t.agreement->differ_success, t.agreement->differ_total) +
         " successful";
}

Table figures_table(const TeamStats& t) {
  const auto& f = t.figures;
  return Table{"figures",
               "Match figures",
               {"possession", "passes (completed)", "interceptions", "steals", "shots", "goals"},
               {{pct(f.possession_s, f.running_s),
                 std::to_string(f.passes) + " (" + std::to_string(f.passes_completed) + ")",
                 std::int64_t{f.interceptions}, std::int64_t{f.steals}, std::int64_t{f.shots},
                 std::int64_t{f.goals}}},
               {}};
}

std::optional<Format> parse_format(std::string_view n) {
  if (n == "md" || n == "markdown") return Format::kMarkdown;
  if (n == "csv") return Format::kCsv;
  if (n == "latex" || n == "tex") return Format::kLatex;
  if (n == "json") return Format::kJson;
  return std::nullopt;
}

std::string format_stats(const std::vector<store::MatchStats>& stats, Format format) {
  switch (format) {
    case Format::kMarkdown: return markdown(stats);
    case Format::kCsv: return csv(stats);
    case Format::kLatex: return latex(stats);
    case Format::kJson: return json(stats);
  }
  return {};
}

}  // namespace skillscope::analyzers::report
