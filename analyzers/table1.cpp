#include "analyzers/table1.h"

#include <algorithm>
#include <array>

namespace skillscope::analyzers {
namespace {

constexpr std::array<ObservedSkill, 4> kSkills = {
    ObservedSkill::kKick, ObservedSkill::kAlignNonDribbling, ObservedSkill::kDribblingRotate,
    ObservedSkill::kDribblingMove};

bool inside(const EventWindow& window, Timestamp t) { return !window || window(t); }

MatchFigures figures(const AnalysisResult& r, world::TeamColor team, const EventWindow& window) {
  MatchFigures f;
  for (const PassEvent& p : r.passes) {
    if (!inside(window, p.kick.time)) continue;
    const bool own = p.kick.kicker.team == team;
    if (own && !p.shot) ++f.passes;
    if (own && !p.shot && p.outcome == PassOutcome::kCompleted) ++f.passes_completed;
    if (!own && p.receiver && p.receiver->team == team && p.outcome == PassOutcome::kIntercepted)
      ++f.interceptions;
    if (own && p.shot) ++f.shots;
    // An own goal counts for the other team.
    if ((own && p.outcome == PassOutcome::kGoal) || (!own && p.outcome == PassOutcome::kOwnGoal))
      ++f.goals;
  }
  for (const StealEvent& s : r.steals) {
    if (s.by.team == team && inside(window, s.time)) ++f.steals;
  }
  f.running_s = r.running_s;
  f.possession_s = team == world::TeamColor::kYellow ? r.yellow_possession_s : r.blue_possession_s;
  return f;
}

}  // namespace

const char* table1_column_name(Table1Column c) {
  switch (c) {
    case Table1Column::kUsesSuccess: return "uses kicked";
    case Table1Column::kUsesTotal: return "uses";
    case Table1Column::kThreatPassSuccess: return "threat passes completed";
    case Table1Column::kThreatPassTotal: return "threat passes";
    case Table1Column::kThreatUnknown: return "threat unknown";
  }
  return "?";
}

bool counts_in_table1(const PossessionEpisode& e) {
  return !e.set_piece && e.observed != ObservedSkill::kNone;
}

bool in_table1_cell(const PossessionEpisode& e, const PassEvent* p, Table1Column c) {
  const bool threat_pass = e.threat_at_start.value_or(false) && p && !p->shot;
  switch (c) {
    case Table1Column::kUsesSuccess: return e.end_reason == EpisodeEnd::kKicked;
    case Table1Column::kUsesTotal: return true;
    case Table1Column::kThreatPassSuccess:
      return threat_pass && p->outcome == PassOutcome::kCompleted;
    case Table1Column::kThreatPassTotal: return threat_pass;
    case Table1Column::kThreatUnknown: return !e.threat_at_start.has_value();
  }
  return false;
}

bool is_low_confidence(const PossessionEpisode& e) { return e.confidence < kLowConfidence; }

const PassEvent* pass_of(const PossessionEpisode& e, const std::vector<PassEvent>& passes) {
  return e.pass_index && *e.pass_index < passes.size() ? &passes[*e.pass_index] : nullptr;
}

TeamStats team_stats(const AnalysisResult& r, world::TeamColor team, const EventWindow& window) {
  TeamStats ts;
  ts.color = world::team_name(team);
  for (ObservedSkill s : kSkills) ts.skills.push_back(SkillStats{to_string(s)});
  Agreement agreement;
  bool any_sda = false;
  for (const PossessionEpisode& e : r.episodes) {
    if (e.robot.team != team || !counts_in_table1(e) || !inside(window, e.start)) continue;
    const auto at = std::find(kSkills.begin(), kSkills.end(), e.observed);
    SkillStats& s = ts.skills[static_cast<std::size_t>(at - kSkills.begin())];
    const PassEvent* p = pass_of(e, r.passes);
    s.uses_success += in_table1_cell(e, p, Table1Column::kUsesSuccess);
    s.uses_total += 1;
    s.low_confidence += is_low_confidence(e);
    s.threat_pass_success += in_table1_cell(e, p, Table1Column::kThreatPassSuccess);
    s.threat_pass_total += in_table1_cell(e, p, Table1Column::kThreatPassTotal);
    s.threat_unknown += in_table1_cell(e, p, Table1Column::kThreatUnknown);
    // The SDA's choice at the episode's start against the observed skill.
    if (!e.sda_skill) continue;
    any_sda = true;
    const bool kicked = e.end_reason == EpisodeEnd::kKicked;
    if (*e.sda_skill == to_string(e.observed)) {
      ++agreement.agree_total;
      agreement.agree_success += kicked;
    } else {
      ++agreement.differ_total;
      agreement.differ_success += kicked;
    }
  }
  if (any_sda) ts.agreement = agreement;
  ts.figures = figures(r, team, window);
  return ts;
}

void add_team_stats(TeamStats& into, const TeamStats& from) {
  for (const SkillStats& f : from.skills) {
    auto at = std::find_if(into.skills.begin(), into.skills.end(),
                           [&](const SkillStats& s) { return s.skill == f.skill; });
    if (at == into.skills.end()) at = into.skills.insert(into.skills.end(), SkillStats{f.skill});
    at->uses_success += f.uses_success;
    at->uses_total += f.uses_total;
    at->threat_pass_success += f.threat_pass_success;
    at->threat_pass_total += f.threat_pass_total;
    at->threat_unknown += f.threat_unknown;
    at->low_confidence += f.low_confidence;
  }
  if (from.agreement) {
    Agreement& a = into.agreement ? *into.agreement : into.agreement.emplace();
    a.agree_total += from.agreement->agree_total;
    a.agree_success += from.agreement->agree_success;
    a.differ_total += from.agreement->differ_total;
    a.differ_success += from.agreement->differ_success;
  }
  MatchFigures& m = into.figures;
  const MatchFigures& f = from.figures;
  m.possession_s += f.possession_s;
  m.running_s += f.running_s;
  m.passes += f.passes;
  m.passes_completed += f.passes_completed;
  m.interceptions += f.interceptions;
  m.steals += f.steals;
  m.shots += f.shots;
  m.goals += f.goals;
}

}  // namespace skillscope::analyzers
