// Every kind of damaged input gets a clear error naming the file and byte offset.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include "core/log/log_reader.h"
#include "tests/support/log_builder.h"
#include "tests/support/temp_dir.h"

namespace skillscope::log {
namespace {

using testing::LogBuilder;
using testing::TempDir;

Error open_error(const std::string& path) {
  auto r = LogReader::open(path);
  EXPECT_FALSE(r.ok());
  return r.ok() ? Error{} : r.error();
}

// Reads to the end; returns the records read and the problem that ended reading.
std::pair<int, std::optional<Error>> drain(const std::string& path) {
  auto r = LogReader::open(path);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().to_string());
  if (!r) return {0, std::nullopt};
  int n = 0;
  while (r->next()) ++n;
  return {n, r->problem()};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(LogReaderBadInput, MissingFileNamesThePath) {
  TempDir dir;
  const Error e = open_error(dir.file("nope.log"));
  EXPECT_EQ(e.source, dir.file("nope.log"));
  EXPECT_TRUE(contains(e.to_string(), "nope.log"));
  EXPECT_TRUE(contains(e.message, "cannot open"));
}

TEST(LogReaderBadInput, DirectoryIsRefused) {
  TempDir dir;
  EXPECT_TRUE(contains(open_error(dir.path()).message, "directory"));
}

TEST(LogReaderBadInput, EmptyFileIsRefusedAtOffsetZero) {
  TempDir dir;
  testing::write_file(dir.file("empty.log"), "");
  const Error e = open_error(dir.file("empty.log"));
  EXPECT_TRUE(contains(e.message, "empty"));
  EXPECT_EQ(e.offset, 0u);
}

TEST(LogReaderBadInput, WrongMagicIsRefused) {
  TempDir dir;
  LogBuilder b(false);
  b.header("NOT_A_LOG_AT", 1);
  const Error e = open_error(b.write(dir.file("bad.log")));
  EXPECT_TRUE(contains(e.message, "SSL_LOG_FILE"));
  EXPECT_EQ(e.offset, 0u);
}

TEST(LogReaderBadInput, VersionZeroIsExplainedAsLegacyLogtools) {
  TempDir dir;
  LogBuilder b(false);
  b.header(kMagic, 0);
  const Error e = open_error(b.write(dir.file("v0.log")));
  EXPECT_TRUE(contains(e.message, "version 0"));
  EXPECT_TRUE(contains(e.message, "ssl-logtools"));
  EXPECT_EQ(e.offset, 12u);
}

TEST(LogReaderBadInput, UnknownVersionIsRefused) {
  TempDir dir;
  LogBuilder b(false);
  b.header(kMagic, 7);
  EXPECT_TRUE(contains(open_error(b.write(dir.file("v7.log"))).message,
                       "unsupported log format version 7"));
}

TEST(LogReaderBadInput, TruncatedFileHeaderReportsHowMuchWasThere) {
  TempDir dir;
  testing::write_file(dir.file("short.log"), "SSL_LOG_FI");
  const Error e = open_error(dir.file("short.log"));
  EXPECT_TRUE(contains(e.message, "truncated file header"));
  EXPECT_EQ(e.offset, 10u);
}

TEST(LogReaderBadInput, TruncatedLastRecordHeaderIsAWarningAndKeepsEarlierRecords) {
  TempDir dir;
  LogBuilder b;
  b.record(1, 4, "abc").raw(std::string_view("\x00\x00\x00", 3));
  auto [n, problem] = drain(b.write(dir.file("t.log")));
  EXPECT_EQ(n, 1);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->severity, Severity::kWarning);
  EXPECT_EQ(problem->offset, 16u + 19);
  EXPECT_TRUE(contains(problem->message, "truncated last record"));
}

TEST(LogReaderBadInput, TruncatedLastPayloadIsAWarningAndKeepsEarlierRecords) {
  TempDir dir;
  LogBuilder b;
  b.record(1, 4, "abc").record(2, 4, "def").record_header(3, 4, 100).raw("only ten b");
  auto [n, problem] = drain(b.write(dir.file("t.log")));
  EXPECT_EQ(n, 2);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->severity, Severity::kWarning);
  EXPECT_EQ(problem->offset, 16u + 19 + 19);
  EXPECT_TRUE(contains(problem->message, "10 of 100"));
}

TEST(LogReaderBadInput, NegativeRecordSizeIsCorruptionAtItsOffset) {
  TempDir dir;
  LogBuilder b;
  b.record(1, 4, "abc").record_header(2, 4, -5).raw(std::string(64, 'q'));
  auto [n, problem] = drain(b.write(dir.file("neg.log")));
  EXPECT_EQ(n, 1);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->severity, Severity::kError);
  EXPECT_EQ(problem->offset, 35u);
  EXPECT_TRUE(contains(problem->message, "negative"));
}

