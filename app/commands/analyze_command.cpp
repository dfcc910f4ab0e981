// `skillscope analyze LOG|DIR... --db DB [--config F] [--jobs N] [--frames]`: every
// analyzer over each log, stored in SQLite, one transaction per log.
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include "analyzers/config_from_proto.h"
#include "analyzers/log_analysis.h"
#include "analyzers/store/run_writer.h"
#include "app/commands/checked_config.h"
#include "app/commands/commands.h"
#include "core/skills/config_io.h"
#include "core/world/world_options.h"

namespace skillscope::app {
namespace {

bool looks_like_log_name(const std::filesystem::path& p) {
  const std::string n = p.filename().string();
  auto ends = [&](const std::string& s) { return n.size() >= s.size() && n.compare(n.size() - s.size(), s.size(), s) == 0; };
  return ends(".log") || ends(".log.gz") || ends(".gz");
}

// Files named on the command line, and the logs in named folders, sorted and unique.
std::vector<std::string> expand_inputs(const std::vector<std::string>& inputs, std::vector<std::string>& missing) {
  std::vector<std::string> out;
  for (const auto& in : inputs) {
    std::error_code ec;
    if (std::filesystem::is_directory(in, ec)) {
      for (const auto& e : std::filesystem::directory_iterator(in, ec))
        if (e.is_regular_file() && looks_like_log_name(e.path())) out.push_back(e.path().string());
    } else if (std::filesystem::exists(in, ec)) {
      out.push_back(in);
    } else {
      missing.push_back(in);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

struct Args {
  std::vector<std::string> inputs;
  std::string db, config, world = "fused";
  unsigned jobs = 1;
  bool frames = false, quiet = false;
};

int run(const Args& a) {
  auto loaded = load_checked_config(a.config);
  if (!loaded) {
    std::cerr << "skillscope analyze: " << loaded.error().to_string() << "\n";
    return exit_code_for(loaded.error());
  }
  const config::Config cfg = std::move(loaded.value());
  const config::Config full = skills::with_defaults(cfg);
  analyzers::LogAnalysisOptions base;
  base.config = analyzers::analyzer_config_from(full.analyzers());
  base.skills = skills::SkillsConfig::from_proto(full.skills());
  base.frame_decisions = a.frames;
  if (auto s = world::parse_world_source(a.world, base.world); !s) {
    std::cerr << "skillscope analyze: --world: " << s.error().message << "\n";
    return exit_code_for(s.error());
  }
  const analyzers::store::RunRecord run_record{skills::config_hash_hex(cfg), SKILLSCOPE_VERSION};

  std::vector<std::string> missing;
  const auto logs = expand_inputs(a.inputs, missing);
  int rc = kExitOk;
  for (const auto& m : missing) {
    std::cerr << "skillscope analyze: " << m << ": no such file or folder\n";
    rc = kExitFailed;
  }
  if (logs.empty()) {
    std::cerr << "skillscope analyze: no logs to analyse\n";
    return kExitFailed;
  }
  // The progress line (and the codes that erase it) only on a terminal, and not with -q.
  const bool tty = !a.quiet && ::isatty(STDERR_FILENO);
  const char* erase = tty ? "\r\33[K" : "";
  auto db = analyzers::store::Database::open(a.db);
  if (!db) {
    std::cerr << "skillscope analyze: " << db.error().to_string() << "\n";
    return kExitFailed;
  }

  // Workers analyse logs in parallel; results are stored in input order, so the
  // database is the same for any --jobs.
  std::vector<std::optional<Result<analyzers::LogAnalysis>>> results(logs.size());
  std::vector<char> damaged(logs.size(), 0);  // an error (not a warning) was reported
  std::mutex mu;
  std::condition_variable cv;
  std::size_t next = 0;
  auto worker = [&] {
    for (;;) {
      std::size_t i;
      {
        std::lock_guard lock(mu);
        if (next >= logs.size()) return;
        i = next++;
      }
      auto opt = base;
      opt.world.on_problem = [&](const Error& e) {
        std::lock_guard lock(mu);
        std::cerr << erase << "skillscope analyze: " << e.to_string() << "\n";
        if (e.severity == Severity::kError) damaged[i] = true;
      };
      auto r = analyzers::analyze_log(logs[i], std::move(opt));
      std::lock_guard lock(mu);
      results[i] = std::move(r);
      cv.notify_all();
    }
  };
  const unsigned jobs = std::max(1u, std::min<unsigned>(a.jobs, static_cast<unsigned>(logs.size())));
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (std::size_t i = 0; i < logs.size(); ++i) {
    if (tty) {
      std::lock_guard lock(mu);
      std::cerr << "\r\33[K[" << i << "/" << logs.size() << "] " << logs[i] << std::flush;
    }
    std::unique_lock lock(mu);
    cv.wait(lock, [&] { return results[i].has_value(); });
    auto r = std::move(*results[i]);
    results[i].reset();
    lock.unlock();
    if (!r) {
      std::cerr << erase << "skillscope analyze: " << r.error().to_string() << "\n";
      rc = kExitFailed;
      continue;
    }
    auto& la = r.value();
    auto id = analyzers::store::write_run(*db, la.log, run_record, la.result, la.threats, la.decisions);
    if (!id) {
      // Name the log whose run could not be stored (a full disk, a locked database).
      std::cerr << erase << "skillscope analyze: " << logs[i] << ": not stored: " << id.error().to_string() << "\n";
      rc = kExitFailed;
      continue;
    }
    // A log that ended in a fault or had undecodable payloads is stored, and fails the run.
    if (!la.complete || damaged[i]) rc = kExitFailed;
    if (tty) std::cerr << "\r\33[K";
    std::cout << logs[i] << ": " << la.result.kicks.size() << " kicks, " << la.result.passes.size() << " passes, "
              << la.result.episodes.size() << " episodes, " << la.threats.size() << " threats (run "
              << id.value() << ", config " << run_record.config_hash << ")\n";
  }
  for (auto& t : pool) t.join();
  return rc;
}

}  // namespace

void add_analyze_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("analyze", "Analyse logs (files or folders of logs) into an SQLite database");
  auto a = std::make_shared<Args>();
  cmd->add_option("LOGS", a->inputs, "Log files, or folders whose *.log and *.log.gz files are analysed")->required();
  cmd->add_option("--db", a->db, "SQLite database to write (created if missing)")->required();
  cmd->add_option("--config", a->config, "Configuration in protobuf text format (default: built-in defaults)");
  cmd->add_option("--jobs,-j", a->jobs, "Logs analysed in parallel")->check(CLI::Range(1u, 64u));
  cmd->add_flag("--frames", a->frames, "Also store the SDA decision of every carrier frame");
  cmd->add_option("--world", a->world, "fused (our fusion of raw vision) or tracked[:SOURCE]");
  cmd->add_flag("--quiet,-q", a->quiet, "No progress display");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace skillscope::app
