// World-model throughput: WorldFrames per second over a long synthetic log, against
// reading and parsing the same log alone in the same run, plain and gzip, CPU and wall
// time. Not run by ctest.
//   world_bench [MINUTES=60] [--plain | --gzip] [--reps N=5] [--keep DIR] [--log PATH]
// --keep DIR writes (or reuses) the logs there; --log benchmarks an existing log instead.
// Each figure is the best of N runs; read+parse and read+parse+fuse alternate so that
// both see the same cache and machine state. The frames digest (all fused numbers, bit
// for bit) must be the same in every run and between two builds that claim to change
// nothing in the estimates.
#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/log/log_reader.h"
#include "core/log/log_writer.h"
#include "core/log/message_decoder.h"
#include "core/world/world_stream.h"
#include "tests/support/synthetic_match.h"

namespace {

using namespace skillscope;
using Clock = std::chrono::steady_clock;

double wall_seconds() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

// CPU time of the whole process (all threads: gzip inflates on a worker thread).
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "world_bench: %s\n", message.c_str());
  std::exit(1);
}

// The project's synthetic match: 4 cameras at 75 Hz, 6 + 6 robots, referee at 10 Hz.
void write_log(const std::string& path, double minutes, bool gzip) {
  auto writer =
      log::LogWriter::create(path, gzip ? log::Compression::kGzip : log::Compression::kNone);
  if (!writer) fail(writer.error().to_string());
  testing::SyntheticMatchOptions o;
  o.duration_s = minutes * 60;
  auto stats = testing::write_synthetic_match(*writer, o);
  if (!stats) fail(stats.error().to_string());
  if (auto st = writer->close(); !st.ok()) fail(st.error().to_string());
}

struct Timing {
  double cpu = 1e300, wall = 1e300;  // best of the runs, s
  std::uint64_t count = 0;
  void keep_best(double c, double w, std::uint64_t n) {
    cpu = std::min(cpu, c);
    wall = std::min(wall, w);
    count = n;
  }
};

[[gnu::noinline]] std::uint64_t read_and_parse(const std::string& path) {
  auto reader = log::LogReader::open(path);
  if (!reader) fail(reader.error().to_string());
  log::MessageDecoder decoder;
  std::uint64_t n = 0;
  while (auto r = reader->next()) {
    if (decoder.decode(*r, path).ok()) ++n;
  }
  return n;
}

[[gnu::noinline]] std::uint64_t read_parse_fuse(const std::string& path) {
  auto stream = world::WorldStream::open(path, {});
  if (!stream) fail(stream.error().to_string());
  std::uint64_t sink = 0;  // keep the frames observable
  const std::uint64_t n =
      stream->for_each([&](const world::WorldFrame& f) { sink += f.robots.size(); });
  if (sink == 0 && n > 0) std::puts("(no robots)");
  return n;
}

