// The variant view's engine: a second configuration (B) decides on the frames of an open
// ReplaySession (whose own config is A) on a worker thread, and its decisions are compared
// with the session's as `skillscope compare` compares them. When an analysis database holds
// the comparison `compare --db` stored for this log and pair of configs, its divergent
// spans are shown at once; B's decisions (its lane and the ghost overlays) are computed
// either way. Every accessor is safe from the GUI thread while the worker runs.
//
// Threads: the run shares the ownership of its session, so the session outlives the
// worker that reads it whoever lets go of it first. The worker waits on the session's
// condition variable for frames and for A's decisions; stop() and the destructor wake it.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analyzers/compare/divergence.h"
#include "analyzers/replay/lanes.h"
#include "analyzers/replay/replay_session.h"
#include "core/common/result.h"
#include "core/skills/skills_config.h"

namespace skillscope::replay {

struct VariantOptions {
  skills::SkillsConfig skills;  // config B's
  std::string name;             // as the user gave it (a file)
  std::string config_hash;      // B's, as load_project_config hashes it
  std::string baseline_hash;    // A's: the session's config
  std::string database;         // read the stored comparison from here; empty: none
  double merge_gap_s = 0.1;     // the analyzers' compare_span_merge_gap (A's config)
  unsigned jobs = 1;
  int worker_nice = 0;  // as ReplayOptions::worker_nice
};

struct VariantProgress {
  std::uint64_t frames = 0;     // frames B has decided on
  std::uint64_t decisions = 0;  // B's rows
  bool decided = false;         // B has been over every frame
  bool done = false;            // and the comparison with A is made
};

// What the view shows; immutable once published.
struct VariantResult {
  // "computing", "computed", or the database and the comparison's id it was read from.
  std::string source = "computing";
  bool stored = false;  // the spans come from the database
  bool final = false;   // nothing changes any more
  std::uint64_t carrier_frames = 0, agree_frames = 0;
  std::vector<analyzers::DivergentSpan> spans;  // sorted by start
  Lane a, b, divergence;
  double agreement() const;
};

class VariantRun {
 public:
  // Starts the worker over `session` (started or about to be); keeps it alive.
  VariantRun(std::shared_ptr<const ReplaySession> session, VariantOptions options);
  ~VariantRun();  // stops the worker and waits for it, then lets go of the session
  VariantRun(const VariantRun&) = delete;
  VariantRun& operator=(const VariantRun&) = delete;

  const VariantOptions& options() const;
  VariantProgress progress() const;
  // B's first decision on the frame (yellow's carrier before blue's), for the ghost.
  std::optional<skills::DecisionRow> decision(std::uint64_t frame_index) const;
  // The latest result; never null.
  std::shared_ptr<const VariantResult> result() const;
  // Problems met (a database that could not be read); the view still computes.
  std::vector<Error> problems() const;
  // Blocks until the comparison is made or the worker stopped (tests, --screenshot).
  void wait();
  // Asks the worker to stop soon (between two frames); what it made so far stays readable,
  // and progress().done stays false.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skillscope::replay
