// `skillscope decisions LOG`: the SDA and the chosen skill replayed on every frame with a
// ball carrier (docs/skills.md, docs/cli.md).
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analyzers/match_analyzer.h"
#include "analyzers/report/decision_format.h"
#include "analyzers/skill_replay.h"
#include "app/commands/commands.h"
#include "core/config/project_config.h"
#include "app/commands/option_checks.h"
#include "core/skills/config_io.h"
#include "core/skills/decision_run.h"
#include "core/world/world_stream.h"

namespace skillscope::app {
namespace {

struct DecisionsArgs {
  std::string log, config, team = "both", target = "planner", world = "fused";
  std::optional<double> from, to;
  bool csv = false, json = false;
  unsigned jobs = 1;
};

// Problems in the log are reported and counted (errors apart: they fail the command);
// the stream goes on.
struct ProblemCount {
  int all = 0;
  int errors = 0;
};

Result<world::WorldOptions> world_options(const DecisionsArgs& a, const world::FusionConfig& fusion,
                                          ProblemCount& warnings) {
  world::WorldOptions o;
  o.fusion = fusion;
  o.on_problem = [&warnings](const Error& e) {
    ++warnings.all;
    if (e.severity == Severity::kError) ++warnings.errors;
    std::cerr << "skillscope decisions: " << e.to_string() << "\n";
  };
  if (Status st = world::parse_world_source(a.world, o); !st) return st.error();
  return o;
}

// Hindsight targets: every pass the analyzers find, aimed where the ball ended up (a
// completed pass: at its receiver).
Result<std::vector<skills::KickTarget>> hindsight_kicks(const DecisionsArgs& a,
                                                        const project::ProjectConfig& cfg,
                                                        ProblemCount& warnings) {
  auto o = world_options(a, cfg.fusion, warnings);
  if (!o) return o.error();
  auto stream = world::WorldStream::open(a.log, *o);
  if (!stream) return stream.error();
  analyzers::MatchAnalyzer analyzer{cfg.analyzers};
  stream->for_each([&](const world::WorldFrame& f) { analyzer.on_frame(f); });
  analyzer.finish();
  std::vector<skills::KickTarget> kicks;
  for (const auto& p : analyzer.result().passes) kicks.push_back(analyzers::kick_target(p));
  return kicks;
}

int run(const DecisionsArgs& a) {
  if (a.from && a.to && *a.to < *a.from) {
    std::cerr << "skillscope decisions: --to must not be before --from\n";
    return kExitUsage;
  }
  // A bad --world is a usage error whichever target provider runs first.
  if (world::WorldOptions probe; Status st = world::parse_world_source(a.world, probe)) {
  } else {
    std::cerr << "skillscope decisions: --world: " << st.error().message << "\n";
    return exit_code_for(st.error());
  }
  auto loaded = project::load_project_config(a.config);
  if (!loaded) {
    std::cerr << "skillscope decisions: " << loaded.error().to_string() << "\n";
    return exit_code_for(loaded.error());
  }
  const skills::SkillsConfig& cfg = loaded->skills;
  const std::string& hash = loaded->hash;
  ProblemCount warnings;
  std::unique_ptr<skills::TargetProvider> targets;
  if (a.target == "hindsight") {
    auto kicks = hindsight_kicks(a, *loaded, warnings);
    if (!kicks) {
      std::cerr << "skillscope decisions: " << kicks.error().to_string() << "\n";
      return kExitFailed;
    }
    targets = std::make_unique<skills::HindsightTargets>(std::move(*kicks),
                                                         Duration::seconds(cfg.hindsight_horizon));
  } else {
    targets = std::make_unique<skills::PlannerTargets>();
  }
  auto o = world_options(a, loaded->fusion, warnings);
  if (!o) {
    std::cerr << "skillscope decisions: " << o.error().to_string() << "\n";
    return kExitUsage;
  }
  if (a.to) o->to_s = *a.to;  // later frames cannot change earlier decisions
  auto stream = world::WorldStream::open(a.log, *o);
  if (!stream) {
    std::cerr << "skillscope decisions: " << stream.error().to_string() << "\n";
    return kExitFailed;
  }
  skills::DecisionRunOptions opt;
  if (a.team != "both")
    opt.team = a.team == "blue" ? world::TeamColor::kBlue : world::TeamColor::kYellow;
  opt.from_s = a.from;
  opt.to_s = a.to;
  opt.jobs = a.jobs;
  world::WorldStream& s = *stream;
  opt.origin = [&s](const world::WorldFrame& first) {
    return s.first_record_time().value_or(first.time);
  };
  skills::FrameSource source = [&s](world::WorldFrame& out) {
    auto f = s.next();
    if (!f) return false;
    out = std::move(*f);
    return true;
  };
  const auto format =
      a.json ? analyzers::DecisionFormat::kJson
             : (a.csv ? analyzers::DecisionFormat::kCsv : analyzers::DecisionFormat::kText);
  analyzers::write_decision_header(std::cout, format, hash);
  const auto stats = skills::run_decisions(
      source, *targets, cfg, opt,
      [&](const skills::DecisionRow& r) { analyzers::write_decision(std::cout, format, r, hash); });
  std::cerr << "skillscope decisions: " << stats.frames << " frames, " << stats.carrier_frames
            << " with a ball carrier, " << stats.rows << " decisions (config " << hash << ")\n";
  return s.complete() && warnings.errors == 0 ? kExitOk : kExitFailed;
}

}  // namespace

void add_decisions_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "decisions", "Replay the SDA and its skills on every frame with a ball carrier");
  auto a = std::make_shared<DecisionsArgs>();
  cmd->add_option("LOG", a->log, "Log file (plain or gzip)")->required();
  cmd->add_option("--config", a->config, "Config file (.pbtxt); defaults when omitted");
  cmd->add_option("--team", a->team, "Carriers of this team")
      ->check(CLI::IsMember({"blue", "yellow", "both"}));
  cmd->add_option("--target", a->target, "pt from the planner or the next kick in the log")
      ->check(CLI::IsMember({"planner", "hindsight"}));
  cmd->add_option("--from", a->from, "Start, s after the log's first record")
      ->check(non_negative_finite());
  cmd->add_option("--to", a->to, "End, s after the log's first record")
      ->check(non_negative_finite());
  auto* csv = cmd->add_flag("--csv", a->csv, "Print CSV");
  cmd->add_flag("--json", a->json, "Print JSON Lines")->excludes(csv);
  cmd->add_option("--jobs", a->jobs, "Worker threads (output is the same for any value)")
      ->check(CLI::Range(1u, 256u));
  cmd->add_option("--world", a->world, "Frame source: fused, tracked or tracked:SOURCE");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace skillscope::app
