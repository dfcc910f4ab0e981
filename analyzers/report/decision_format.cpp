#include "analyzers/report/decision_format.h"

#include <cmath>
#include <cstdio>
#include <optional>

namespace skillscope::analyzers {
namespace {

using skills::Decision;
using skills::DecisionRow;
using skills::sda_branch_reason;
using skills::skill_name;
using skills::SkillCommand;

std::string num(double v, int decimals = 4) {
  char buf[64];
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // no "-0.0000"
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Empty (CSV), "-" (text) or null (JSON) for a missing value.
template <typename T>
std::string opt(const std::optional<T>& v, DecisionFormat f, int decimals = 4) {
  if (!v) return f == DecisionFormat::kJson ? "null" : (f == DecisionFormat::kText ? "-" : "");
  if constexpr (std::is_floating_point_v<T>) {
    return num(*v, decimals);
  } else {
    return std::to_string(*v);
  }
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// One row of each format; the columns are listed in docs/skills.md.
void write_csv_row(std::ostream& out, const DecisionRow& row, const std::string& config_hash) {
  const Decision& d = row.decision;
  const SkillCommand& c = row.command;
  const char* team = world::team_name(row.team);
  const char* kind = skills::target_kind_name(d.target.kind);
  std::optional<double> kick = c.kick_speed;
  out << row.frame_index << ',' << num(row.t_rel) << ',' << team << ',' << row.robot << ','
      << skills::carrier_claim_name(row.claim) << ',' << kind << ',' << num(d.target.point.x())
      << ',' << num(d.target.point.y()) << ',' << opt(d.target.receiver, DecisionFormat::kCsv)
      << ',' << num(d.evaluation.e) << ',' << num(d.evaluation.f_angle) << ','
      << num(d.evaluation.f_intercept) << ',' << num(d.evaluation.f_distance) << ','
      << (d.alignment.aligned ? 1 : 0) << ',' << num(d.alignment.cosine) << ','
      << (d.threat.threat ? 1 : 0) << ',' << num(d.threat.d_rho) << ','
      << opt(d.threat.d_t, DecisionFormat::kCsv) << ','
      << opt(d.threat.opponent, DecisionFormat::kCsv) << ',' << skill_name(d.skill) << ','
      << sda_branch_reason(d.branch) << ',' << num(c.target_location.x()) << ','
      << num(c.target_location.y()) << ',' << num(c.target_angle) << ',' << (c.dribbler ? 1 : 0)
      << ',' << opt(kick, DecisionFormat::kCsv, 3) << ',' << c.path.size() << ','
      << opt(c.angular_velocity, DecisionFormat::kCsv, 3) << ',' << config_hash << ','
      << (d.alignment.heading_estimated ? 1 : 0) << '\n';
}

void write_json_row(std::ostream& out, const DecisionRow& row, const std::string& config_hash) {
  const Decision& d = row.decision;
  const SkillCommand& c = row.command;
  const char* team = world::team_name(row.team);
  const char* kind = skills::target_kind_name(d.target.kind);
  std::optional<double> kick = c.kick_speed;
  out << "{\"frame\":" << row.frame_index << ",\"t\":" << num(row.t_rel)
      << ",\"team\":" << quoted(team) << ",\"robot\":" << row.robot
      << ",\"claim\":" << quoted(skills::carrier_claim_name(row.claim))
      << ",\"target\":{\"kind\":" << quoted(kind) << ",\"x\":" << num(d.target.point.x())
      << ",\"y\":" << num(d.target.point.y())
      << ",\"receiver\":" << opt(d.target.receiver, DecisionFormat::kJson)
      << "},\"E\":" << num(d.evaluation.e) << ",\"f_angle\":" << num(d.evaluation.f_angle)
      << ",\"f_intercept\":" << num(d.evaluation.f_intercept)
      << ",\"f_distance\":" << num(d.evaluation.f_distance)
      << ",\"open_angle\":" << num(d.evaluation.open_angle)
      << ",\"intercept_margin\":" << opt(d.evaluation.intercept_margin, DecisionFormat::kJson)
      << ",\"A\":" << (d.alignment.aligned ? "true" : "false")
      << ",\"cos\":" << num(d.alignment.cosine)
      << ",\"heading_estimated\":" << (d.alignment.heading_estimated ? "true" : "false")
      << ",\"P\":" << (d.threat.threat ? "true" : "false") << ",\"d_rho\":" << num(d.threat.d_rho)
      << ",\"d_T\":" << opt(d.threat.d_t, DecisionFormat::kJson)
      << ",\"opponent\":" << opt(d.threat.opponent, DecisionFormat::kJson)
      << ",\"skill\":" << quoted(skill_name(d.skill))
      << ",\"reason\":" << quoted(sda_branch_reason(d.branch))
      << ",\"command\":{\"x\":" << num(c.target_location.x())
      << ",\"y\":" << num(c.target_location.y()) << ",\"angle\":" << num(c.target_angle)
      << ",\"dribbler\":" << (c.dribbler ? "true" : "false")
      << ",\"kick_speed\":" << opt(kick, DecisionFormat::kJson, 3)
      << ",\"omega\":" << opt(c.angular_velocity, DecisionFormat::kJson, 3) << ",\"path\":[";
  for (std::size_t i = 0; i < c.path.size(); ++i) {
    out << (i ? "," : "") << '[' << num(c.path[i].x()) << ',' << num(c.path[i].y()) << ']';
  }
  out << "]},\"config_hash\":" << quoted(config_hash) << "}\n";
}

void write_text_row(std::ostream& out, const DecisionRow& row) {
  const Decision& d = row.decision;
  const SkillCommand& c = row.command;
  const char* team = world::team_name(row.team);
  const char* kind = skills::target_kind_name(d.target.kind);
  std::optional<double> kick = c.kick_speed;
  auto z = [](double v) { return std::abs(v) < 5e-4 ? 0.0 : v; };  // no "-0.000"
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "%7llu %9.3f %-6s %3u %-10s %-5s %7.3f %7.3f %6.3f %d %d %6.3f %6s %-5s %-10s %7.3f "
      "%7.3f %6.3f %4s %5s %4zu",
      static_cast<unsigned long long>(row.frame_index), row.t_rel, team, row.robot,
      skills::carrier_claim_name(row.claim), kind, z(d.target.point.x()), z(d.target.point.y()),
      d.evaluation.e, d.alignment.aligned ? 1 : 0, d.threat.threat ? 1 : 0, d.threat.d_rho,
      opt(d.threat.d_t, DecisionFormat::kText, 3).c_str(), skill_name(d.skill),
      sda_branch_reason(d.branch), z(c.target_location.x()), z(c.target_location.y()),
      z(c.target_angle), c.dribbler ? "on" : "off", opt(kick, DecisionFormat::kText, 2).c_str(),
      c.path.size());
  out << buf << (d.alignment.heading_estimated ? " heading-estimated\n" : "\n");
}

}  // namespace

void write_decision_header(std::ostream& out, DecisionFormat format,
                           const std::string& config_hash) {
  switch (format) {
    case DecisionFormat::kCsv:
      out << "frame,t,team,robot,claim,target,target_x,target_y,receiver,E,f_angle,f_intercept,"
             "f_distance,A,cos,P,d_rho,d_T,opponent,skill,reason,cmd_x,cmd_y,cmd_angle,"
             "dribbler,kick_speed,path_points,cmd_omega,config_hash,heading_estimated\n";
      break;
    case DecisionFormat::kText:
      out << "# config " << config_hash << "\n"
          << "# frame       t team    id claim      target       pt_x    pt_y      E A P  d_rho    "
             "d_T "
             "skill reason      cmd_x   cmd_y  angle drib  kick path\n";
      break;
    case DecisionFormat::kJson: break;
  }
}

void write_decision(std::ostream& out, DecisionFormat format, const DecisionRow& row,
                    const std::string& config_hash) {
  switch (format) {
    case DecisionFormat::kCsv: return write_csv_row(out, row, config_hash);
    case DecisionFormat::kJson: return write_json_row(out, row, config_hash);
    case DecisionFormat::kText: return write_text_row(out, row);
  }
}

}  // namespace skillscope::analyzers
