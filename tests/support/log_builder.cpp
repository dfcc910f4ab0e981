#include "tests/support/log_builder.h"

#include <zlib.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace skillscope::testing {
namespace {
void put_be32(std::string& s, std::uint32_t v) {
  std::uint8_t b[4];
  log::store_be32(b, v);
  s.append(reinterpret_cast<const char*>(b), 4);
}
void put_be64(std::string& s, std::uint64_t v) {
  std::uint8_t b[8];
  log::store_be64(b, v);
  s.append(reinterpret_cast<const char*>(b), 8);
}
}  // namespace

LogBuilder::LogBuilder(bool with_header) {
  if (with_header) header();
}

LogBuilder& LogBuilder::header(std::string_view magic, std::int32_t version) {
  bytes_.append(magic);
  put_be32(bytes_, static_cast<std::uint32_t>(version));
  return *this;
}

LogBuilder& LogBuilder::record_header(std::int64_t ts_ns, std::int32_t type, std::int32_t size) {
  put_be64(bytes_, static_cast<std::uint64_t>(ts_ns));
  put_be32(bytes_, static_cast<std::uint32_t>(type));
  put_be32(bytes_, static_cast<std::uint32_t>(size));
  return *this;
}

LogBuilder& LogBuilder::record(std::int64_t ts_ns, std::int32_t type, std::string_view payload) {
  record_header(ts_ns, type, static_cast<std::int32_t>(payload.size()));
  bytes_.append(payload);
  return *this;
}

LogBuilder& LogBuilder::record(std::int64_t ts_ns, log::MessageType type,
                               const google::protobuf::MessageLite& m) {
  return record(ts_ns, static_cast<std::int32_t>(type), m.SerializeAsString());
}

LogBuilder& LogBuilder::raw(std::string_view bytes) {
  bytes_.append(bytes);
  return *this;
}

std::string LogBuilder::write(const std::string& path) const {
  write_file(path, bytes_);
  return path;
}

std::string LogBuilder::write_gzip(const std::string& path, int level) const {
  write_file(path, gzip_bytes(bytes_, level));
  return path;
}

std::string gzip_bytes(std::string_view data, int level) {
  z_stream zs{};
  if (deflateInit2(&zs, level, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw std::runtime_error("deflateInit2 failed");
  }
  std::string out(deflateBound(&zs, static_cast<uLong>(data.size())), '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = static_cast<uInt>(data.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&zs, Z_FINISH);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  if (rc != Z_STREAM_END) throw std::runtime_error("deflate failed");
  return out;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void write_file(const std::string& path, std::string_view data) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(data.data(), static_cast<std::streamsize>(data.size()));
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace skillscope::testing
