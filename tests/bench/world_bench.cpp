// World-model throughput: WorldFrames per second over a long synthetic log, against
// reading and parsing the same log alone in the same run. Not run by ctest.
//   world_bench [MINUTES=60] [--gzip] [--keep PATH]
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "core/log/log_reader.h"
#include "core/log/log_writer.h"
#include "core/log/message_decoder.h"
#include "core/world/world_stream.h"
#include "tests/support/synthetic_match.h"

namespace {

using namespace skillscope;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU time of this process: steadier than wall time on a machine shared with builds.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// The project's synthetic match: 4 cameras at 75 Hz, 6 + 6 robots, referee at 10 Hz.
void write_log(const std::string& path, double minutes, bool gzip) {
  auto writer = log::LogWriter::create(path, gzip ? log::Compression::kGzip : log::Compression::kNone);
  if (!writer) {
    std::fprintf(stderr, "%s\n", writer.error().to_string().c_str());
    std::exit(1);
  }
  testing::SyntheticMatchOptions o;
  o.duration_s = minutes * 60;
  auto stats = testing::write_synthetic_match(*writer, o);
  if (!stats) {
    std::fprintf(stderr, "%s\n", stats.error().to_string().c_str());
    std::exit(1);
  }
  if (auto st = writer->close(); !st.ok()) {
    std::fprintf(stderr, "%s\n", st.error().to_string().c_str());
    std::exit(1);
  }
}

struct Timing {
  double seconds = 0;
  std::uint64_t count = 0;
};

Timing read_and_parse(const std::string& path) {
  const double t0 = cpu_seconds();
  auto reader = log::LogReader::open(path);
  log::MessageDecoder decoder;
  Timing t;
  while (auto r = reader->next()) {
    if (decoder.decode(*r, path).ok()) ++t.count;
  }
  t.seconds = cpu_seconds() - t0;
  return t;
}

Timing fuse(const std::string& path) {
  const double t0 = cpu_seconds();
  auto stream = world::WorldStream::open(path, {});
  Timing t;
  double sink = 0;  // keep the frames observable
  t.count = stream->for_each([&](const world::WorldFrame& f) { sink += f.robots.size(); });
  t.seconds = cpu_seconds() - t0;
  if (sink < 0) std::puts("");
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  double minutes = 60;
  bool gzip = false;
  std::string keep;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--gzip") == 0) {
      gzip = true;
    } else if (std::strcmp(argv[i], "--keep") == 0 && i + 1 < argc) {
      keep = argv[++i];
    } else {
      minutes = std::atof(argv[i]);
    }
  }
  const std::string path = !keep.empty() ? keep
                           : (std::filesystem::temp_directory_path() /
                              ("world_bench_" + std::to_string(::getpid()) + (gzip ? ".log.gz" : ".log"))).string();
  auto t0 = Clock::now();
  if (keep.empty() || !std::filesystem::exists(path)) write_log(path, minutes, gzip);
  std::printf("log: %s, %.1f min of synthetic match, %.1f MB, written in %.1f s\n", path.c_str(), minutes,
              static_cast<double>(std::filesystem::file_size(path)) / 1e6, seconds_since(t0));
  // Best of five of each (CPU time), interleaved, so that both see the same cache state.
  Timing base{1e300, 0}, full{1e300, 0};
  for (int rep = 0; rep < 5; ++rep) {
    const Timing b = read_and_parse(path), f = fuse(path);
    if (b.seconds < base.seconds) base = b;
    if (f.seconds < full.seconds) full = f;
  }
  std::printf("read+parse:      %8.3f s CPU  %10.0f records/s\n", base.seconds, base.count / base.seconds);
  std::printf("read+parse+fuse: %8.3f s CPU  %10.0f WorldFrames/s (%llu frames)\n", full.seconds,
              full.count / full.seconds, static_cast<unsigned long long>(full.count));
  std::printf("fusion adds %.1f%% to read+parse (goal: at most 50%%)\n",
              100.0 * (full.seconds - base.seconds) / base.seconds);
  if (keep.empty()) std::filesystem::remove(path);
  return 0;
}
