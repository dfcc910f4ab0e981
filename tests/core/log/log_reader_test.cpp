#include "core/log/log_reader.h"

#include <gtest/gtest.h>

#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/temp_dir.h"

namespace skillscope::log {
namespace {

using testing::LogBuilder;
using testing::TempDir;

std::vector<std::pair<std::int64_t, std::string>> read_all(const std::string& path) {
  auto r = LogReader::open(path);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().to_string());
  std::vector<std::pair<std::int64_t, std::string>> out;
  if (!r) return out;
  while (auto rec = r->next()) {
    out.emplace_back(rec->timestamp.ns(), std::string(rec->payload.begin(), rec->payload.end()));
  }
  EXPECT_FALSE(r->problem().has_value()) << r->problem()->to_string();
  return out;
}

LogBuilder three_records() {
  LogBuilder b;
  b.record(100, 4, "abc").record(200, 3, "").record(300, 5, std::string(1000, 'x'));
  return b;
}

TEST(LogReader, YieldsRecordsOfAPlainLogInOrderWithOffsets) {
  TempDir dir;
  const auto path = three_records().write(dir.file("a.log"));
  auto r = LogReader::open(path);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->header().version, 1);
  EXPECT_EQ(r->header().compression, Compression::kNone);
  auto a = r->next();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->timestamp.ns(), 100);
  EXPECT_EQ(a->type, 4);
  EXPECT_EQ(a->offset, 16u);
  EXPECT_EQ(std::string(a->payload.begin(), a->payload.end()), "abc");
  auto b = r->next();
  ASSERT_TRUE(b);
  EXPECT_EQ(b->offset, 16u + 16 + 3);
  EXPECT_TRUE(b->payload.empty());
  auto c = r->next();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->payload.size(), 1000u);
  EXPECT_FALSE(r->next());
  EXPECT_FALSE(r->problem());
}

TEST(LogReader, DetectsGzipFromTheFirstBytesNotTheName) {
  TempDir dir;
  const auto plain = three_records().write(dir.file("plain.log"));
  const auto gz = three_records().write_gzip(dir.file("named-plain.log"));
  auto r = LogReader::open(gz);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->header().compression, Compression::kGzip);
  EXPECT_EQ(read_all(gz), read_all(plain));
}

TEST(LogReader, ReadsConcatenatedGzipMembersAsOneStream) {
  TempDir dir;
  const std::string bytes = three_records().bytes();
  const std::string split =
      testing::gzip_bytes(bytes.substr(0, 25)) + testing::gzip_bytes(bytes.substr(25));
  testing::write_file(dir.file("multi.log.gz"), split);
  EXPECT_EQ(read_all(dir.file("multi.log.gz")), read_all(three_records().write(dir.file("p.log"))));
}

TEST(LogReader, RecordsSpanningManyBufferRefillsComeBackWhole) {
  TempDir dir;
  LogBuilder b;
  std::vector<std::pair<std::int64_t, std::string>> expected;
  std::uint32_t seed = 1;
  for (int i = 0; i < 3000; ++i) {
    seed = seed * 1664525u + 1013904223u;
    const std::size_t n = (seed >> 8) % 5000;  // 0 .. 5 KB, 7.5 MB in all
    std::string payload(n, static_cast<char>('a' + i % 26));
    b.record(i, 4, payload);
    expected.emplace_back(i, payload);
  }
  b.record(9999, 4, std::string(3 << 20, 'z'));  // one record larger than the buffer
  expected.emplace_back(9999, std::string(3 << 20, 'z'));
  EXPECT_EQ(read_all(b.write(dir.file("big.log"))), expected);
  EXPECT_EQ(read_all(b.write_gzip(dir.file("big.log.gz"), 1)), expected);
}

TEST(LogReader, ARecordOfExactlySixteenMiBIsAccepted) {
  TempDir dir;
  LogBuilder b;
  b.record(1, 4, std::string(kMaxRecordSize, '\0'));
  auto got = read_all(b.write(dir.file("max.log")));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].second.size(), static_cast<std::size_t>(kMaxRecordSize));
}

TEST(LogReader, SeekRepositionsAtARecordOfAPlainLog) {
  TempDir dir;
  const auto path = three_records().write(dir.file("a.log"));
  auto r = LogReader::open(path);
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r->seek(16 + 16 + 3).ok());
  auto rec = r->next();
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->timestamp.ns(), 200);
  EXPECT_EQ(rec->offset, 35u);
}

TEST(LogReader, SeekIsRefusedOnGzipLogs) {
  TempDir dir;
  auto r = LogReader::open(three_records().write_gzip(dir.file("a.log.gz")));
  ASSERT_TRUE(r.ok());
  const Status s = r->seek(16);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("uncompressed"), std::string::npos);
}

}  // namespace
}  // namespace skillscope::log
