// World-model throughput: WorldFrames per second over a long synthetic log, against
// reading and parsing the same log alone in the same run. Not run by ctest.
//   world_bench [MINUTES=20] [--gzip] [--keep PATH]
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <unistd.h>

#include "core/log/log_reader.h"
#include "core/log/log_writer.h"
#include "core/log/message_decoder.h"
#include "core/world/world_stream.h"
#include "tests/support/messages.h"
#include "tests/support/synthetic_vision.h"

namespace {

using namespace skillscope;
using Clock = std::chrono::steady_clock;

std::span<const std::uint8_t> bytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU time of this process: steadier than wall time on a machine shared with builds.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// Four cameras at 60 Hz, 12 robots and a ball kicked every 4 s, a referee message a second.
void write_log(const std::string& path, double minutes, bool gzip) {
  auto writer = log::LogWriter::create(path, gzip ? log::Compression::kGzip : log::Compression::kNone);
  if (!writer) {
    std::fprintf(stderr, "%s\n", writer.error().to_string().c_str());
    std::exit(1);
  }
  testing::VisionSimOptions o;
  o.seed = 99;
  o.duration = minutes * 60;
  o.camera_phase_s = 0.002;
  o.false_ball_probability = 0.05;
  o.ball_drop_probability = 0.02;
  std::string buf;
  std::int64_t next_referee = o.receive_t0_ns;
  std::uint32_t counter = 0;
  testing::generate_vision(testing::match_like_scene(), o, [&](std::int64_t ns, const SSL_WrapperPacket& p) {
    if (ns >= next_referee) {
      const auto cmd = (counter / 30) % 2 == 0 ? Referee::FORCE_START : Referee::STOP;
      testing::make_referee(static_cast<std::uint64_t>(ns / 1000), Referee::NORMAL_FIRST_HALF, cmd,
                            counter / 30, "Yellow", "Blue").SerializeToString(&buf);
      (void)writer->write(Timestamp::from_ns(ns), 3, bytes(buf));
      next_referee += 1'000'000'000;
      ++counter;
    }
    p.SerializeToString(&buf);
    (void)writer->write(Timestamp::from_ns(ns), 4, bytes(buf));
  });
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
  double minutes = 20;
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
  std::printf("log: %s, %.1f min of 4 cameras at 60 Hz, %.1f MB, written in %.1f s\n", path.c_str(), minutes,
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
