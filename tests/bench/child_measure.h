// Runs a piece of work in a child process, so that its wall time and peak resident size
// are its own: the benchmarks' way of measuring a stage.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace skillscope::bench {

struct Measure {
  double seconds = 0;
  double peak_mb = 0;
  double cpu_seconds = 0;   // user + system time of the child, all its threads
  double sys_seconds = 0;   // system time alone
  std::uint64_t count = 0;  // what the work returned
};

template <typename F>
Measure in_child(F work) {
  int fds[2];
  if (pipe(fds) != 0) std::exit(1);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const std::uint64_t n = work();
    if (write(fds[1], &n, sizeof n) != sizeof n) _exit(2);
    _exit(0);
  }
  close(fds[1]);
  Measure m;
  if (read(fds[0], &m.count, sizeof m.count) != sizeof m.count) m.count = 0;
  close(fds[0]);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.peak_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;
  auto secs = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  m.cpu_seconds = secs(ru.ru_utime) + secs(ru.ru_stime);
  m.sys_seconds = secs(ru.ru_stime);
  return m;
}

// `work` in `runs` children: the median wall and CPU time, the largest peak.
template <typename F>
Measure median_in_child(int runs, F work) {
  std::vector<double> wall, cpu, sys;
  Measure out;
  for (int k = 0; k < std::max(1, runs); ++k) {
    const Measure m = in_child(work);
    wall.push_back(m.seconds);
    cpu.push_back(m.cpu_seconds);
    sys.push_back(m.sys_seconds);
    out.peak_mb = std::max(out.peak_mb, m.peak_mb);
    out.count = m.count;
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  std::sort(sys.begin(), sys.end());
  out.seconds = wall[wall.size() / 2];
  out.cpu_seconds = cpu[cpu.size() / 2];
  out.sys_seconds = sys[sys.size() / 2];
  return out;
}

// A shell command in a child (its time includes the shell's start, about a millisecond);
// count is 1 when it exited with 0.
inline Measure command_in_child(int runs, const std::string& cmd) {
  return median_in_child(runs, [&] { return std::uint64_t{std::system(cmd.c_str()) == 0}; });
}

}  // namespace skillscope::bench
