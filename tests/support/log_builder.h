// Builds SSL logs byte by byte for tests, including deliberately broken ones.
#pragma once

#include <google/protobuf/message_lite.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "core/log/log_format.h"

namespace skillscope::testing {

class LogBuilder {
 public:
  // Starts with a valid version 1 header unless told otherwise.
  explicit LogBuilder(bool with_header = true);

  LogBuilder& header(std::string_view magic = log::kMagic, std::int32_t version = 1);
  LogBuilder& record(std::int64_t ts_ns, std::int32_t type, std::string_view payload);
  LogBuilder& record(std::int64_t ts_ns, log::MessageType type,
                     const google::protobuf::MessageLite& m);
  // A record header claiming `size` bytes, without the payload.
  LogBuilder& record_header(std::int64_t ts_ns, std::int32_t type, std::int32_t size);
  LogBuilder& raw(std::string_view bytes);

  const std::string& bytes() const { return bytes_; }
  std::size_t size() const { return bytes_.size(); }

  // Writes the bytes to `path` as they are, or gzip-compressed; returns `path`.
  std::string write(const std::string& path) const;
  std::string write_gzip(const std::string& path, int level = 6) const;

 private:
  std::string bytes_;
};

// Gzip of `data` as one member (level 1-9).
std::string gzip_bytes(std::string_view data, int level = 6);
std::string read_file(const std::string& path);
void write_file(const std::string& path, std::string_view data);

}  // namespace skillscope::testing
