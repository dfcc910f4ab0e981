// Randomly damaged logs never crash the reader or the summary; damage is reported.
#include <gtest/gtest.h>

#include <random>

#include "core/log/log_summary.h"
#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/temp_dir.h"

namespace skillscope::log {
namespace {

using testing::LogBuilder;

LogBuilder base_log() {
  LogBuilder b;
  b.record(1, MessageType::kVision2014, testing::make_geometry());
  for (int i = 0; i < 300; ++i) {
    b.record(
        10 + i, MessageType::kVision2014,
        testing::make_vision(testing::make_detection_frame(
            i % 4, i, i / 60.0, {{1.0 * i, 2.0}}, {{1, 100, 200, 0.5}}, {{2, -100, -200, 1.0}})));
    if (i % 6 == 0) {
      b.record(10 + i, MessageType::kRefbox2013,
               testing::make_referee(i, Referee::NORMAL_FIRST_HALF, Referee::STOP, i / 6));
    }
  }
  return b;
}

std::string mutate(std::string s, std::mt19937_64& rng) {
  const int kind = static_cast<int>(rng() % 4);
  const std::size_t at = 16 + rng() % (s.size() - 16);
  switch (kind) {
    case 0:  // flip a few bytes
      for (int i = 0; i < 1 + static_cast<int>(rng() % 8); ++i) {
        const std::size_t k = std::min(s.size() - 1, at + rng() % 64);
        s[k] = static_cast<char>(s[k] ^ static_cast<char>(1 + rng() % 255));
      }
      return s;
    case 1: return s.substr(0, at);                                   // cut
    case 2: return s.insert(at, std::string(1 + rng() % 9, '\xee'));  // insert junk
    default: return s.erase(at, 1 + rng() % 40);                      // drop bytes
  }
}

TEST(LogMutation, DamagedPlainAndGzipLogsAreReportedNeverCrash) {
  testing::TempDir dir;
  const std::string good = base_log().bytes();
  std::mt19937_64 rng(2024);
  int reported = 0;
  for (int i = 0; i < 300; ++i) {
    const std::string bad = mutate(good, rng);
    const bool gz = i % 3 == 0;
    const std::string path = dir.file("m" + std::to_string(i) + (gz ? ".log.gz" : ".log"));
    testing::write_file(path, gz ? testing::gzip_bytes(bad) : bad);
    auto s = summarize_log(path);
    ASSERT_TRUE(s.ok()) << s.error().to_string();  // the header is intact in every mutant
    EXPECT_LE(s->records, 1000u);
    if (!s->problems.empty()) ++reported;
  }
  EXPECT_GT(reported, 200);  // nearly every mutation is noticed
}

TEST(LogMutation, DamagedGzipStreamsAreReportedNeverCrash) {
  testing::TempDir dir;
  const std::string gz = testing::gzip_bytes(base_log().bytes());
  std::mt19937_64 rng(99);
  for (int i = 0; i < 150; ++i) {
    std::string bad = gz;
    const std::size_t at = 10 + rng() % (bad.size() - 10);
    bad[at] = static_cast<char>(bad[at] ^ static_cast<char>(1 + rng() % 255));
    const std::string path = dir.file("g" + std::to_string(i) + ".gz");
    testing::write_file(path, bad);
    auto s = summarize_log(path);
    if (s.ok()) {
      EXPECT_FALSE(s->problems.empty()) << "a damaged gzip stream went unnoticed at byte " << at;
    }
  }
}

}  // namespace
}  // namespace skillscope::log
