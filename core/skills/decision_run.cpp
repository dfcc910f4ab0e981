#include "core/skills/decision_run.h"

#include <map>
#include <thread>
#include <utility>
#include <vector>

#include "core/skills/rng.h"
#include "core/skills/skills.h"

namespace skillscope::skills {
namespace {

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

// The SDA and the skills over one chunk's frames in order, from fresh states.
class ChunkRunner {
 public:
  ChunkRunner(double t0, const TargetProvider& targets, const SkillsConfig& cfg, bool commands,
              std::optional<world::TeamColor> only)
      : t0_(t0), targets_(targets), cfg_(cfg), commands_(commands), only_(only), carriers_(cfg) {}

  // Frame `f` of the chunk; its rows appended to `rows` when `emit`.
  void step(const world::WorldFrame& f, bool emit, std::vector<DecisionRow>& rows,
            std::uint64_t& carrier_frames) {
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
      rows.push_back(std::move(row));
    }
  }

 private:
  double t0_;
  const TargetProvider& targets_;
  const SkillsConfig& cfg_;
  bool commands_;
  std::optional<world::TeamColor> only_;
  std::map<RobotId, SkillState> states_;  // fresh at every chunk boundary
  CarrierTracker carriers_;               // likewise (it drops its state there itself)
};

void process(Chunk& chunk, double t0, const TargetProvider& targets, const SkillsConfig& cfg,
             bool commands, std::optional<world::TeamColor> only) {
  ChunkRunner runner(t0, targets, cfg, commands, only);
  for (std::size_t i = 0; i < chunk.frames.size(); ++i)
    runner.step(chunk.frames[i], chunk.emit[i], chunk.rows, chunk.carrier_frames);
  chunk.frames.clear();
  chunk.frames.shrink_to_fit();
}

// One frame at a time, each frame's rows handed over as soon as it is read (a live feed):
// the same chunks from the same fresh states, so the same rows as the batched run.
DecisionRunStats run_streaming(const FrameSource& source, const TargetProvider& targets,
                               const SkillsConfig& cfg, const DecisionRunOptions& options,
                               const std::function<void(const DecisionRow&)>& sink) {
  DecisionRunStats stats;
  std::optional<double> t0;
  std::optional<ChunkRunner> runner;
  std::uint64_t chunk = 0;
  std::vector<DecisionRow> rows;
  world::WorldFrame frame;
  while (source(frame)) {
    ++stats.frames;
    if (!t0) t0 = (options.origin ? options.origin(frame) : frame.time).to_seconds();
    const double t_rel = frame.time.to_seconds() - *t0;
    if (options.to_s && t_rel > *options.to_s) continue;
    const std::uint64_t id = frame.index / cfg.chunk_frames;
    if (!runner || id != chunk) {
      runner.emplace(*t0, targets, cfg, options.commands, options.team);
      chunk = id;
    }
    const bool inside = !options.from_s || t_rel >= *options.from_s;
    runner->step(frame, inside, rows, stats.carrier_frames);
    for (const DecisionRow& r : rows) sink(r);
    stats.rows += rows.size();
    rows.clear();
  }
  return stats;
}

}  // namespace

DecisionRunStats run_decisions(const FrameSource& source, const TargetProvider& targets,
                               const SkillsConfig& cfg, const DecisionRunOptions& options,
                               const std::function<void(const DecisionRow&)>& sink) {
  if (options.streaming) return run_streaming(source, targets, cfg, options, sink);
  DecisionRunStats stats;
  const unsigned jobs = std::max(1u, options.jobs);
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
