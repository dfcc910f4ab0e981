#include "analyzers/html_report/svg_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "analyzers/report/escape.h"

namespace skillscope::analyzers::html {
namespace {

using report::html_escape;

// Fixed precision so that equal reports give equal bytes.
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string secs(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

// Field metres to SVG pixels: x to the right, y up, the boundary around the lines.
struct FieldFrame {
  double length, width, margin, scale = 60;
  explicit FieldFrame(const world::FieldGeometry& f)
      : length(f.length > 0 ? f.length : 9.0),
        width(f.width > 0 ? f.width : 6.0),
        margin(std::max(0.3, f.boundary_width)) {}
  double px(double x) const { return (x + length / 2 + margin) * scale; }
  double py(double y) const { return (width / 2 + margin - y) * scale; }
  double w() const { return (length + 2 * margin) * scale; }
  double h() const { return (width + 2 * margin) * scale; }
};

std::string open_svg(double w, double h, const std::string& cls, const std::string& label) {
  return "<svg class=\"plot " + cls + "\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " +
         num(w) + " " + num(h) + "\" role=\"img\" aria-label=\"" + html_escape(label) + "\">";
}

// The field's lines, goals and centre circle.
std::string field_lines(const FieldFrame& f, const world::FieldGeometry& g) {
  std::ostringstream o;
  o << "<rect class=\"turf\" x=\"0\" y=\"0\" width=\"" << num(f.w()) << "\" height=\"" << num(f.h())
    << "\"/>";
  o << "<g class=\"lines\"><rect x=\"" << num(f.px(-f.length / 2)) << "\" y=\""
    << num(f.py(f.width / 2)) << "\" width=\"" << num(f.length * f.scale) << "\" height=\""
    << num(f.width * f.scale) << "\"/>";
  o << "<line x1=\"" << num(f.px(0)) << "\" y1=\"" << num(f.py(f.width / 2)) << "\" x2=\""
    << num(f.px(0)) << "\" y2=\"" << num(f.py(-f.width / 2)) << "\"/>";
  o << "<circle cx=\"" << num(f.px(0)) << "\" cy=\"" << num(f.py(0)) << "\" r=\""
    << num(0.5 * f.scale) << "\"/>";
  const double gw = g.goal_width > 0 ? g.goal_width : 1.0;
  for (double side : {-1.0, 1.0}) {
    const double x = side * f.length / 2;
    o << "<rect x=\"" << num(f.px(side < 0 ? x : x - g.penalty_area_depth)) << "\" y=\""
      << num(f.py(g.penalty_area_width / 2)) << "\" width=\"" << num(g.penalty_area_depth * f.scale)
      << "\" height=\"" << num(g.penalty_area_width * f.scale) << "\"/>";
    o << "<line class=\"goal\" x1=\"" << num(f.px(x)) << "\" y1=\"" << num(f.py(gw / 2))
      << "\" x2=\"" << num(f.px(x)) << "\" y2=\"" << num(f.py(-gw / 2)) << "\"/>";
  }
  o << "</g>";
  return o.str();
}

// The x axis of a time plot: a tick every `step` seconds.
double tick_step(double duration) {
  for (double s : {1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 60.0, 120.0, 300.0, 600.0, 900.0})
    if (duration / s <= 12) return s;
  return 1800.0;
}

const char* team_class(std::optional<world::TeamColor> t) {
  if (!t) return "nobody";
  return *t == world::TeamColor::kYellow ? "yellow" : "blue";
}

}  // namespace

const char* outcome_class(world::PassOutcome o) {
  switch (o) {
    case world::PassOutcome::kCompleted: return "completed";
    case world::PassOutcome::kIntercepted: return "intercepted";
    case world::PassOutcome::kOutTouchLine:
    case world::PassOutcome::kOutGoalLine: return "out";
    case world::PassOutcome::kGoal: return "goal";
    case world::PassOutcome::kShotMissed: return "missed";
    case world::PassOutcome::kOther:
    case world::PassOutcome::kOwnGoal: return "other";
  }
  return "other";
}

std::string possession_timeline_svg(const MatchReport& r) {
  const double w = 1000, left = 24, bar_y = 10, bar_h = 28;
  const double dur = std::max(r.header.duration_s, 1e-3);
  auto x = [&](double t) { return left + std::clamp(t / dur, 0.0, 1.0) * (w - 2 * left); };
  std::ostringstream o;
  o << open_svg(w, 70, "possession", "Possession over the match");
  double from = 0;
  std::optional<world::TeamColor> holder;
  auto span = [&](double to) {
    if (to <= from) return;
    o << "<rect class=\"span " << team_class(holder) << "\" x=\"" << num(x(from)) << "\" y=\""
      << num(bar_y) << "\" width=\"" << num(std::max(0.5, x(to) - x(from))) << "\" height=\""
      << num(bar_h) << "\"><title>" << team_class(holder) << " " << secs(from) << "-" << secs(to)
      << " s</title></rect>";
  };
  for (const PossessionChange& c : r.result.possession_changes) {
    const double t = seconds_in(r, c.time);
    span(t);
    from = std::max(from, t);
    holder = c.to;
  }
  span(dur);
  const double step = tick_step(dur);
  o << "<g class=\"axis\">";
  for (double t = 0; t <= dur + 1e-9; t += step) {
    o << "<line x1=\"" << num(x(t)) << "\" y1=\"" << num(bar_y + bar_h) << "\" x2=\"" << num(x(t))
      << "\" y2=\"" << num(bar_y + bar_h + 6) << "\"/><text x=\"" << num(x(t)) << "\" y=\""
      << num(bar_y + bar_h + 20) << "\" text-anchor=\"middle\">" << num(t) << " s</text>";
  }
  o << "</g></svg>";
  return o.str();
}

std::string pass_map_svg(const MatchReport& r, world::TeamColor team) {
  const FieldFrame f(r.field);
  // Which passes began under a threat: their episode's threat at its start.
  std::vector<bool> threatened(r.result.passes.size(), false);
  for (const PossessionEpisode& e : r.result.episodes)
    if (e.pass_index && *e.pass_index < threatened.size() && e.threat_at_start.value_or(false))
      threatened[*e.pass_index] = true;
  std::ostringstream o;
  o << open_svg(f.w(), f.h(), std::string("passmap ") + team_class(team),
                std::string("Passes of ") + team_class(team));
  o << "<defs>";
  for (const char* c : {"completed", "intercepted", "out", "goal", "missed", "other"}) {
    o << "<marker id=\"arrow-" << team_class(team) << "-" << c
      << "\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"6\" markerHeight=\"6\" "
         "orient=\"auto-start-reverse\"><path class=\"head "
      << c << "\" d=\"M0,0 L10,5 L0,10 z\"/></marker>";
  }
  o << "</defs>" << field_lines(f, r.field);
  for (std::size_t i = 0; i < r.result.passes.size(); ++i) {
    const PassEvent& p = r.result.passes[i];
    if (p.kick.kicker.team != team) continue;
    const char* oc = outcome_class(p.outcome);
    const Eigen::Vector2d a = p.kick.position, b = p.end_position;
    o << "<line class=\"pass " << oc << (threatened[i] ? " threat" : "") << "\" x1=\""
      << num(f.px(a.x())) << "\" y1=\"" << num(f.py(a.y())) << "\" x2=\"" << num(f.px(b.x()))
      << "\" y2=\"" << num(f.py(b.y())) << "\" marker-end=\"url(#arrow-" << team_class(team) << "-"
      << oc << ")\"><title>" << secs(seconds_in(r, p.kick.time)) << " s: robot " << p.kick.kicker.id
      << ", " << to_string(p.outcome) << (threatened[i] ? ", under threat" : "")
      << "</title></line>";
    if (threatened[i])
      o << "<circle class=\"threat-mark\" cx=\"" << num(f.px(a.x())) << "\" cy=\""
        << num(f.py(a.y())) << "\" r=\"9\"/>";
  }
  o << "</svg>";
  return o.str();
}

std::string heat_map_svg(const MatchReport& r) {
  const FieldFrame f(r.field);
  const int nx = std::max(1, static_cast<int>(std::ceil(f.length))),
            ny = std::max(1, static_cast<int>(std::ceil(f.width)));
  std::map<std::pair<int, int>, int> cells;
  for (const FieldEvent& e : r.threat_places) {
    const int ix =
        std::clamp(static_cast<int>((e.position.x() + f.length / 2) / f.length * nx), 0, nx - 1);
    const int iy =
        std::clamp(static_cast<int>((e.position.y() + f.width / 2) / f.width * ny), 0, ny - 1);
    ++cells[{ix, iy}];
  }
  int most = 1;
  for (const auto& [k, n] : cells) most = std::max(most, n);
  std::ostringstream o;
  o << open_svg(f.w(), f.h(), "heatmap", "Where threats and steals happened")
    << field_lines(f, r.field);
  const double cw = f.length / nx, ch = f.width / ny;
  for (const auto& [k, n] : cells) {
    const double x0 = -f.length / 2 + k.first * cw, y1 = -f.width / 2 + (k.second + 1) * ch;
    o << "<rect class=\"heat\" data-count=\"" << n << "\" x=\"" << num(f.px(x0)) << "\" y=\""
      << num(f.py(y1)) << "\" width=\"" << num(cw * f.scale) << "\" height=\"" << num(ch * f.scale)
      << "\" fill-opacity=\"" << num(0.15 + 0.75 * n / most) << "\"><title>" << n << " threat"
      << (n == 1 ? "" : "s") << "</title></rect>";
  }
  for (const FieldEvent& s : r.steal_places) {
    const double x = f.px(s.position.x()), y = f.py(s.position.y());
    o << "<path class=\"steal\" d=\"M" << num(x - 7) << "," << num(y - 7) << " L" << num(x + 7)
      << "," << num(y + 7) << " M" << num(x - 7) << "," << num(y + 7) << " L" << num(x + 7) << ","
      << num(y - 7) << "\"><title>steal at " << secs(s.t_s) << " s</title></path>";
  }
  o << "</svg>";
  return o.str();
}

std::string table1_bars_svg(const MatchReport& r) {
  int most = 1;
  for (const TeamStats& t : r.teams)
    for (const SkillStats& s : t.skills) most = std::max(most, s.uses_total);
  const double w = 640, h = 260, left = 40, bottom = 220, top = 20;
  const std::size_t skills = r.teams.empty() ? 0 : r.teams.front().skills.size();
  const double group = (w - left - 10) / std::max<std::size_t>(1, skills), bar = group / 4;
  auto y = [&](double v) { return bottom - (bottom - top) * v / most; };
  std::ostringstream o;
  o << open_svg(w, h, "bars", "Table 1 uses and successes by skill");
  o << "<g class=\"axis\"><line x1=\"" << num(left) << "\" y1=\"" << num(bottom) << "\" x2=\""
    << num(w - 10) << "\" y2=\"" << num(bottom) << "\"/>";
  for (int v = 0; v <= most; v += std::max(1, most / 5))
    o << "<text x=\"" << num(left - 6) << "\" y=\"" << num(y(v) + 4) << "\" text-anchor=\"end\">"
      << v << "</text>";
  o << "</g>";
  for (std::size_t s = 0; s < skills; ++s) {
    const double gx = left + s * group + bar / 2;
    for (std::size_t ti = 0; ti < r.teams.size(); ++ti) {
      const TeamStats& t = r.teams[ti];
      if (s >= t.skills.size()) continue;
      const SkillStats& k = t.skills[s];
      const double x = gx + ti * (bar * 1.5);
      o << "<rect class=\"bar total " << t.color << "\" x=\"" << num(x) << "\" y=\""
        << num(y(k.uses_total)) << "\" width=\"" << num(bar) << "\" height=\""
        << num(bottom - y(k.uses_total)) << "\"><title>"
        << html_escape(t.name.empty() ? t.color : t.name) << " " << k.skill << ": " << k.uses_total
        << " uses</title></rect>";
      o << "<rect class=\"bar success " << t.color << "\" x=\"" << num(x) << "\" y=\""
        << num(y(k.uses_success)) << "\" width=\"" << num(bar) << "\" height=\""
        << num(bottom - y(k.uses_success)) << "\"><title>"
        << html_escape(t.name.empty() ? t.color : t.name) << " " << k.skill << ": "
        << k.uses_success << " successes</title></rect>";
    }
    o << "<text class=\"label\" x=\"" << num(gx + bar * 1.25) << "\" y=\"" << num(bottom + 18)
      << "\" text-anchor=\"middle\">" << html_escape(r.teams.front().skills[s].skill) << "</text>";
  }
  o << "</svg>";
  return o.str();
}

std::string ept_vs_outcome_svg(const MatchReport& r) {
  const std::vector<const char*> rows{"completed", "intercepted", "out", "goal", "missed", "other"};
  const double w = 640, left = 100, right = 20, row_h = 28, top = 10;
  const double h = top + rows.size() * row_h + 40;
  auto x = [&](double e) { return left + std::clamp(e, 0.0, 1.0) * (w - left - right); };
  std::ostringstream o;
  o << open_svg(w, h, "ept", "E(pt) at the kick against the pass outcome");
  o << "<g class=\"axis\">";
  for (std::size_t i = 0; i < rows.size(); ++i)
    o << "<text x=\"" << num(left - 8) << "\" y=\"" << num(top + (i + 0.5) * row_h + 4)
      << "\" text-anchor=\"end\">" << rows[i] << "</text><line class=\"grid\" x1=\"" << num(left)
      << "\" y1=\"" << num(top + (i + 0.5) * row_h) << "\" x2=\"" << num(w - right) << "\" y2=\""
      << num(top + (i + 0.5) * row_h) << "\"/>";
  const double base = top + rows.size() * row_h;
  for (int k = 0; k <= 10; k += 2)
    o << "<text x=\"" << num(x(k / 10.0)) << "\" y=\"" << num(base + 18)
      << "\" text-anchor=\"middle\">" << num(k / 10.0) << "</text>";
  o << "</g>";
  for (const PossessionEpisode& e : r.result.episodes) {
    if (!e.pass_index || *e.pass_index >= r.result.passes.size() || !e.e_hindsight) continue;
    const PassEvent& p = r.result.passes[*e.pass_index];
    const char* oc = outcome_class(p.outcome);
    const auto row = std::find_if(rows.begin(), rows.end(),
                                  [&](const char* c) { return std::string(c) == oc; }) -
                     rows.begin();
    o << "<circle class=\"dot " << oc << "\" cx=\"" << num(x(*e.e_hindsight)) << "\" cy=\""
      << num(top + (row + 0.5) * row_h) << "\" r=\"6\"><title>" << secs(seconds_in(r, p.kick.time))
      << " s: E = " << secs(*e.e_hindsight) << ", " << to_string(p.outcome) << "</title></circle>";
  }
  o << "</svg>";
  return o.str();
}

}  // namespace skillscope::analyzers::html