TEST(LogReaderBadInput, OversizeRecordIsCorruptionAndNeverAllocated) {
  TempDir dir;
  LogBuilder b;
  // Claims 2 GiB - 1; the reader must refuse before reserving anything of that size.
  b.record(1, 4, "abc").record_header(2, 4, 0x7fffffff).raw("tiny");
  auto [n, problem] = drain(b.write(dir.file("huge.log")));
  EXPECT_EQ(n, 1);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->severity, Severity::kError);
  EXPECT_TRUE(contains(problem->message, "16 MiB"));
  LogBuilder c;
  c.record_header(2, 4, kMaxRecordSize + 1);
  auto [m, p2] = drain(c.write(dir.file("over.log")));
  EXPECT_EQ(m, 0);
  ASSERT_TRUE(p2);
  EXPECT_TRUE(contains(p2->message, "16 MiB"));
}

LogBuilder many_records() {
  LogBuilder b;
  for (int i = 0; i < 20000; ++i) b.record(i, 4, "payload number " + std::to_string(i * 7919));
  return b;
}

TEST(LogReaderBadInput, CutGzipStreamIsAnErrorAfterTheRecordsItHeld) {
  TempDir dir;
  const std::string gz = testing::gzip_bytes(many_records().bytes());
  testing::write_file(dir.file("cut.log.gz"), gz.substr(0, gz.size() / 2));
  auto [n, problem] = drain(dir.file("cut.log.gz"));
  EXPECT_GT(n, 1000);
  EXPECT_LT(n, 20000);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->severity, Severity::kError);
  EXPECT_TRUE(contains(problem->message, "truncated"));
  EXPECT_TRUE(contains(problem->to_string(), "cut.log.gz"));
}

TEST(LogReaderBadInput, CorruptDeflateDataStopsReadingWithAnError) {
  TempDir dir;
  std::string gz = testing::gzip_bytes(many_records().bytes());
  for (std::size_t i = gz.size() / 2; i < gz.size() / 2 + 64; ++i)
    gz[i] = static_cast<char>(gz[i] ^ 0x5a);
  testing::write_file(dir.file("bad.log.gz"), gz);
  auto [n, problem] = drain(dir.file("bad.log.gz"));
  // Damaged deflate data may inflate to wrong bytes before the inflater notices; either
  // the gzip layer or the record layer must then stop with an error.
  EXPECT_LT(n, 20000);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->severity, Severity::kError);
  EXPECT_TRUE(contains(problem->to_string(), "bad.log.gz"));
}

TEST(LogReaderBadInput, GzipChecksumMismatchIsAnErrorAfterAllRecords) {
  TempDir dir;
  std::string gz = testing::gzip_bytes(many_records().bytes());
  gz[gz.size() - 8] = static_cast<char>(gz[gz.size() - 8] ^ 0x01);  // CRC32 of the trailer
  testing::write_file(dir.file("crc.log.gz"), gz);
  auto [n, problem] = drain(dir.file("crc.log.gz"));
  EXPECT_EQ(n, 20000);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->severity, Severity::kError);
  EXPECT_TRUE(contains(problem->message, "gzip stream is corrupt"));
  ASSERT_TRUE(problem->offset);
  EXPECT_LE(*problem->offset, gz.size());
}

TEST(LogReaderBadInput, GzipHeaderWithUnknownMethodIsAGzipError) {
  TempDir dir;
  std::string gz = testing::gzip_bytes(many_records().bytes());
  gz[2] = 9;
  testing::write_file(dir.file("m.log.gz"), gz);
  const Error e = open_error(dir.file("m.log.gz"));
  EXPECT_TRUE(contains(e.message, "gzip stream is corrupt")) << e.to_string();
}

TEST(LogReaderBadInput, GzipWithGarbageAfterTheStreamWarnsAndKeepsAllRecords) {
  TempDir dir;
  testing::write_file(dir.file("g.log.gz"),
                      testing::gzip_bytes(many_records().bytes()) + "garbage!");
  auto [n, problem] = drain(dir.file("g.log.gz"));
  EXPECT_EQ(n, 20000);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->severity, Severity::kWarning);
}

TEST(LogReaderBadInput, GzipOfAnEmptyFileIsAnEmptyFile) {
  TempDir dir;
  testing::write_file(dir.file("e.gz"), testing::gzip_bytes(""));
  EXPECT_TRUE(contains(open_error(dir.file("e.gz")).message, "empty"));
}

}  // namespace
}  // namespace skillscope::log
