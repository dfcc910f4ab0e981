#include "analyzers/html_report/html_page.h"

#include <cstdio>
#include <sstream>

#include "analyzers/html_report/page_style.h"
#include "analyzers/html_report/svg_plots.h"
#include "analyzers/report/escape.h"
#include "analyzers/report/stats_tables.h"
#include "core/common/overloaded.h"

namespace skillscope::analyzers::html {
namespace {

using report::html_escape;

std::string secs(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string cell_text(const report::Cell& c) {
  return std::visit(Overloaded{[](std::monostate) { return std::string(); },
                               [](const std::string& s) { return s; },
                               [](std::int64_t v) { return std::to_string(v); },
                               [](double v) {
                                 char b[32];
                                 std::snprintf(b, sizeof b, "%.3f", v);
                                 return std::string(b);
                               }},
                    c);
}

bool numeric(const report::Cell& c) {
  return std::holds_alternative<std::int64_t>(c) || std::holds_alternative<double>(c);
}

std::string team_label(const TeamStats& t) {
  return t.name.empty() ? t.color : t.name + " (" + t.color + ")";
}

std::string page_start(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<meta name=\"color-scheme\" content=\"light dark\">\n<title>" +
         html_escape(title) + "</title>\n<style>" + kPageStyle + "</style>\n</head>\n<body>\n";
}

std::string gui_line(const PageOptions& o, double t) {
  return "<code>skillscope-gui " + html_escape(shell_word(o.gui_log)) + " --at " + secs(t) +
         "</code>";
}

// A team's Table 1 in the paper's layout, its SDA agreement and its match figures.
std::string team_card(const TeamStats& t) {
  std::ostringstream o;
  o << "<div class=\"card team " << t.color << "\"><h3>" << html_escape(team_label(t)) << "</h3>"
    << html_table(report::table1_table(t))
    << "<p class=\"agreement\">SDA agreement: " << html_escape(report::agreement_text(t)) << "</p>"
    << html_table(report::figures_table(t)) << "</div>";
  return o.str();
}

std::string legend_outcomes() {
  std::string s = "<div class=\"legend\">";
  for (const char* c : {"completed", "intercepted", "out", "goal", "missed", "other"})
    s += std::string("<span><span class=\"swatch ") + c + "\"></span>" + c + "</span>";
  return s + "<span>dashed and ringed: under a possession threat (eq. (2))</span></div>";
}

std::string header_section(const MatchReport& r) {
  const MatchHeader& h = r.header;
  auto name = [](const std::string& n, const char* colour) { return n.empty() ? colour : n; };
  auto score = [](const std::optional<std::uint32_t>& s) {
    return s ? std::to_string(*s) : std::string("?");
  };
  std::ostringstream o;
  o << "<section id=\"match-header\"><h1>" << html_escape(name(h.yellow_name, "yellow")) << " vs "
    << html_escape(name(h.blue_name, "blue")) << "</h1><div class=\"score\"><span "
    << "class=\"yellow\">" << score(h.yellow_score) << "</span> : <span class=\"blue\">"
    << score(h.blue_score) << "</span></div><dl class=\"facts\">";
  auto fact = [&](const char* k, const std::string& v) {
    o << "<dt>" << k << "</dt><dd>" << html_escape(v) << "</dd>";
  };
  fact("teams", name(h.yellow_name, "?") + " (yellow), " + name(h.blue_name, "?") + " (blue)");
  std::string stages;
  for (const auto& s : h.stages) stages += (stages.empty() ? "" : ", ") + s;
  fact("stages", stages.empty() ? "none given" : stages);
  fact("duration", secs(h.duration_s) + " s" + (h.complete ? "" : " (the log ended in a fault)"));
  fact("log", h.log_name);
  fact("log path", h.log_path);
  fact("log content hash", h.content_hash);
  fact("config hash", h.config_hash);
  fact("tool version", "skillscope " + h.tool_version);
  o << "</dl></section>\n";
  return o.str();
}

std::string episodes_section(const MatchReport& r, const PageOptions& opt) {
  std::ostringstream o;
  o << "<section id=\"episodes\"><h2>Episodes</h2><p class=\"muted\">" << r.result.episodes.size()
    << " possession episodes; each line opens the GUI at the episode's start.</p>"
    << "<div class=\"list\"><table><thead><tr><th>start s</th><th>end s</th><th>robot</th>"
       "<th>observed</th><th>ended</th><th>threat</th><th>SDA</th><th>pass</th><th>open</th>"
       "</tr></thead><tbody>";
  for (const PossessionEpisode& e : r.result.episodes) {
    const PassEvent* p = pass_of(e, r.result.passes);
    const double t = seconds_in(r, e.start);
    o << "<tr class=\"episode\"><td class=\"num\">" << secs(t) << "</td><td class=\"num\">"
      << secs(seconds_in(r, e.end)) << "</td><td>" << team_name(e.robot.team) << " " << e.robot.id
      << "</td><td>" << to_string(e.observed) << (e.set_piece ? " (set piece)" : "") << "</td><td>"
      << to_string(e.end_reason) << "</td><td>"
      << (e.threat_at_start ? (*e.threat_at_start ? "yes" : "no") : "n/a") << "</td><td>"
      << html_escape(e.sda_skill.value_or("")) << "</td><td>" << (p ? to_string(p->outcome) : "")
      << "</td><td>" << gui_line(opt, t) << "</td></tr>";
  }
  o << "</tbody></table></div></section>\n";
  return o.str();
}

std::string passes_section(const MatchReport& r, const PageOptions& opt) {
  std::ostringstream o;
  o << "<section id=\"passes\"><h2>Passes</h2><p class=\"muted\">" << r.result.passes.size()
    << " passes and shots; each line opens the GUI at the kick.</p>"
    << "<div class=\"list\"><table><thead><tr><th>kick s</th><th>kicker</th><th>receiver</th>"
       "<th>outcome</th><th>length m</th><th>shot</th><th>open</th></tr></thead><tbody>";
  for (const PassEvent& p : r.result.passes) {
    const double t = seconds_in(r, p.kick.time);
    char len[32];
    std::snprintf(len, sizeof len, "%.2f", p.length);
    o << "<tr class=\"pass-row\"><td class=\"num\">" << secs(t) << "</td><td>"
      << team_name(p.kick.kicker.team) << " " << p.kick.kicker.id << "</td><td>"
      << (p.receiver
              ? std::string(team_name(p.receiver->team)) + " " + std::to_string(p.receiver->id)
              : std::string("-"))
      << "</td><td>" << to_string(p.outcome) << "</td><td class=\"num\">" << len << "</td><td>"
      << (p.shot ? "yes" : "no") << "</td><td>" << gui_line(opt, t) << "</td></tr>";
  }
  o << "</tbody></table></div></section>\n";
  return o.str();
}

std::string plots_section(const MatchReport& r) {
  std::ostringstream o;
  o << "<section id=\"plots\"><h2>Pictures</h2>"
    << "<figure id=\"possession-timeline\">" << possession_timeline_svg(r)
    << "<figcaption><span class=\"legend\"><span><span class=\"swatch yellow\"></span>yellow</span>"
       "<span><span class=\"swatch blue\"></span>blue</span><span><span class=\"swatch "
       "nobody\"></span>nobody</span></span>Who held the ball, over the "
       "match.</figcaption></figure>"
    << legend_outcomes() << "<div class=\"figs\">";
  for (auto team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    const TeamStats& t = r.teams[team == world::TeamColor::kYellow ? 0 : 1];
    o << "<figure id=\"pass-map-" << team_name(team) << "\">" << pass_map_svg(r, team)
      << "<figcaption>Passes of " << html_escape(team_label(t))
      << ": from the kick to where the ball ended.</figcaption></figure>";
  }
  o << "<figure id=\"heat-map\">" << heat_map_svg(r) << "<figcaption>" << r.threat_places.size()
    << " threats at their start (per square metre, darker is more) and " << r.steal_places.size()
    << " steals (crosses).</figcaption></figure>"
    << "<figure id=\"table1-bars\">" << table1_bars_svg(r)
    << "<figcaption>Table 1 by skill: uses (outline) and successes (filled), yellow then "
       "blue.</figcaption></figure>"
    << "<figure id=\"ept-outcome\">" << ept_vs_outcome_svg(r)
    << "<figcaption>E(pt) of each pass's target (the kick's own, at the episode's start) "
       "against its outcome.</figcaption></figure></div></section>\n";
  return o.str();
}

}  // namespace

std::string shell_word(const std::string& s) {
  const bool safe = !s.empty() && s.find_first_not_of(
                                      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                      "0123456789_./+-:,=@%") == std::string::npos;
  if (safe) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string html_table(const report::Table& t) {
  std::ostringstream o;
  o << "<table class=\"" << html_escape(t.name) << "\"><caption>" << html_escape(t.title)
    << "</caption><thead><tr>";
  for (const auto& c : t.columns) o << "<th>" << html_escape(c) << "</th>";
  o << "</tr></thead><tbody>";
  for (const auto& row : t.rows) {
    o << "<tr>";
    for (const auto& c : row)
      o << (numeric(c) ? "<td class=\"num\">" : "<td>") << html_escape(cell_text(c)) << "</td>";
    o << "</tr>";
  }
  o << "</tbody></table>";
  if (!t.note.empty()) o << "<p class=\"muted note\">" << html_escape(t.note) << "</p>";
  return o.str();
}

std::string match_page(const MatchReport& r, const PageOptions& opt) {
  const MatchHeader& h = r.header;
  std::ostringstream o;
  o << page_start("skillscope report: " + h.log_name);
  if (!opt.tournament_href.empty())
    o << "<p><a href=\"" << html_escape(opt.tournament_href) << "\">&larr; tournament</a></p>";
  o << header_section(r);
  o << "<section id=\"table1\"><h2>Table 1, SDA agreement and match figures</h2><p "
       "class=\"muted\">Per observed skill, the uses that ended in the robot's kick and the "
       "passes begun under a possession threat that were completed (the paper's Table 1).</p>"
       "<div class=\"teams\">";
  for (const TeamStats& t : r.teams) o << team_card(t);
  o << "</div></section>\n" << plots_section(r);
  if (!r.comparison.empty()) {
    o << "<section id=\"comparison\"><h2>Variant comparison</h2>";
    for (const auto& t : r.comparison) o << "<div class=\"wide\">" << html_table(t) << "</div>";
    o << "</section>\n";
  }
  o << episodes_section(r, opt) << passes_section(r, opt);
  o << "<footer>Made by skillscope " << html_escape(h.tool_version) << " from "
    << html_escape(h.log_name) << " (" << html_escape(h.content_hash) << "), config "
    << html_escape(h.config_hash) << ".</footer>\n</body>\n</html>\n";
  return o.str();
}

std::string tournament_page(const std::vector<MatchReport>& matches,
                            const std::vector<std::string>& hrefs) {
  std::ostringstream o;
  o << page_start("skillscope tournament report");
  o << "<section id=\"tournament-header\"><h1>Tournament</h1><p>" << matches.size() << " matches";
  if (!matches.empty())
    o << ", skillscope " << html_escape(matches.front().header.tool_version) << ", config "
      << html_escape(matches.front().header.config_hash);
  o << ".</p></section>\n<section id=\"matches\"><h2>Matches</h2><table><thead><tr><th>match"
       "</th><th>score</th><th>duration s</th><th>log</th></tr></thead><tbody>";
  for (std::size_t i = 0; i < matches.size(); ++i) {
    const MatchHeader& h = matches[i].header;
    auto score = [](const std::optional<std::uint32_t>& s) {
      return s ? std::to_string(*s) : std::string("?");
    };
    o << "<tr class=\"match\"><td><a href=\"" << html_escape(i < hrefs.size() ? hrefs[i] : "")
      << "\">" << html_escape(h.yellow_name.empty() ? "yellow" : h.yellow_name) << " vs "
      << html_escape(h.blue_name.empty() ? "blue" : h.blue_name) << "</a></td><td>"
      << score(h.yellow_score) << " : " << score(h.blue_score) << "</td><td class=\"num\">"
      << secs(h.duration_s) << "</td><td>" << html_escape(h.log_name) << "</td></tr>";
  }
  o << "</tbody></table></section>\n<section id=\"table1\"><h2>Table 1 per team over its "
       "matches</h2><div class=\"teams\">";
  for (const TeamStats& t : tournament_teams(matches)) o << team_card(t);
  o << "</div></section>\n</body>\n</html>\n";
  return o.str();
}

}  // namespace skillscope::analyzers::html
