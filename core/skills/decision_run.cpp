#include "core/skills/decision_run.h"

#include <map>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "core/skills/rng.h"
#include "core/skills/skills.h"

namespace skillscope::skills {
namespace {

// What one chunk carries from frame to frame: fresh at every chunk boundary.
class ChunkState {
 public:
  ChunkState(double t0, const TargetProvider& targets, const SkillsConfig& cfg, bool commands,
             std::optional<world::TeamColor> only)
      : t0_(t0), targets_(targets), cfg_(cfg), commands_(commands), only_(only), carriers_(cfg) {}

  // One frame of the chunk, in order; when `emit` (inside the window) its rows go to `out`.
  template <typename Out>
  void step(const world::WorldFrame& f, bool emit, std::uint64_t& carrier_frames, Out&& out) {
    for (const auto& carrier : carriers_.update(f)) {
      if (!carrier || (only_ && carrier->robot->team != *only_)) continue;
      const world::RobotState& rho = *carrier->robot;
      if (emit) ++carrier_frames;
      const auto target = targets_.target(f, rho, cfg_);
      if (!target) continue;
      const auto decision = decide(f, rho, *target, cfg_);
      if (!decision) continue;
      SkillCommand cmd;
      if (commands_) {
        Rng rng = Rng::for_robot(cfg_.seed, f.index, rho.team, rho.id);
        SkillState& state = states_[rho.robot_id()];
        cmd = run_skill(decision->skill, f, rho, decision->target.point, cfg_, state, rng);
      }
      if (!emit) continue;
      DecisionRow row;
      row.frame_index = f.index;
      row.time = f.time;
      row.t_rel = f.time.to_seconds() - t0_;
      row.team = rho.team;
      row.robot = rho.id;
      row.claim = carrier->claim;
      row.decision = *decision;
      row.command = std::move(cmd);
      out(std::move(row));
    }
  }

 private:
  double t0_;
  const TargetProvider& targets_;
  const SkillsConfig& cfg_;
  bool commands_;
  std::optional<world::TeamColor> only_;
  std::map<RobotId, SkillState> states_;
  CarrierTracker carriers_;  // it drops its own state at a chunk boundary too
};

struct Chunk {
  std::uint64_t id = 0;
  std::vector<world::WorldFrame> frames;  // every frame of the chunk up to the window's end
  std::vector<bool> emit;                 // inside the window
  std::vector<DecisionRow> rows;
  std::uint64_t carrier_frames = 0;
};

// A chunk wholly before the window is dropped unprocessed.
bool has_output(const Chunk& c) {
  for (bool e : c.emit) {
    if (e) return true;
  }
  return false;
}

void process(Chunk& chunk, double t0, const TargetProvider& targets, const SkillsConfig& cfg,
             bool commands, std::optional<world::TeamColor> only) {
  ChunkState state(t0, targets, cfg, commands, only);
  for (std::size_t i = 0; i < chunk.frames.size(); ++i) {
    state.step(chunk.frames[i], chunk.emit[i], chunk.carrier_frames,
               [&](DecisionRow&& r) { chunk.rows.push_back(std::move(r)); });
  }
  chunk.frames.clear();
  chunk.frames.shrink_to_fit();
}

// jobs == 1: every frame is run as it is read, with no copy into a chunk; only the frames
// of a chunk that come before the window are held, until the chunk reaches into it (then
// they run first, without rows) or ends (then they are dropped, as an unprocessed chunk).
// The rows, their order and the stats are those of the chunked path.
DecisionRunStats run_streaming(const FrameSource& source, const TargetProvider& targets,
                               const SkillsConfig& cfg, const DecisionRunOptions& options,
                               const std::function<void(const DecisionRow&)>& sink) {
  DecisionRunStats stats;
  std::optional<double> t0;
  std::optional<std::uint64_t> id;
  std::optional<ChunkState> state;        // set once the chunk has a frame inside the window
  std::vector<world::WorldFrame> before;  // the chunk's frames before the window, until then
  const auto emit_row = [&](DecisionRow&& r) {
    ++stats.rows;
    sink(r);
  };
  world::WorldFrame frame;
  while (source(frame)) {
    ++stats.frames;
    if (!t0) t0 = (options.origin ? options.origin(frame) : frame.time).to_seconds();
    const double t_rel = frame.time.to_seconds() - *t0;
    if (options.to_s && t_rel > *options.to_s)
      continue;  // keep reading: frames may be unordered in time
    const std::uint64_t chunk = frame.index / cfg.chunk_frames;
    const bool inside = !options.from_s || t_rel >= *options.from_s;
    if (id != chunk) {
      id = chunk;
      state.reset();
      before.clear();
    }
    if (!state) {
      if (!inside) {
        before.push_back(frame);
        continue;
      }
      state.emplace(*t0, targets, cfg, options.commands, options.team);
      for (const auto& f : before) state->step(f, false, stats.carrier_frames, emit_row);
      before.clear();
    }
    state->step(frame, inside, stats.carrier_frames, emit_row);
  }
  return stats;
}

}  // namespace

DecisionRunStats run_decisions(const FrameSource& source, const TargetProvider& targets,
                               const SkillsConfig& cfg, const DecisionRunOptions& options,
                               const std::function<void(const DecisionRow&)>& sink) {
  const unsigned jobs = std::max(1u, options.jobs);
  // One job, or a live feed (options.streaming): each frame is decided as it is read and
  // its rows handed over at once.
  if (jobs == 1 || options.streaming) return run_streaming(source, targets, cfg, options, sink);
  DecisionRunStats stats;
  std::optional<double> t0;
  std::vector<Chunk> batch;
  const auto only = options.team;
  auto flush = [&] {
    if (batch.size() == 1) {
      process(batch[0], *t0, targets, cfg, options.commands, only);
    } else {
      std::vector<std::thread> threads;
      threads.reserve(batch.size());
      for (Chunk& c : batch) {
        threads.emplace_back([&c, &t0, &targets, &cfg, &options, only] {
          process(c, *t0, targets, cfg, options.commands, only);
        });
      }
      for (auto& t : threads) t.join();
    }
    for (const Chunk& c : batch) {
      for (const DecisionRow& r : c.rows) sink(r);
      stats.rows += c.rows.size();
      stats.carrier_frames += c.carrier_frames;
    }
    batch.clear();
  };
  world::WorldFrame frame;
  while (source(frame)) {
    ++stats.frames;
    if (!t0) t0 = (options.origin ? options.origin(frame) : frame.time).to_seconds();
    const double t_rel = frame.time.to_seconds() - *t0;
    if (options.to_s && t_rel > *options.to_s)
      continue;  // keep reading: frames may be unordered in time
    const std::uint64_t id = frame.index / cfg.chunk_frames;
    // Frames before the window matter only when their chunk reaches into it.
    const bool inside = !options.from_s || t_rel >= *options.from_s;
    if (batch.empty() || batch.back().id != id) {
      if (!batch.empty() && !has_output(batch.back())) batch.pop_back();
      if (batch.size() == jobs) flush();
      batch.push_back(Chunk{id, {}, {}, {}, 0});
    }
    batch.back().frames.push_back(frame);
    batch.back().emit.push_back(inside);
  }
  if (!batch.empty() && !has_output(batch.back())) batch.pop_back();
  if (!batch.empty()) flush();
  return stats;
}

}  // namespace skillscope::skills
