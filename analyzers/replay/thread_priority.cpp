#include "analyzers/replay/thread_priority.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

namespace skillscope::replay {

void lower_thread_priority(int nice) {
  if (nice <= 0) return;
  const int tid = static_cast<int>(gettid());
  errno = 0;
  const int current = getpriority(PRIO_PROCESS, static_cast<id_t>(tid));
  if (errno == 0) setpriority(PRIO_PROCESS, static_cast<id_t>(tid), std::min(19, current + nice));
}

}  // namespace skillscope::replay
