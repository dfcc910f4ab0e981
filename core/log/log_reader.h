// Streaming reader of SSL_LOG_FILE version 1 logs, plain or gzip, with bounded memory.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/common/time.h"
#include "core/log/byte_source.h"
#include "core/log/log_format.h"
#include "core/log/segment_detector.h"

namespace skillscope::log {

// One record as it lies in the log. `payload` points into the reader's buffer and stays
// valid until the next call to next() or seek().
struct RecordView {
  Timestamp timestamp;
  std::int32_t type = 0;
  std::span<const std::uint8_t> payload;
  std::uint64_t offset = 0;  // byte offset of the record header in the (decompressed) stream
  // 0 for the first segment; grows by one where a second SSL_LOG_FILE header follows (two
  // logs concatenated, also as gzip members) or the receive time jumps back by more than
  // kSegmentBackwardJumpNs (5 s). Consumers reset their time-based state where it changes.
  std::uint32_t segment = 0;
};

// Where a segment after the first starts, and why.
struct SegmentStart {
  std::uint32_t segment = 0;
  std::uint64_t offset = 0;      // of its first record (after the repeated header, if any)
  bool repeated_header = false;  // a second SSL_LOG_FILE header; else a jump back in time
  Duration jump;                 // receive time minus the latest before it (<= 0)
};

struct LogHeader {
  std::int32_t version = 0;
  Compression compression = Compression::kNone;
};

class LogReader {
 public:
  // Opens a log and checks its file header. Fails on a missing file, a directory, an
  // empty file, a wrong magic, a truncated header or an unsupported version.
  static Result<LogReader> open(const std::string& path);

  LogReader(LogReader&&) noexcept;
  LogReader& operator=(LogReader&&) noexcept;
  ~LogReader();

  // The next record, or nullopt at the end of the log or at a fault; then problem() says
  // why it ended early (a warning for a truncated last record, an error for corruption).
  std::optional<RecordView> next();

  // Set once next() has stopped before a clean end of file.
  const std::optional<Error>& problem() const { return problem_; }

  // Segment starts met so far (at most the latest kMaxSegmentStarts are kept); segment()
  // is the current segment's number.
  const std::vector<SegmentStart>& segment_starts() const { return segment_starts_; }
  std::uint32_t segment() const { return segment_; }
  static constexpr std::size_t kMaxSegmentStarts = 64;

  // Repositions at a record header offset (plain files only). Clears problem().
  Status seek(std::uint64_t offset);

  const LogHeader& header() const { return header_; }
  const std::string& path() const { return path_; }
  // Decompressed bytes consumed so far (header included).
  std::uint64_t position() const { return pos_; }
  // Bytes of the file itself read so far (compressed bytes for gzip): progress against
  // the file's size.
  std::uint64_t file_bytes_consumed() const { return src_ ? src_->file_bytes_consumed() : 0; }

 private:
  LogReader() = default;
  // Makes at least n bytes available at buf_[head_]; false at end of stream.
  bool fill(std::size_t n);
  Error stream_error(std::uint64_t offset, std::string message,
                     Severity severity = Severity::kError) const;

  std::string path_;
  std::unique_ptr<ByteSource> src_;
  LogHeader header_;
  std::vector<std::uint8_t> buf_;
  std::size_t head_ = 0;   // first unread byte in buf_
  std::size_t tail_ = 0;   // one past the last valid byte in buf_
  std::uint64_t pos_ = 0;  // stream offset of buf_[head_]
  // A second file header at head_: checks it and starts a new segment; false (problem_
  // set) when it is not a readable header.
  bool skip_repeated_header();
  void start_segment(SegmentStart s);

  std::optional<Error> problem_;
  bool ended_ = false;
  std::uint32_t segment_ = 0;
  SegmentDetector segments_;
  bool header_pending_ = false;  // a repeated header was skipped before the next record
  std::vector<SegmentStart> segment_starts_;
};

}  // namespace skillscope::log
