#include "core/log/log_cut.h"

#include <gtest/gtest.h>

#include "core/log/log_reader.h"
#include "core/log/log_summary.h"
#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/temp_dir.h"

namespace skillscope::log {
namespace {

using testing::LogBuilder;
using testing::TempDir;
constexpr std::int64_t kT0 = 1'600'000'000'000'000'000;
constexpr std::int64_t kSec = 1'000'000'000;

// Ten seconds: geometry at 0 s, a referee message each second, vision every 0.1 s.
LogBuilder ten_seconds() {
  LogBuilder b;
  b.record(kT0, MessageType::kVision2014, testing::make_geometry());
  for (int i = 0; i <= 100; ++i) {
    const std::int64_t t = kT0 + i * kSec / 10;
    if (i % 10 == 0) {
      b.record(
          t, MessageType::kRefbox2013,
          testing::make_referee(static_cast<std::uint64_t>(t / 1000), Referee::NORMAL_FIRST_HALF,
                                Referee::FORCE_START, static_cast<std::uint32_t>(i / 10)));
    }
    b.record(t, MessageType::kVision2014,
             testing::make_vision(
                 testing::make_detection_frame(0, static_cast<std::uint32_t>(i), i * 0.1)));
  }
  return b;
}

TEST(LogCut, WindowKeepsOnlyItsRecordsPlusContext) {
  TempDir dir;
  const auto in = ten_seconds().write(dir.file("in.log"));
  CutOptions opt;
  opt.from_s = 2.0;
  opt.to_s = 4.0;
  auto rep = cut_log(in, dir.file("out.log"), opt);
  ASSERT_TRUE(rep.ok()) << rep.error().to_string();
  EXPECT_EQ(rep->records_written, 21u + 3u);  // vision 2.0..4.0 s, referee at 2, 3, 4
  EXPECT_EQ(rep->context_records, 2u);        // geometry and the referee of 1 s
  auto r = LogReader::open(dir.file("out.log"));
  ASSERT_TRUE(r.ok());
  std::int64_t first = 0, last = 0;
  int n = 0;
  while (auto rec = r->next()) {
    if (n++ == 0) first = rec->timestamp.ns();
    last = rec->timestamp.ns();
  }
  EXPECT_EQ(n, 26);
  EXPECT_EQ(first, kT0 + 2 * kSec);
  EXPECT_EQ(last, kT0 + 4 * kSec);
  auto s = summarize_log(dir.file("out.log"));
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(s->field.has_value());
  EXPECT_TRUE(s->clean());
}

TEST(LogCut, NoContextWritesTheWindowAlone) {
  TempDir dir;
  CutOptions opt;
  opt.from_s = 2.0;
  opt.to_s = 4.0;
  opt.carry_context = false;
  auto rep = cut_log(ten_seconds().write(dir.file("in.log")), dir.file("out.log"), opt);
  ASSERT_TRUE(rep.ok());
  EXPECT_EQ(rep->context_records, 0u);
}

TEST(LogCut, KeepsTheInputCompressionUnlessTold) {
  TempDir dir;
  const auto in = ten_seconds().write_gzip(dir.file("in.log.gz"));
  CutOptions opt;
  opt.from_s = 9.0;
  ASSERT_TRUE(cut_log(in, dir.file("a.log.gz"), opt).ok());
  EXPECT_EQ(testing::read_file(dir.file("a.log.gz")).substr(0, 2), "\x1f\x8b");
  opt.compression = Compression::kNone;
  ASSERT_TRUE(cut_log(in, dir.file("b.log"), opt).ok());
  EXPECT_EQ(testing::read_file(dir.file("b.log")).substr(0, 12), "SSL_LOG_FILE");
}

TEST(LogCut, WindowEndingBeforeItStartsIsRefused) {
  TempDir dir;
  CutOptions opt;
  opt.from_s = 5.0;
  opt.to_s = 1.0;
  EXPECT_FALSE(cut_log(ten_seconds().write(dir.file("in.log")), dir.file("o.log"), opt).ok());
}

}  // namespace
}  // namespace skillscope::log
