#include "core/log/log_writer.h"

#include <gtest/gtest.h>

#include "core/log/log_reader.h"
#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/temp_dir.h"

namespace skillscope::log {
namespace {

using testing::LogBuilder;
using testing::TempDir;

Status copy(const std::string& in, const std::string& out, Compression c) {
  auto r = LogReader::open(in);
  if (!r) return r.error();
  auto w = LogWriter::create(out, c);
  if (!w) return w.error();
  while (auto rec = r->next()) {
    if (auto s = w->write(*rec); !s) return s;
  }
  return w->close();
}

LogBuilder realistic() {
  LogBuilder b;
  b.record(1000, MessageType::kVision2014, testing::make_geometry());
  for (int i = 0; i < 200; ++i) {
    b.record(
        2000 + i, MessageType::kVision2014,
        testing::make_vision(testing::make_detection_frame(i % 4, i, i * 0.016, {{i * 1.0, 2.0}})));
    if (i % 10 == 0) {
      b.record(2000 + i, MessageType::kRefbox2013,
               testing::make_referee(i, Referee::NORMAL_FIRST_HALF, Referee::NORMAL_START, 1));
    }
  }
  b.record(9000, 0, "").record(9001, 1, "opaque").record(9002, 42, "future type");
  return b;
}

TEST(LogWriter, ReadingAPlainLogAndWritingItBackIsByteIdentical) {
  TempDir dir;
  const auto in = realistic().write(dir.file("in.log"));
  ASSERT_TRUE(copy(in, dir.file("out.log"), Compression::kNone).ok());
  EXPECT_EQ(testing::read_file(dir.file("out.log")), testing::read_file(in));
}

TEST(LogWriter, GzipOutputInflatesToTheSameBytes) {
  TempDir dir;
  const auto in = realistic().write(dir.file("in.log"));
  ASSERT_TRUE(copy(in, dir.file("out.log.gz"), Compression::kGzip).ok());
  const std::string gz = testing::read_file(dir.file("out.log.gz"));
  ASSERT_GE(gz.size(), 2u);
  EXPECT_EQ(static_cast<unsigned char>(gz[0]), 0x1f);
  ASSERT_TRUE(copy(dir.file("out.log.gz"), dir.file("back.log"), Compression::kNone).ok());
  EXPECT_EQ(testing::read_file(dir.file("back.log")), testing::read_file(in));
}

TEST(LogWriter, CreateInAMissingFolderFailsWithThePath) {
  TempDir dir;
  auto w = LogWriter::create(dir.file("no/such/dir/out.log"), Compression::kNone);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().to_string().find("no/such/dir/out.log"), std::string::npos);
}

TEST(LogWriter, RefusesPayloadsOverTheBound) {
  TempDir dir;
  auto w = LogWriter::create(dir.file("o.log"), Compression::kNone);
  ASSERT_TRUE(w.ok());
  std::vector<std::uint8_t> big(kMaxRecordSize + 1);
  EXPECT_FALSE(w->write(Timestamp::from_ns(1), 4, big).ok());
}

TEST(LogWriter, WriteAfterCloseFails) {
  TempDir dir;
  auto w = LogWriter::create(dir.file("o.log"), Compression::kNone);
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE(w->close().ok());
  EXPECT_FALSE(w->write(Timestamp::from_ns(1), 4, {}).ok());
}

}  // namespace
}  // namespace skillscope::log
