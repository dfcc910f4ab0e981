// Writer of SSL_LOG_FILE version 1 logs, plain or gzip.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>

#include "core/common/result.h"
#include "core/common/time.h"
#include "core/log/byte_source.h"
#include "core/log/log_reader.h"

namespace skillscope::log {

class LogWriter {
 public:
  // Creates (or truncates) `path` and writes the file header.
  static Result<LogWriter> create(const std::string& path, Compression compression,
                                  int gzip_level = 6);

  LogWriter(LogWriter&&) noexcept;
  LogWriter& operator=(LogWriter&&) noexcept;
  ~LogWriter();  // closes; call close() to see errors

  Status write(Timestamp timestamp, std::int32_t type, std::span<const std::uint8_t> payload);
  Status write(const RecordView& record) {
    return write(record.timestamp, record.type, record.payload);
  }
  // Hands everything written so far to the operating system (a gzip log is sync-flushed,
  // so a reader decodes every record up to here): a recorder calls it every so often so
  // that a crash loses only what came after.
  Status flush();
  // Flushes and closes the file; further writes fail.
  Status close();

  // Decompressed offset at which the next record will start.
  std::uint64_t position() const { return pos_; }
  const std::string& path() const { return path_; }

 private:
  struct Sink;
  LogWriter() = default;
  Status put(const void* data, std::size_t n);

  std::string path_;
  std::unique_ptr<Sink> sink_;
  std::uint64_t pos_ = 0;
};

}  // namespace skillscope::log
