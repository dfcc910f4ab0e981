// `skillscope analyze LOG|DIR... --db DB [--config F] [--jobs N] [--frames]`: every
// analyzer over each log, stored in SQLite, one transaction per log.
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>
#include <variant>

#include "analyzers/log_analysis.h"
#include "analyzers/store/run_writer.h"
#include "app/commands/commands.h"
#include "app/commands/log_inputs.h"
#include "core/config/project_config.h"
#include "core/world/world_options.h"

namespace skillscope::app {
namespace {

struct Args {
  std::vector<std::string> inputs;
  std::string db, config, world = "fused";
  unsigned jobs = 1;
  bool frames = false, quiet = false;
};

// What every log of the run is analysed with, or the exit code of a bad configuration.
struct Setup {
  analyzers::LogAnalysisOptions base;
  analyzers::store::RunRecord run_record;
};

std::variant<Setup, int> load_setup(const Args& a) {
  auto cfg = project::load_project_config(a.config);
  if (!cfg) {
    std::cerr << "skillscope analyze: " << cfg.error().to_string() << "\n";
    return exit_code_for(cfg.error());
  }
  Setup setup{{}, {cfg->hash, SKILLSCOPE_VERSION}};
  setup.base.config = cfg->analyzers;
  setup.base.skills = cfg->skills;
  setup.base.world.fusion = cfg->fusion;
  setup.base.frame_decisions = a.frames;
  if (auto s = world::parse_world_source(a.world, setup.base.world); !s) {
    std::cerr << "skillscope analyze: --world: " << s.error().message << "\n";
    return exit_code_for(s.error());
  }
  return setup;
}

// Analyses logs on `jobs` worker threads; take(i) waits for log i's result. Results are
// taken in input order, so what is stored does not depend on the number of jobs.
class ParallelAnalysis {
 public:
  // `erase` clears the progress line before a report ("" when there is none).
  ParallelAnalysis(const std::vector<std::string>& logs, const analyzers::LogAnalysisOptions& base,
                   unsigned jobs, const char* erase)
      : logs_(logs),
        base_(base),
        erase_(erase),
        window_(2 * static_cast<std::size_t>(jobs)),
        results_(logs.size()),
        damaged_(logs.size(), 0) {
    for (unsigned j = 0; j < jobs; ++j) pool_.emplace_back([this] { work(); });
  }
  ~ParallelAnalysis() {
    for (auto& t : pool_) t.join();
  }

  Result<analyzers::LogAnalysis> take(std::size_t i) {
    std::unique_lock lock(mu_);
    cv_.wait(lock, [&] { return results_[i].has_value(); });
    auto r = std::move(*results_[i]);
    results_[i].reset();
    taken_ = i + 1;
    cv_.notify_all();
    return r;
  }
  // True once an error (not a warning) was reported for log i, e.g. undecodable payloads.
  bool damaged(std::size_t i) {
    std::lock_guard lock(mu_);
    return damaged_[i] != 0;
  }
  // Writes to standard error between the workers' problem reports.
  template <typename Fn>
  void with_stderr(Fn fn) {
    std::lock_guard lock(mu_);
    fn();
  }

 private:
  void work() {
    for (;;) {
      std::size_t i;
      {
        std::unique_lock lock(mu_);
        if (next_ >= logs_.size()) return;
        i = next_++;
        // At most window_ logs between the one stored next and the newest started: what
        // is held (results waiting to be stored, analyses under way) grows with the jobs,
        // not with the logs, however slow one log is.
        cv_.wait(lock, [&] { return i < taken_ + window_; });
      }
      auto opt = base_;
      opt.world.on_problem = [this, i](const Error& e) {
        std::lock_guard lock(mu_);
        std::cerr << erase_ << "skillscope analyze: " << e.to_string() << "\n";
        if (e.severity == Severity::kError) damaged_[i] = 1;
      };
      auto r = analyzers::analyze_log(logs_[i], std::move(opt));
      std::lock_guard lock(mu_);
      results_[i] = std::move(r);
      cv_.notify_all();
    }
  }