// A 64-bit multiply-xorshift hash over the bit patterns of everything a frame carries
// about the fused world (a regression check, not cryptography).
class Digest {
 public:
  void add(std::uint64_t v) {
    h_ = (h_ ^ v) * 0x9e3779b97f4a7c15ULL;
    h_ ^= h_ >> 29;
  }
  void add(double v) { add(std::bit_cast<std::uint64_t>(v)); }
  void add(const Eigen::Vector2d& v) {
    add(v.x());
    add(v.y());
  }
  void add(const world::WorldFrame& f) {
    add(f.index);
    add(static_cast<std::uint64_t>(f.time.ns()));
    add(f.t_capture);
    add(std::uint64_t{f.ball.has_value()});
    if (f.ball) {
      add(f.ball->pos);
      add(f.ball->vel);
      add(f.ball->z);
      add(std::uint64_t{f.ball->seen});
      add(static_cast<std::uint64_t>(f.ball->age.ns()));
    }
    add(std::uint64_t{f.robots.size()});
    for (const auto& r : f.robots) {
      add((std::uint64_t{static_cast<std::uint8_t>(r.team)} << 32) | r.id);
      add(r.pos);
      add(r.heading);
      add(r.vel);
      add(r.omega);
      add(std::uint64_t{r.seen});
      add(static_cast<std::uint64_t>(r.age.ns()));
    }
    add((static_cast<std::uint64_t>(f.referee.command) << 32) |
        static_cast<std::uint64_t>(f.referee.stage));
    add(std::uint64_t{f.referee.command_counter});
    add(std::uint64_t{f.referee.new_events.size()});
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

std::uint64_t digest_of(const std::string& path) {
  auto stream = world::WorldStream::open(path, {});
  if (!stream) fail(stream.error().to_string());
  Digest d;
  stream->for_each([&](const world::WorldFrame& f) { d.add(f); });
  return d.value();
}

void bench(const std::string& label, const std::string& path, int reps) {
  const double mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  Timing base, full;
  for (int rep = 0; rep < reps; ++rep) {
    double c0 = cpu_seconds(), w0 = wall_seconds();
    const std::uint64_t records = read_and_parse(path);
    base.keep_best(cpu_seconds() - c0, wall_seconds() - w0, records);
    c0 = cpu_seconds();
    w0 = wall_seconds();
    const std::uint64_t frames = read_parse_fuse(path);
    full.keep_best(cpu_seconds() - c0, wall_seconds() - w0, frames);
  }
  const std::uint64_t digest = digest_of(path), again = digest_of(path);
  std::printf("\n%s log, %.1f MB, %llu records, %llu WorldFrames, best of %d\n", label.c_str(), mb,
              static_cast<unsigned long long>(base.count),
              static_cast<unsigned long long>(full.count), reps);
  std::printf("                    CPU s    wall s    WorldFrames/s (CPU)  WorldFrames/s (wall)\n");
  std::printf("  read+parse      %8.3f  %8.3f\n", base.cpu, base.wall);
  std::printf("  read+parse+fuse %8.3f  %8.3f  %19.0f  %20.0f\n", full.cpu, full.wall,
              static_cast<double>(full.count) / full.cpu,
              static_cast<double>(full.count) / full.wall);
  std::printf("  fusion adds     %7.1f%%  %7.1f%%  (goal: at most 50%%)\n",
              100.0 * (full.cpu - base.cpu) / base.cpu,
              100.0 * (full.wall - base.wall) / base.wall);
  std::printf("  fusion alone    %8.1f ns CPU per record\n",
              1e9 * (full.cpu - base.cpu) / static_cast<double>(base.count));
  std::printf("  frames digest   %016llx%s\n", static_cast<unsigned long long>(digest),
              digest == again ? "" : "  NOT DETERMINISTIC: a second run differs");
}

}  // namespace

int main(int argc, char** argv) {
  double minutes = 60;
  bool plain = true, gzip = true;
  int reps = 5;
  std::string keep_dir, log_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--gzip") {
      plain = false;
      gzip = true;
    } else if (a == "--plain") {
      plain = true;
      gzip = false;
    } else if (a == "--reps" && i + 1 < argc) {
      reps = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--keep" && i + 1 < argc) {
      keep_dir = argv[++i];
    } else if (a == "--log" && i + 1 < argc) {
      log_path = argv[++i];
    } else if (!a.empty() && a[0] != '-') {
      minutes = std::atof(a.c_str());
    } else {
      std::fprintf(
          stderr,
          "usage: world_bench [MINUTES] [--plain|--gzip] [--reps N] [--keep DIR] [--log PATH]\n");
      return 2;
    }
  }
  std::printf(
      "world_bench: CPU time is the process's (all threads); wall time suffers from other load\n");
  if (!log_path.empty()) {
    bench(log_path, log_path, reps);
    return 0;
  }
  const std::filesystem::path dir =
      keep_dir.empty() ? std::filesystem::temp_directory_path() : std::filesystem::path(keep_dir);
  const std::string stem =
      keep_dir.empty() ? "world_bench_" + std::to_string(::getpid()) + "_" : "world_bench_";
  const std::string minutes_tag = std::to_string(static_cast<long>(minutes * 60)) + "s";
  for (const bool gz : {false, true}) {
    if ((gz && !gzip) || (!gz && !plain)) continue;
    const std::string path = (dir / (stem + minutes_tag + (gz ? ".log.gz" : ".log"))).string();
    const double w0 = wall_seconds();
    const bool reuse = !keep_dir.empty() && std::filesystem::exists(path);
    if (!reuse) write_log(path, minutes, gz);
    std::printf(
        "%s: %.1f min of synthetic match (4 cameras at 75 Hz, 6 + 6 robots), %s in %.1f s\n",
        path.c_str(), minutes, reuse ? "reused" : "written", wall_seconds() - w0);
    bench(gz ? "gzip" : "plain", path, reps);
    if (keep_dir.empty()) std::filesystem::remove(path);
  }
  return 0;
}
