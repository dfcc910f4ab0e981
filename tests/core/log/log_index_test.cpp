#include "core/log/log_index.h"

#include <gtest/gtest.h>

#include "core/log/log_reader.h"
#include "tests/support/log_builder.h"
#include "tests/support/temp_dir.h"

namespace skillscope::log {
namespace {

using testing::LogBuilder;
using testing::TempDir;

LogBuilder some_records() {
  LogBuilder b;
  for (int i = 0; i < 50; ++i) b.record(1000 + i, 4, std::string(static_cast<std::size_t>(i), 'v'));
  return b;
}

TEST(LogIndex, TrailerPayloadHasTheDocumentedLayout) {
  const auto p = encode_index_payload({16, 40});
  ASSERT_EQ(p.size(), 8u * 2 + 15);
  EXPECT_EQ(load_be64(p.data()), 16u);
  EXPECT_EQ(load_be64(p.data() + 8), 40u);
  EXPECT_EQ(load_be64(p.data() + 16), 16u + 8 * 2 + 15);  // back to the record header
  EXPECT_EQ(std::string(p.end() - 7, p.end()), "INDEXED");
}

TEST(LogIndex, IndexedCopyListsEveryRecordAndReadsBackWithoutAScan) {
  TempDir dir;
  const auto in = some_records().write_gzip(dir.file("in.log.gz"));
  auto rep = write_indexed_copy(in, dir.file("out.log"));
  ASSERT_TRUE(rep.ok()) << rep.error().to_string();
  EXPECT_EQ(rep->records, 50u);
  auto idx = read_index(dir.file("out.log"));
  ASSERT_TRUE(idx.ok()) << idx.error().to_string();
  ASSERT_TRUE(idx->has_value());
  const auto& offsets = (*idx)->offsets;
  ASSERT_EQ(offsets.size(), 50u);
  EXPECT_EQ(offsets.front(), 16u);
  auto r = LogReader::open(dir.file("out.log"));
  ASSERT_TRUE(r.ok());
  for (std::size_t i : {0u, 17u, 49u}) {
    ASSERT_TRUE(r->seek(offsets[i]).ok());
    auto rec = r->next();
    ASSERT_TRUE(rec);
    EXPECT_EQ(rec->timestamp.ns(), 1000 + static_cast<std::int64_t>(i));
    EXPECT_EQ(rec->payload.size(), i);
  }
}

TEST(LogIndex, ReindexingAnIndexedLogReplacesTheOldTrailer) {
  TempDir dir;
  const auto in = some_records().write(dir.file("in.log"));
  ASSERT_TRUE(write_indexed_copy(in, dir.file("a.log")).ok());
  ASSERT_TRUE(write_indexed_copy(dir.file("a.log"), dir.file("b.log")).ok());
  EXPECT_EQ(testing::read_file(dir.file("a.log")), testing::read_file(dir.file("b.log")));
}

TEST(LogIndex, LogWithoutTrailerHasNoIndex) {
  TempDir dir;
  auto idx = read_index(some_records().write(dir.file("in.log")));
  ASSERT_TRUE(idx.ok());
  EXPECT_FALSE(idx->has_value());
}

TEST(LogIndex, DamagedTrailerIsAnErrorNotACrash) {
  TempDir dir;
  const auto in = some_records().write(dir.file("in.log"));
  ASSERT_TRUE(write_indexed_copy(in, dir.file("a.log")).ok());
  std::string bytes = testing::read_file(dir.file("a.log"));
  // Point the back-distance far beyond the file.
  for (int i = 0; i < 8; ++i) bytes[bytes.size() - 15 + static_cast<std::size_t>(i)] = '\x7f';
  testing::write_file(dir.file("bad.log"), bytes);
  auto idx = read_index(dir.file("bad.log"));
  ASSERT_FALSE(idx.ok());
  EXPECT_NE(idx.error().message.find("impossible"), std::string::npos);
}

}  // namespace
}  // namespace skillscope::log
