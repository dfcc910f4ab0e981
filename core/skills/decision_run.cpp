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

void process(Chunk& chunk, double t0, const TargetProvider& targets, const SkillsConfig& cfg,
             bool commands, std::optional<world::TeamColor> only) {
  std::map<RobotId, SkillState> states;  // fresh at every chunk boundary
  CarrierTracker carriers(cfg);          // likewise (it drops its state there itself)
  for (std::size_t i = 0; i < chunk.frames.size(); ++i) {
    const world::WorldFrame& f = chunk.frames[i];
    for (const auto& carrier : carriers.update(f)) {
      if (!carrier || (only && carrier->robot->team != *only)) continue;
      const world::RobotState& rho = *carrier->robot;
      if (chunk.emit[i]) ++chunk.carrier_frames;
      const auto target = targets.target(f, rho, cfg);
      if (!target) continue;
      const auto decision = decide(f, rho, *target, cfg);
      if (!decision) continue;
      SkillCommand cmd;
      if (commands) {
        Rng rng = Rng::for_robot(cfg.seed, f.index, rho.team, rho.id);
        SkillState& state = states[rho.robot_id()];
        cmd = run_skill(decision->skill, f, rho, decision->target.point, cfg, state, rng);
      }
      if (!chunk.emit[i]) continue;
      DecisionRow row;
      row.frame_index = f.index;
      row.time = f.time;
      row.t_rel = f.time.to_seconds() - t0;
      row.team = rho.team;
      row.robot = rho.id;
      row.claim = carrier->claim;
      row.decision = *decision;
      row.command = std::move(cmd);
      chunk.rows.push_back(std::move(row));
    }
  }
  chunk.frames.clear();
  chunk.frames.shrink_to_fit();
}

}  // namespace

DecisionRunStats run_decisions(const FrameSource& source, const TargetProvider& targets,
                               const SkillsConfig& cfg, const DecisionRunOptions& options,
                               const std::function<void(const DecisionRow&)>& sink) {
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
