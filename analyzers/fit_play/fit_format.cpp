#include "analyzers/fit_play/fit_format.h"

#include <google/protobuf/text_format.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/common/declared_ranges.h"
#include "skillscope_config.pb.h"

namespace skillscope::analyzers::fit_play {
namespace {

namespace pb = google::protobuf;

// Values as written: mm, ms and thousandths are below what a log resolves.
double rounded(double v) { return std::round(v * 1000.0) / 1000.0; }

std::string team_field(world::TeamColor t) { return std::string(world::team_name(t)) + "_play"; }

// Sets `field` of the TeamPlayConfig by name; false when it has no such field.
bool set_field(config::TeamPlayConfig& m, const ParamFit& p) {
  const pb::FieldDescriptor* f = m.GetDescriptor()->FindFieldByName(p.field);
  if (!f || !p.value || !p.written) return false;
  const pb::Reflection* r = m.GetReflection();
  if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_BOOL) {
    r->SetBool(&m, f, *p.value > 0.5);
  } else if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_DOUBLE) {
    r->SetDouble(&m, f, rounded(*p.value));
  } else {
    return false;
  }
  return true;
}

std::string number(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string shown(const ParamFit& p, double v) {
  if (p.unit == "bool") return v > 0.5 ? "true" : "false";
  return number(v, p.unit.empty() ? 2 : (p.unit == "m" ? 3 : 2));
}

}  // namespace

Result<std::string> to_pbtxt(const std::vector<TeamFit>& fits, const std::string& source) {
  config::Config cfg;
  auto* match = cfg.mutable_sim()->mutable_match();
  for (const auto& fit : fits) {
    config::TeamPlayConfig play;
    bool any = false;
    for (const auto& p : fit.params) any = set_field(play, p) || any;
    if (Status st = check_declared_ranges(play, "sim.match." + team_field(fit.team) + ".", source);
        !st)
      return Error{source, std::nullopt,
                   "the fitted play is out of range, not written: " + st.error().message};
    // A team with nothing fitted is left out: an empty play would replace another file's.
    if (!any) continue;
    *(fit.team == world::TeamColor::kYellow ? match->mutable_yellow_play()
                                            : match->mutable_blue_play()) = play;
  }
  std::string text;
  pb::TextFormat::Printer printer;
  if (!printer.PrintToString(cfg, &text))
    return Error{source, std::nullopt, "cannot print the fitted play"};
  return "# skillscope fit-play: the play fitted to " + source + "\n" + text;
}

std::string to_table(const std::vector<TeamFit>& fits, const std::vector<std::string>& logs) {
  std::ostringstream o;
  o << "How each team defends, fitted to " << logs.size() << (logs.size() == 1 ? " log" : " logs")
    << " (value, 95% bootstrap interval, samples):\n";
  for (const auto& fit : fits) {
    o << "\n"
      << world::team_name(fit.team) << ": " << fit.spells
      << " spells of the opponents' possession (of " << fit.opponent_episodes
      << " episodes in running play)\n";
    if (fit.problem) {
      o << "  nothing fitted: " << *fit.problem << "\n";
      continue;
    }
    for (const auto& p : fit.params) {
      char head[64];
      if (p.value) {
        const std::string v =
            shown(p, *p.value) + (p.unit.empty() || p.unit == "bool" ? "" : " " + p.unit);
        const std::string ci = p.unit == "bool"
                                   ? "[" + number(p.lo, 2) + ", " + number(p.hi, 2) + "]"
                                   : "[" + shown(p, p.lo) + ", " + shown(p, p.hi) + "]";
        std::snprintf(head, sizeof head, "  %-19s %-11s %-16s n=%-5d ", p.field.c_str(), v.c_str(),
                      ci.c_str(), p.samples);
      } else {
        std::snprintf(head, sizeof head, "  %-19s %-11s %-16s %-7s ", p.field.c_str(), "-", "", "");
      }
      o << head << (p.value ? (p.written ? "" : "(not in the part) ") : "not estimated: ") << p.note
        << "\n";
    }
  }
  return o.str();
}

std::string to_json(const std::vector<TeamFit>& fits, const std::vector<std::string>& logs) {
  nlohmann::ordered_json j;
  j["format"] = "skillscope-fit-play/1";
  j["logs"] = logs;
  j["teams"] = nlohmann::ordered_json::array();
  for (const auto& fit : fits) {
    nlohmann::ordered_json t;
    t["team"] = world::team_name(fit.team);
    t["spells"] = fit.spells;
    t["opponent_episodes"] = fit.opponent_episodes;
    if (fit.problem) t["problem"] = *fit.problem;
    t["params"] = nlohmann::ordered_json::array();
    for (const auto& p : fit.params) {
      nlohmann::ordered_json q;
      q["field"] = p.field;
      q["unit"] = p.unit;
      if (p.value) {
        if (p.unit == "bool") {
          q["value"] = *p.value > 0.5;
        } else {
          q["value"] = rounded(*p.value);
        }
        q["se"] = rounded(p.se);
        q["ci95"] = {rounded(p.lo), rounded(p.hi)};
      } else {
        q["value"] = nullptr;
      }
      q["written"] = p.value.has_value() && p.written;
      q["samples"] = p.samples;
      q["note"] = p.note;
      t["params"].push_back(q);
    }
    j["teams"].push_back(t);
  }
  return j.dump(1) + "\n";
}

}  // namespace skillscope::analyzers::fit_play
