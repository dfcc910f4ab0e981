// `skillscope compare LOG|DIR... --variant A --variant B [...]`: skill variants decided on
// the same fused frames; decisions diff, divergent spans, the observational estimate
// (docs/compare.md).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "analyzers/compare/compare_report.h"
#include "analyzers/compare/comparison_store.h"
#include "analyzers/compare/rollout_report.h"
#include "analyzers/compare/rollouts/span_rollouts.h"
#include "analyzers/compare/target_groups.h"
#include "app/commands/commands.h"
#include "app/commands/log_inputs.h"
#include "app/commands/option_checks.h"
#include "core/config/project_config.h"

namespace skillscope::app {
namespace {

struct CompareArgs {
  std::vector<std::string> inputs, variants;
  std::string team = "both", db, format = "md", world = "fused";
  unsigned jobs = 1;
  std::size_t spans = 20;
  bool episodes = false;
  std::string commands = "auto";  // on, off, auto (on with --rollouts)
  // Counterfactual rollouts (0: none).
  int rollouts = 0;
  double horizon = 15.0;
  std::string opponent = "play";
  std::string config, play;  // the simulator's and team plays' config, a team-play part
  std::size_t max_spans = 100;
  int pressers = 2;
  std::uint64_t rollout_seed = 1;
  std::vector<std::string> rollout_only;  // rollout options given without --rollouts
};

constexpr const char* kPrefix = "skillscope compare: ";

// "default" names the built-in defaults; a file is named as given.
struct LoadedVariants {
  std::vector<analyzers::Variant> names;
  std::vector<project::ProjectConfig> configs;
};

std::string identity(const std::string& v) {
  if (v == "default") return v;
  std::error_code ec;
  auto p = std::filesystem::weakly_canonical(v, ec);
  return ec ? v : p.string();
}

// The exit code of a usage or config error, or 0 with `out` filled.
int load_variants(const std::vector<std::string>& given, LoadedVariants& out) {
  if (given.size() < 2) {
    std::cerr << kPrefix
              << "give at least two --variant (the first is the baseline; 'default' names the "
                 "defaults)\n";
    return kExitUsage;
  }
  std::set<std::string> seen;
  for (const auto& v : given) {
    if (!seen.insert(identity(v)).second) {
      std::cerr << kPrefix << "--variant " << v << " is given twice\n";
      return kExitUsage;
    }
    auto cfg = project::load_project_config(v == "default" ? std::string() : v);
    if (!cfg) {
      std::cerr << kPrefix << "--variant " << v << ": " << cfg.error().to_string() << "\n";
      return exit_code_for(cfg.error());
    }
    out.names.push_back({v, cfg->hash});
    out.configs.push_back(std::move(cfg.value()));
  }
  return 0;
}

std::optional<world::TeamColor> team_of(const std::string& t) {
  if (t == "both") return std::nullopt;
  return t == "blue" ? world::TeamColor::kBlue : world::TeamColor::kYellow;
}

// Compares every log; a log that fails is reported and left out (`failed` set).
std::vector<analyzers::LogComparison> compare_logs(const std::vector<std::string>& logs,
                                                   const analyzers::CompareOptions& base,
                                                   bool& failed) {
  std::vector<analyzers::LogComparison> out;
  for (const auto& log : logs) {
    auto opt = base;
    bool damaged = false;
    opt.world.on_problem = [&damaged](const Error& e) {
      if (e.severity == Severity::kError) damaged = true;
      std::cerr << kPrefix << e.to_string() << "\n";
    };
    auto r = analyzers::compare_log(log, opt);
    if (!r) {
      std::cerr << kPrefix << r.error().to_string() << "\n";
      failed = true;
      continue;
    }
    if (!r->complete || damaged) failed = true;
    out.push_back(std::move(r.value()));
  }
  return out;
}

bool store_all(const std::string& path, const analyzers::ComparisonReport& report,
               const std::string& team, const analyzers::RolloutReport* rollouts) {
  auto db = analyzers::store::Database::open(path);
  if (!db) {
    std::cerr << kPrefix << db.error().to_string() << "\n";
    return false;
  }
  bool ok = true;
  for (std::size_t i = 0; i < report.logs.size(); ++i) {
    const auto& l = report.logs[i];
    if (Status s = analyzers::write_comparisons(*db, l, report.variants, team, SKILLSCOPE_VERSION,
                                                rollouts, i);
        !s) {
      std::cerr << kPrefix << l.log.path << ": not stored: " << s.error().to_string() << "\n";
      ok = false;
    }
  }
  return ok;
}

int run(const CompareArgs& a) {
  const auto format = analyzers::report::parse_format(a.format);
  if (!format) {
    std::cerr << kPrefix << "--format must be md, csv, latex or json\n";
    return kExitUsage;
  }
  if (a.rollouts == 0 && !a.rollout_only.empty()) {
    std::cerr << kPrefix << a.rollout_only.front() << " needs --rollouts K\n";
    return kExitUsage;
  }
  LoadedVariants variants;
  if (int rc = load_variants(a.variants, variants); rc != 0) return rc;
  const project::ProjectConfig& baseline = variants.configs.front();
  analyzers::CompareOptions opt;
  for (const auto& c : variants.configs) opt.variants.push_back(c.skills);
  opt.analyzers = baseline.analyzers;
  opt.world.fusion = baseline.fusion;
  if (auto s = world::parse_world_source(a.world, opt.world); !s) {
    std::cerr << kPrefix << "--world: " << s.error().message << "\n";
    return exit_code_for(s.error());
  }
  opt.team = team_of(a.team);
  std::vector<config::Config> protos;
  for (const auto& c : variants.configs) protos.push_back(c.proto);
  opt.target_groups = analyzers::planner_target_groups(protos);
  opt.jobs = a.jobs;
  if (a.commands == "on" || (a.commands == "auto" && a.rollouts > 0))
    opt.commands = analyzers::CommandTolerance{};

  std::vector<std::string> missing;
  const auto logs = expand_log_inputs(a.inputs, missing);
  bool failed = !missing.empty();
  for (const auto& m : missing) std::cerr << kPrefix << m << ": no such file or folder\n";
  if (logs.empty()) {
    std::cerr << kPrefix << "no logs to compare\n";
    return kExitFailed;
  }
  auto report = analyzers::make_report(variants.names, compare_logs(logs, opt, failed));
  if (report.logs.empty()) return kExitFailed;
  std::optional<analyzers::RolloutReport> rollouts;
  if (a.rollouts > 0) {
    analyzers::SpanRolloutOptions ro;
    ro.rollouts = a.rollouts;
    ro.max_spans = a.max_spans;
    ro.seed = a.rollout_seed;
    ro.jobs = a.jobs;
    ro.team = opt.team;
    // The simulator's settings and the team plays: --config's, else the baseline file's;
    // then the plays a --play part sets (e.g. fitted to the logs by fit-play).
    sim::SimSettings settings = baseline.sim;
    if (!a.config.empty()) {
      auto c = project::load_project_config(a.config);
      if (!c) {
        std::cerr << kPrefix << "--config: " << c.error().to_string() << "\n";
        return exit_code_for(c.error());
      }
      settings = c->sim;
    }
    ro.params = sim::rollout_params_from(settings);
    if (!a.play.empty()) {
      auto part = project::load_sim_part(a.play);
      if (!part) {
        std::cerr << kPrefix << "--play: " << part.error().to_string() << "\n";
        return exit_code_for(part.error());
      }
      if (part->match().has_yellow_play())
        ro.params.yellow_play = sim::team_play_from(part->match().yellow_play());
      if (part->match().has_blue_play())
        ro.params.blue_play = sim::team_play_from(part->match().blue_play());
    }
    ro.params.horizon = a.horizon;
    ro.params.pressers = a.pressers;
    ro.params.opponent = a.opponent == "drive"   ? sim::RolloutOpponent::kDrive
                         : a.opponent == "clear" ? sim::RolloutOpponent::kClear
                         : a.opponent == "mix"   ? sim::RolloutOpponent::kMix
                                                 : sim::RolloutOpponent::kPlay;
    auto r = analyzers::run_span_rollouts(report, opt.variants, opt.world, ro);
    if (!r) {
      std::cerr << kPrefix << "rollouts: " << r.error().to_string() << "\n";
      failed = true;
    } else {
      rollouts = std::move(r.value());
    }
  }
  if (!a.db.empty() && !store_all(a.db, report, a.team, rollouts ? &*rollouts : nullptr))
    failed = true;
  analyzers::ReportOptions ro;
  ro.max_spans = a.spans;
  ro.episodes = a.episodes;
  auto tables = analyzers::report_tables(report, ro);
  if (rollouts) {
    for (auto& t : analyzers::rollout_tables(report, *rollouts)) tables.push_back(std::move(t));
  }
  std::cout << analyzers::report::format_tables(tables, *format);
  return failed ? kExitFailed : kExitOk;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto* cmd =
      app.add_subcommand("compare", "Compare skill variants (config files) on the same logs");
  auto a = std::make_shared<CompareArgs>();
  cmd->add_option("LOGS", a->inputs, "Log files, or folders of *.log, *.log.gz and *.gz files")
      ->required();
  cmd->add_option(
         "--variant", a->variants,
         "A config file (.pbtxt), or 'default'; give two or more, the first is the baseline")
      ->allow_extra_args(false);
  cmd->add_option("--team", a->team, "Carriers of this team")
      ->check(CLI::IsMember({"blue", "yellow", "both"}));
  cmd->add_option("--db", a->db, "Also store the comparison in this analysis database");
  cmd->add_option("--format", a->format, "md, csv, latex or json");
  cmd->add_option("--jobs,-j", a->jobs,
                  "Worker threads per variant (output is the same for any value)")
      ->check(CLI::Range(1u, 64u));
  cmd->add_option("--spans", a->spans,
                  "Divergent spans listed per log and variant (all are stored)");
  cmd->add_flag("--episodes", a->episodes, "List every episode with each variant's choice");
  cmd->add_option("--commands", a->commands,
                  "on: also divergent where the same skill's commands differ beyond the "
                  "tolerance (runs the skills); off: choices only; auto: on with --rollouts")
      ->check(CLI::IsMember({"on", "off", "auto"}));
  cmd->add_option("--world", a->world, "fused (our fusion of raw vision) or tracked[:SOURCE]");
  cmd->add_option("--rollouts", a->rollouts,
                  "Counterfactual rollouts per divergent span and variant (paired seeds)")
      ->check(CLI::Range(1, 100000));
  auto* horizon =
      cmd->add_option("--horizon", a->horizon,
                      "Seconds a rollout runs at most if its possession has not ended (15)")
          ->check(finite_range(0.05, 120.0));
  auto* opponent =
      cmd->add_option("--opponent", a->opponent,
                      "play: both teams on the match's team play (the default); drive, clear "
                      "or mix: the opponents nearest the ball press it as takers")
          ->check(CLI::IsMember({"play", "drive", "clear", "mix"}));
  auto* max_spans = cmd->add_option("--max-spans", a->max_spans,
                                    "Divergent possessions rolled out per variant pair: all "
                                    "when fewer, else a uniform random sample (100)")
                        ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  auto* pressers = cmd->add_option("--pressers", a->pressers,
                                   "drive, clear, mix: opponents nearest the ball that press (2)")
                       ->check(CLI::Range(0, 11));
  auto* seed =
      cmd->add_option("--rollout-seed", a->rollout_seed, "Seed of the rollouts and the sample (1)");
  auto* config = cmd->add_option("--config", a->config,
                                 "Config (.pbtxt) whose sim part the rollouts use, the team plays "
                                 "sim.match.yellow_play and blue_play with it (default: the "
                                 "baseline variant's)");
  auto* play = cmd->add_option("--play", a->play,
                               "A sim config part setting team plays (match { yellow_play { } "
                               "blue_play { } }), e.g. fitted to the logs by fit-play");
  cmd->callback([a, horizon, opponent, max_spans, pressers, seed, config, play, &exit_code] {
    for (auto* o : {horizon, opponent, max_spans, pressers, seed, config, play}) {
      if (o->count() > 0) a->rollout_only.push_back(o->get_name());
    }
    exit_code = run(*a);
  });
}

}  // namespace skillscope::app
