// Sequential byte streams over a log file: plain, or gzip inflated on a second thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/common/result.h"

namespace skillscope::log {

enum class Compression { kNone, kGzip };

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // Reads up to n bytes; returns fewer only at the end of the stream or on an error
  // (then error() says what happened). Returns 0 at the end.
  virtual std::size_t read(std::uint8_t* dst, std::size_t n) = 0;
  // The fault that ended the stream early, if any.
  virtual const std::optional<Error>& error() const = 0;
  virtual Compression compression() const = 0;
  // Repositions an uncompressed source at a byte offset; false where that is impossible.
  virtual bool seek(std::uint64_t offset) = 0;
  // Bytes consumed from the file so far (compressed bytes for gzip).
  virtual std::uint64_t file_bytes_consumed() const = 0;
};

// Opens `path` and detects gzip from its first two bytes (0x1f 0x8b), not from its name.
// Fails with a clear message on a missing file, a directory or an unreadable file.
Result<std::unique_ptr<ByteSource>> open_byte_source(const std::string& path);

// True when this build inflates with ISA-L (otherwise zlib).
bool gzip_uses_isal();

}  // namespace skillscope::log
