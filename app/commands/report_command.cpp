// `skillscope report LOG|DIR... [--db DB] [--config F] [--variant B] -o report.html`: a
// self-contained HTML match report; for several logs a tournament page and a page per match
// (docs/report.md).
#include <filesystem>
#include <fstream>
#include <iostream>

#include "analyzers/compare/compare_report.h"
#include "analyzers/compare/target_groups.h"
#include "analyzers/html_report/html_page.h"
#include "analyzers/store/run_writer.h"
#include "app/commands/commands.h"
#include "app/commands/log_inputs.h"
#include "core/config/project_config.h"

namespace skillscope::app {
namespace {

constexpr const char* kPrefix = "skillscope report: ";

struct Args {
  std::vector<std::string> inputs;
  std::string db, config, variant, out;
};

bool write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  f.close();
  if (!f) std::cerr << kPrefix << path.string() << ": cannot write\n";
  return static_cast<bool>(f);
}

// A config as the comparison names it: its file name, or "default".
std::string config_name(const std::string& path) {
  if (path.empty() || path == "default") return "default";
  return std::filesystem::path(path).filename().string();
}

// The compare summary, estimate and verdict of the baseline against `variant` on one log.
std::vector<analyzers::report::Table> comparison(
    const std::string& log, const project::ProjectConfig& base,
    const project::ProjectConfig& variant, const std::string& base_name,
    const std::string& variant_name, const analyzers::LogAnalysisOptions& opt, bool& failed) {
  analyzers::CompareOptions co;
  co.variants = {base.skills, variant.skills};
  co.analyzers = base.analyzers;
  co.world = opt.world;
  co.target_groups = analyzers::planner_target_groups({base.proto, variant.proto});
  auto r = analyzers::compare_log(log, co);
  if (!r) {
    std::cerr << kPrefix << "--variant: " << r.error().to_string() << "\n";
    failed = true;
    return {};
  }
  std::vector<analyzers::LogComparison> logs;
  logs.push_back(std::move(r.value()));
  const auto report = analyzers::make_report({{base_name, base.hash}, {variant_name, variant.hash}},
                                             std::move(logs));
  std::vector<analyzers::report::Table> out;
  for (auto& t : analyzers::report_tables(report, {}))
    if (t.name == "summary" || t.name == "estimate") out.push_back(std::move(t));
  out.push_back(analyzers::verdict_table(report));
  return out;
}

int run(const Args& a) {
  auto cfg = project::load_project_config(a.config);
  if (!cfg) {
    std::cerr << kPrefix << cfg.error().to_string() << "\n";
    return exit_code_for(cfg.error());
  }
  std::optional<project::ProjectConfig> variant;
  if (!a.variant.empty()) {
    auto v = project::load_project_config(a.variant == "default" ? std::string() : a.variant);
    if (!v) {
      std::cerr << kPrefix << "--variant " << a.variant << ": " << v.error().to_string() << "\n";
      return exit_code_for(v.error());
    }
    variant = std::move(v.value());
  }
  std::vector<std::string> missing;
  const auto logs = expand_log_inputs(a.inputs, missing);
  bool failed = !missing.empty();
  for (const auto& m : missing) std::cerr << kPrefix << m << ": no such file or folder\n";
  if (logs.empty()) {
    std::cerr << kPrefix << "no logs to report\n";
    return kExitFailed;
  }
  std::optional<analyzers::store::Database> db;
  if (!a.db.empty()) {
    auto d = analyzers::store::Database::open(a.db);
    if (!d) {
      std::cerr << kPrefix << d.error().to_string() << "\n";
      return kExitFailed;
    }
    db = std::move(d.value());
  }
  analyzers::LogAnalysisOptions opt;
  opt.config = cfg->analyzers;
  opt.skills = cfg->skills;
  opt.world.fusion = cfg->fusion;
  std::vector<analyzers::html::MatchReport> reports;
  std::vector<std::string> report_logs;
  for (const auto& log : logs) {
    auto o = opt;
    o.world.on_problem = [&failed](const Error& e) {
      if (e.severity == Severity::kError) failed = true;
      std::cerr << kPrefix << e.to_string() << "\n";
    };
    auto m = analyzers::html::analyse_match(log, o, cfg->hash, SKILLSCOPE_VERSION);
    if (!m) {
      std::cerr << kPrefix << m.error().to_string() << "\n";
      failed = true;
      continue;
    }
    if (!m->analysis.complete) failed = true;
    if (db) {
      const auto& la = m->analysis;
      if (auto id = analyzers::store::write_run(*db, la.log, {cfg->hash, SKILLSCOPE_VERSION},
                                                la.result, la.threats);
          !id) {
        std::cerr << kPrefix << log << ": not stored: " << id.error().to_string() << "\n";
        failed = true;
      }
    }
    if (variant) {
      // File names, unless they are the same (then the paths as given).
      const bool same = config_name(a.config) == config_name(a.variant);
      m->report.comparison = comparison(
          log, *cfg, *variant, same && !a.config.empty() ? a.config : config_name(a.config),
          same ? a.variant : config_name(a.variant), o, failed);
    }
    reports.push_back(std::move(m->report));
    report_logs.push_back(log);
  }
  if (reports.empty()) return kExitFailed;
  const std::filesystem::path out(a.out);
  if (reports.size() == 1) {
    if (!write_file(out, analyzers::html::match_page(reports[0], {report_logs[0], {}})))
      return kExitFailed;
    std::cout << out.string() << "\n";
    return failed ? kExitFailed : kExitOk;
  }
  // A tournament: the page named by -o, and beside it a page per match.
  std::vector<std::string> hrefs;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    std::string stem = std::filesystem::path(report_logs[i]).filename().string();
    for (const char* ext : {".gz", ".log"})
      if (stem.size() > std::string(ext).size() && stem.ends_with(ext))
        stem.resize(stem.size() - std::string(ext).size());
    const std::string name =
        out.stem().string() + "-" + std::to_string(i + 1) + "-" + stem + ".html";
    if (!write_file(
            out.parent_path() / name,
            analyzers::html::match_page(reports[i], {report_logs[i], out.filename().string()})))
      return kExitFailed;
    hrefs.push_back(name);
  }
  if (!write_file(out, analyzers::html::tournament_page(reports, hrefs))) return kExitFailed;
  std::cout << out.string() << " (" << reports.size() << " match pages beside it)\n";
  return failed ? kExitFailed : kExitOk;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "report", "Write a self-contained HTML match report (a tournament page for several logs)");
  auto a = std::make_shared<Args>();
  cmd->add_option("LOGS", a->inputs, "Log files, or folders of *.log, *.log.gz and *.gz files")
      ->required();
  cmd->add_option("--db", a->db, "Also store each analysis as a run in this database");
  cmd->add_option("--config", a->config,
                  "Configuration in protobuf text format (default: built-in defaults)");
  cmd->add_option("--variant", a->variant,
                  "A config file (or 'default') compared with --config's on each log");
  cmd->add_option("-o,--output", a->out, "The HTML file to write")->required();
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace skillscope::app
