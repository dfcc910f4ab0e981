#include "core/sim/rollout/rollout_batch.h"

#include <algorithm>
#include <atomic>
#include <thread>

#include "core/sim/random.h"

namespace skillscope::sim {

std::vector<std::vector<std::vector<RolloutResult>>> run_rollouts(const RolloutBatch& b,
                                                                  unsigned jobs) {
  const std::size_t nv = b.variants.size();
  const std::size_t k = static_cast<std::size_t>(std::max(0, b.rollouts));
  std::vector<std::vector<std::vector<RolloutResult>>> out(b.starts.size());
  struct Task {
    std::size_t start, variant, index;
  };
  std::vector<Task> tasks;
  for (std::size_t s = 0; s < b.starts.size(); ++s) {
    if (!can_roll_out(b.starts[s])) continue;
    out[s].assign(nv, std::vector<RolloutResult>(k));
    for (std::size_t v = 0; v < nv; ++v) {
      for (std::size_t i = 0; i < k; ++i) tasks.push_back({s, v, i});
    }
  }
  // Each task writes its own slot: the order the threads take them in changes nothing.
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t t = next++; t < tasks.size(); t = next++) {
      const Task& task = tasks[t];
      out[task.start][task.variant][task.index] =
          run_rollout(b.starts[task.start], b.variants[task.variant], b.params,
                      mix_seed(b.seed, task.start), task.index);
    }
  };
  const unsigned n = std::max(1u, std::min<unsigned>(jobs, static_cast<unsigned>(tasks.size())));
  std::vector<std::thread> threads;
  for (unsigned i = 1; i < n; ++i) threads.emplace_back(work);
  work();
  for (auto& t : threads) t.join();
  return out;
}

}  // namespace skillscope::sim
