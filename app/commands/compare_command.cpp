// `skillscope compare LOG|DIR... --variant A --variant B [...]`: skill variants decided on
// the same fused frames; decisions diff, divergent spans, the observational estimate
// (docs/compare.md).
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "analyzers/compare/compare_report.h"
#include "analyzers/compare/comparison_store.h"
#include "app/commands/commands.h"
#include "app/commands/log_inputs.h"
#include "app/commands/project_config.h"
#include "core/skills/config_io.h"

namespace skillscope::app {
namespace {

struct CompareArgs {
  std::vector<std::string> inputs, variants;
  std::string team = "both", db, format = "md", world = "fused";
  unsigned jobs = 1;
  std::size_t spans = 20;
  bool episodes = false;
};

constexpr const char* kPrefix = "skillscope compare: ";

// "default" names the built-in defaults; a file is named as given.
struct LoadedVariants {
  std::vector<analyzers::Variant> names;
  std::vector<ProjectConfig> configs;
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
    auto cfg = load_project_config(v == "default" ? std::string() : v);
    if (!cfg) {
      std::cerr << kPrefix << "--variant " << v << ": " << cfg.error().to_string() << "\n";
      return exit_code_for(cfg.error());
    }
    out.names.push_back({v, cfg->hash});
    out.configs.push_back(std::move(cfg.value()));
  }
  return 0;
}

// Variants whose skills parts are equal but for skills.sda (Algorithm 1 and eq. (1), (2),
// which the planner does not read) share the planner's targets: one group id each.
std::vector<std::size_t> target_groups(const std::vector<ProjectConfig>& configs) {
  std::vector<std::string> keys;
  std::vector<std::size_t> groups;
  for (const auto& c : configs) {
    config::SkillsConfig s = skills::with_defaults(c.proto).skills();
    s.clear_sda();
    std::string key;
    {
      google::protobuf::io::StringOutputStream os(&key);
      google::protobuf::io::CodedOutputStream cos(&os);
      cos.SetSerializationDeterministic(true);
      s.SerializeToCodedStream(&cos);
    }
    auto it = std::find(keys.begin(), keys.end(), key);
    groups.push_back(static_cast<std::size_t>(it - keys.begin()));
    if (it == keys.end()) keys.push_back(std::move(key));
  }
  return groups;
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
               const std::string& team) {
  auto db = analyzers::store::Database::open(path);
  if (!db) {
    std::cerr << kPrefix << db.error().to_string() << "\n";
    return false;
  }
  bool ok = true;
  for (const auto& l : report.logs) {
    if (Status s = analyzers::write_comparisons(*db, l, report.variants, team, SKILLSCOPE_VERSION);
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
  LoadedVariants variants;
  if (int rc = load_variants(a.variants, variants); rc != 0) return rc;
  const ProjectConfig& baseline = variants.configs.front();
  analyzers::CompareOptions opt;
  for (const auto& c : variants.configs) opt.variants.push_back(c.skills);
  opt.analyzers = baseline.analyzers;
  opt.world.fusion = baseline.fusion;
  if (auto s = world::parse_world_source(a.world, opt.world); !s) {
    std::cerr << kPrefix << "--world: " << s.error().message << "\n";
    return exit_code_for(s.error());
  }
  opt.team = team_of(a.team);
  opt.target_groups = target_groups(variants.configs);
  opt.jobs = a.jobs;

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
  if (!a.db.empty() && !store_all(a.db, report, a.team)) failed = true;
  analyzers::ReportOptions ro;
  ro.max_spans = a.spans;
  ro.episodes = a.episodes;
  std::cout << analyzers::report::format_tables(analyzers::report_tables(report, ro), *format);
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
  cmd->add_option("--world", a->world, "fused (our fusion of raw vision) or tracked[:SOURCE]");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace skillscope::app
