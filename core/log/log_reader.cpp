#include "core/log/log_reader.h"

#include <algorithm>
#include <cstring>

namespace skillscope::log {
namespace {
constexpr std::size_t kBufferSize = 1 << 20;

// Version 0 logs of the old ssl-logtools start with a Qt-serialised header, not ours.
bool looks_like_legacy_logtools(const std::uint8_t* p, std::size_t n) {
  return n >= 4 && load_be32(p) == 0;  // tiny or zero Qt string length prefix
}
}  // namespace

LogReader::LogReader(LogReader&&) noexcept = default;
LogReader& LogReader::operator=(LogReader&&) noexcept = default;
LogReader::~LogReader() = default;

Result<LogReader> LogReader::open(const std::string& path) {
  auto src = open_byte_source(path);
  if (!src) return src.error();
  LogReader r;
  r.path_ = path;
  r.src_ = std::move(src.value());
  r.header_.compression = r.src_->compression();
  r.buf_.resize(kBufferSize);
  if (!r.fill(kFileHeaderSize)) {
    if (r.src_->error()) return *r.src_->error();
    const std::size_t have = r.tail_ - r.head_;
    if (have == 0)
      return Error::of(ErrorCode::kDamaged, path, 0,
                       "empty file: expected the SSL_LOG_FILE header");
    if (std::memcmp(r.buf_.data(), kMagic.data(), std::min(have, kMagic.size())) != 0) {
      return Error::of(ErrorCode::kForeign, path, 0,
                       "not an SSL log: expected the magic \"SSL_LOG_FILE\"");
    }
    return Error::of(ErrorCode::kDamaged, path, have,
                     "truncated file header: " + std::to_string(have) + " of " +
                         std::to_string(kFileHeaderSize) + " bytes");
  }
  if (std::memcmp(r.buf_.data(), kMagic.data(), kMagic.size()) != 0) {
    std::string msg = "not an SSL log: expected the magic \"SSL_LOG_FILE\"";
    if (looks_like_legacy_logtools(r.buf_.data(), 4))
      msg += " (is it a version 0 ssl-logtools log? those are not supported)";
    return Error::of(ErrorCode::kForeign, path, 0, msg);
  }
  r.header_.version = static_cast<std::int32_t>(load_be32(r.buf_.data() + kMagic.size()));
  if (r.header_.version != kSupportedVersion) {
    std::string msg = "unsupported log format version " + std::to_string(r.header_.version) +
                      " (only version 1 is read";
    if (r.header_.version == 0) msg += "; version 0 is the legacy ssl-logtools format";
    msg += ")";
    return Error::of(ErrorCode::kUnsupported, path, kMagic.size(), msg);
  }
  r.head_ += kFileHeaderSize;
  r.pos_ = kFileHeaderSize;
  return r;
}

bool LogReader::fill(std::size_t n) {
  if (tail_ - head_ >= n) return true;
  if (head_ > 0) {
    std::memmove(buf_.data(), buf_.data() + head_, tail_ - head_);
    tail_ -= head_;
    head_ = 0;
  }
  if (buf_.size() < n) buf_.resize(n);
  while (tail_ < n) {
    // Read as much as fits, so that small records are served from memory.
    const std::size_t got = src_->read(buf_.data() + tail_, buf_.size() - tail_);
    if (got == 0) return false;
    tail_ += got;
  }
  return true;
}

Error LogReader::stream_error(std::uint64_t offset, std::string message, Severity severity) const {
  if (header_.compression == Compression::kGzip) message += " [offset in the decompressed stream]";
  Error e{path_, offset, std::move(message)};
  e.severity = severity;
  e.code = ErrorCode::kDamaged;
  return e;
}

void LogReader::start_segment(SegmentStart s) {
  s.segment = ++segment_;
  if (segment_starts_.size() == kMaxSegmentStarts) segment_starts_.erase(segment_starts_.begin());
  segment_starts_.push_back(s);
}

bool LogReader::skip_repeated_header() {
  const std::uint64_t at = pos_;
  if (!fill(kFileHeaderSize)) {
    ended_ = true;
    problem_ = src_->error()
                   ? *src_->error()
                   : stream_error(at, "truncated SSL_LOG_FILE header of a concatenated log",
                                  Severity::kWarning);
    return false;
  }
  const auto version = static_cast<std::int32_t>(load_be32(buf_.data() + head_ + kMagic.size()));
  if (version != kSupportedVersion) {
    ended_ = true;
    problem_ = stream_error(
        at, "a second SSL_LOG_FILE header (a concatenated log) has unsupported version " +
                std::to_string(version) + "; reading stops here");
    problem_->code = ErrorCode::kUnsupported;
    return false;
  }
  head_ += kFileHeaderSize;
  pos_ += kFileHeaderSize;
  header_pending_ = true;
  return true;
}

std::optional<RecordView> LogReader::next() {
  if (ended_) return std::nullopt;
  // Two logs concatenated (plain, or as gzip members): the second one's file header lies
  // where a record header is expected. Read as a record it would have type 1179208773.
  while (fill(kMagic.size()) &&
         std::memcmp(buf_.data() + head_, kMagic.data(), kMagic.size()) == 0) {
    if (!skip_repeated_header()) return std::nullopt;
  }
  if (!fill(kRecordHeaderSize)) {
    ended_ = true;
    const std::size_t have = tail_ - head_;
    if (src_->error()) {
      problem_ = *src_->error();
    } else if (have > 0) {
      problem_ = stream_error(pos_,
                              "truncated last record: " + std::to_string(have) + " of " +
                                  std::to_string(kRecordHeaderSize) +
                                  " header bytes (the recorder was probably stopped)",
                              Severity::kWarning);
    }
    return std::nullopt;
  }
  const std::uint8_t* h = buf_.data() + head_;
  RecordView rec;
  rec.timestamp = Timestamp::from_ns(static_cast<std::int64_t>(load_be64(h)));
  rec.type = static_cast<std::int32_t>(load_be32(h + 8));
  const std::int32_t size = static_cast<std::int32_t>(load_be32(h + 12));
  rec.offset = pos_;
  if (size < 0 || size > kMaxRecordSize) {
    ended_ = true;
    problem_ = stream_error(pos_, "corrupt record header: payload size " + std::to_string(size) +
                                      " is " + (size < 0 ? "negative" : "over the 16 MiB bound") +
                                      " (type " + std::to_string(rec.type) + ")");
    return std::nullopt;
  }
  const std::size_t total = kRecordHeaderSize + static_cast<std::size_t>(size);
  if (!fill(total)) {
    ended_ = true;
    const std::size_t have = tail_ - head_ - kRecordHeaderSize;
    if (src_->error()) {
      problem_ = *src_->error();
    } else {
      problem_ =
          stream_error(pos_,
                       "truncated last record: payload has " + std::to_string(have) + " of " +
                           std::to_string(size) + " bytes (the recorder was probably stopped)",
                       Severity::kWarning);
    }
    return std::nullopt;
  }
  rec.payload = std::span<const std::uint8_t>(buf_.data() + head_ + kRecordHeaderSize,
                                              static_cast<std::size_t>(size));
  if (auto jump = segments_.observe(rec.timestamp, rec.type, header_pending_)) {
    start_segment(SegmentStart{0, pos_, header_pending_, *jump});
  }
  header_pending_ = false;
  rec.segment = segment_;
  head_ += total;
  pos_ += total;
  return rec;
}

Status LogReader::seek(std::uint64_t offset) {
  if (header_.compression != Compression::kNone) {
    return Error{path_, offset, "random access needs an uncompressed log"};
  }
  if (offset < kFileHeaderSize || !src_->seek(offset)) {
    return Error{path_, offset, "cannot seek to this offset"};
  }
  head_ = tail_ = 0;
  pos_ = offset;
  problem_.reset();
  ended_ = false;
  segments_.reset();  // random access: no segment detection across a seek
  header_pending_ = false;
  return Status::Ok();
}

}  // namespace skillscope::log
