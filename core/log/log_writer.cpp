#include "core/log/log_writer.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/log/log_format.h"

namespace skillscope::log {

struct LogWriter::Sink {
  std::FILE* plain = nullptr;
  gzFile gz = nullptr;

  ~Sink() {
    if (plain) std::fclose(plain);
    if (gz) gzclose(gz);
  }
};

LogWriter::LogWriter(LogWriter&&) noexcept = default;
LogWriter& LogWriter::operator=(LogWriter&&) noexcept = default;
LogWriter::~LogWriter() = default;

Result<LogWriter> LogWriter::create(const std::string& path, Compression compression,
                                    int gzip_level) {
  LogWriter w;
  w.path_ = path;
  w.sink_ = std::make_unique<Sink>();
  if (compression == Compression::kGzip) {
    const std::string mode = "wb" + std::to_string(std::clamp(gzip_level, 1, 9));
    w.sink_->gz = gzopen(path.c_str(), mode.c_str());
    if (!w.sink_->gz)
      return Error::of(ErrorCode::kIo, path, std::nullopt,
                       std::string("cannot create: ") + std::strerror(errno));
    gzbuffer(w.sink_->gz, 1 << 18);
  } else {
    w.sink_->plain = std::fopen(path.c_str(), "wb");
    if (!w.sink_->plain)
      return Error::of(ErrorCode::kIo, path, std::nullopt,
                       std::string("cannot create: ") + std::strerror(errno));
    std::setvbuf(w.sink_->plain, nullptr, _IOFBF, 1 << 18);
  }
  std::uint8_t header[kFileHeaderSize];
  std::memcpy(header, kMagic.data(), kMagic.size());
  store_be32(header + kMagic.size(), kSupportedVersion);
  if (auto s = w.put(header, sizeof header); !s) return s.error();
  return w;
}

Status LogWriter::put(const void* data, std::size_t n) {
  if (!sink_ || (!sink_->plain && !sink_->gz)) return Error{path_, pos_, "write after close"};
  bool ok;
  if (sink_->gz) {
    ok = n == 0 || gzwrite(sink_->gz, data, static_cast<unsigned>(n)) == static_cast<int>(n);
  } else {
    ok = std::fwrite(data, 1, n, sink_->plain) == n;
  }
  if (!ok)
    return Error::of(ErrorCode::kIo, path_, pos_,
                     std::string("write failed: ") + std::strerror(errno));
  pos_ += n;
  return Status::Ok();
}

Status LogWriter::write(Timestamp timestamp, std::int32_t type,
                        std::span<const std::uint8_t> payload) {
  if (payload.size() > static_cast<std::size_t>(kMaxRecordSize)) {
    return Error{
        path_, pos_,
        "record payload of " + std::to_string(payload.size()) + " bytes is over the 16 MiB bound"};
  }
  std::uint8_t h[kRecordHeaderSize];
  store_be64(h, static_cast<std::uint64_t>(timestamp.ns()));
  store_be32(h + 8, static_cast<std::uint32_t>(type));
  store_be32(h + 12, static_cast<std::uint32_t>(payload.size()));
  if (auto s = put(h, sizeof h); !s) return s;
  return put(payload.data(), payload.size());
}

Status LogWriter::flush() {
  if (!sink_ || (!sink_->plain && !sink_->gz)) return Error{path_, pos_, "flush after close"};
  const bool ok =
      sink_->gz ? gzflush(sink_->gz, Z_SYNC_FLUSH) == Z_OK : std::fflush(sink_->plain) == 0;
  if (!ok)
    return Error::of(ErrorCode::kIo, path_, pos_,
                     std::string("flush failed: ") + std::strerror(errno));
  return Status::Ok();
}

Status LogWriter::close() {
  if (!sink_) return Status::Ok();
  bool ok = true;
  if (sink_->gz) {
    ok = gzclose(sink_->gz) == Z_OK;
    sink_->gz = nullptr;
  }
  if (sink_->plain) {
    ok = std::fclose(sink_->plain) == 0;
    sink_->plain = nullptr;
  }
  sink_.reset();
  if (!ok)
    return Error::of(ErrorCode::kIo, path_, pos_,
                     std::string("close failed: ") + std::strerror(errno));
  return Status::Ok();
}

}  // namespace skillscope::log