  const std::vector<std::string>& logs_;
  const analyzers::LogAnalysisOptions& base_;
  const char* erase_;
  std::size_t window_;
  std::vector<std::optional<Result<analyzers::LogAnalysis>>> results_;
  std::vector<char> damaged_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::size_t next_ = 0;
  std::size_t taken_ = 0;  // results taken so far (take() goes in order)
  std::vector<std::thread> pool_;
};

// Stores one log's analysis as a run and prints its summary line; false on a failure. A
// log that ended in a fault or had undecodable payloads (`damaged`) is stored, and fails.
bool store_analysis(analyzers::store::Database& db, const std::string& log,
                    Result<analyzers::LogAnalysis> r, bool damaged,
                    const analyzers::store::RunRecord& run_record, bool tty) {
  const char* erase = tty ? "\r\33[K" : "";
  if (!r) {
    std::cerr << erase << "skillscope analyze: " << r.error().to_string() << "\n";
    return false;
  }
  auto& la = r.value();
  auto id =
      analyzers::store::write_run(db, la.log, run_record, la.result, la.threats, la.decisions);
  if (!id) {
    // Name the log whose run could not be stored (a full disk, a locked database).
    std::cerr << erase << "skillscope analyze: " << log
              << ": not stored: " << id.error().to_string() << "\n";
    return false;
  }
  if (tty) std::cerr << "\r\33[K";
  std::cout << log << ": " << la.result.kicks.size() << " kicks, " << la.result.passes.size()
            << " passes, " << la.result.episodes.size() << " episodes, " << la.threats.size()
            << " threats (run " << id.value() << ", config " << run_record.config_hash << ")\n";
  return la.complete && !damaged;
}

int run(const Args& a) {
  auto setup = load_setup(a);
  if (const int* rc = std::get_if<int>(&setup)) return *rc;
  const Setup& s = std::get<Setup>(setup);

  std::vector<std::string> missing;
  const auto logs = expand_log_inputs(a.inputs, missing);
  int rc = kExitOk;
  for (const auto& m : missing) {
    std::cerr << "skillscope analyze: " << m << ": no such file or folder\n";
    rc = kExitFailed;
  }
  if (logs.empty()) {
    std::cerr << "skillscope analyze: no logs to analyse\n";
    return kExitFailed;
  }
  auto db = analyzers::store::Database::open(a.db);
  if (!db) {
    std::cerr << "skillscope analyze: " << db.error().to_string() << "\n";
    return kExitFailed;
  }
  const unsigned jobs =
      std::max(1u, std::min<unsigned>(a.jobs, static_cast<unsigned>(logs.size())));
  // The progress line (and the codes that erase it) only on a terminal, and not with -q.
  const bool tty = !a.quiet && ::isatty(STDERR_FILENO);
  ParallelAnalysis analysis(logs, s.base, jobs, tty ? "\r\33[K" : "");
  for (std::size_t i = 0; i < logs.size(); ++i) {
    if (tty) {
      analysis.with_stderr([&] {
        std::cerr << "\r\33[K[" << i << "/" << logs.size() << "] " << logs[i] << std::flush;
      });
    }
    auto r = analysis.take(i);
    if (!store_analysis(*db, logs[i], std::move(r), analysis.damaged(i), s.run_record, tty))
      rc = kExitFailed;
  }
  return rc;
}

}  // namespace

void add_analyze_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("analyze",
                                 "Analyse logs (files or folders of logs) into an SQLite database");
  auto a = std::make_shared<Args>();
  cmd->add_option("LOGS", a->inputs,
                  "Log files, or folders whose *.log, *.log.gz and *.gz files are analysed")
      ->required();
  cmd->add_option("--db", a->db, "SQLite database to write (created if missing)")->required();
  cmd->add_option("--config", a->config,
                  "Configuration in protobuf text format (default: built-in defaults)");
  cmd->add_option("--jobs,-j", a->jobs, "Logs analysed in parallel")->check(CLI::Range(1u, 64u));
  cmd->add_flag("--frames", a->frames, "Also store the SDA decision of every carrier frame");
  cmd->add_option("--world", a->world, "fused (our fusion of raw vision) or tracked[:SOURCE]");
  cmd->add_flag("--quiet,-q", a->quiet, "No progress display");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace skillscope::app
