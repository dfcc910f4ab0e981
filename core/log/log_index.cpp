#include "core/log/log_index.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/log/log_format.h"
#include "core/log/log_reader.h"
#include "core/log/log_writer.h"
#include "core/log/posix_file.h"

namespace skillscope::log {
Result<std::optional<LogIndex>> read_index(const std::string& path) {
  PosixFile fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.fd() < 0)
    return Error{path, std::nullopt, std::string("cannot open: ") + std::strerror(errno)};
  struct stat st {};
  if (::fstat(fd.fd(), &st) != 0 || S_ISDIR(st.st_mode)) {
    return Error{path, std::nullopt, "not a regular file"};
  }
  const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
  constexpr std::uint64_t kTail = 8 + kIndexMarker.size();
  if (size < kFileHeaderSize + kRecordHeaderSize + kTail) return std::optional<LogIndex>{};
  std::uint8_t tail[kTail];
  if (!fd.pread_full(tail, kTail, size - kTail)) return Error{path, size - kTail, "read failed"};
  if (std::memcmp(tail + 8, kIndexMarker.data(), kIndexMarker.size()) != 0) {
    return std::optional<LogIndex>{};
  }
  const std::uint64_t back = load_be64(tail);
  if (back > size - kFileHeaderSize || back < kRecordHeaderSize + kTail) {
    return Error{path, size - kTail,
                 "index trailer has an impossible length " + std::to_string(back)};
  }
  const std::uint64_t start = size - back;
  std::uint8_t h[kRecordHeaderSize];
  if (!fd.pread_full(h, sizeof h, start)) return Error{path, start, "read failed"};
  const auto type = static_cast<std::int32_t>(load_be32(h + 8));
  const auto psize = static_cast<std::int64_t>(static_cast<std::int32_t>(load_be32(h + 12)));
  if (type != static_cast<std::int32_t>(MessageType::kIndex2021) ||
      psize != static_cast<std::int64_t>(back - kRecordHeaderSize) || (psize - 15) % 8 != 0) {
    return Error{path, start,
                 "index trailer does not match its record header (type " + std::to_string(type) +
                     ", size " + std::to_string(psize) + ")"};
  }
  const std::size_t n = static_cast<std::size_t>((psize - 15) / 8);
  std::vector<std::uint8_t> raw(n * 8);
  if (n > 0 && !fd.pread_full(raw.data(), raw.size(), start + kRecordHeaderSize)) {
    return Error{path, start, "read failed"};
  }
  LogIndex idx;
  idx.trailer_offset = start;
  idx.offsets.resize(n);
  std::uint64_t prev = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t off = load_be64(raw.data() + 8 * i);
    if (off < kFileHeaderSize || off >= start || (i > 0 && off <= prev)) {
      return Error{path, start + kRecordHeaderSize + 8 * i,
                   "index entry " + std::to_string(i) + " holds an impossible offset " +
                       std::to_string(off)};
    }
    idx.offsets[i] = prev = off;
  }
  return std::optional<LogIndex>(std::move(idx));
}

std::vector<std::uint8_t> encode_index_payload(const std::vector<std::uint64_t>& offsets) {
  std::vector<std::uint8_t> p(offsets.size() * 8 + 8 + kIndexMarker.size());
  for (std::size_t i = 0; i < offsets.size(); ++i) store_be64(p.data() + 8 * i, offsets[i]);
  store_be64(p.data() + 8 * offsets.size(), kRecordHeaderSize + p.size());
  std::memcpy(p.data() + 8 * offsets.size() + 8, kIndexMarker.data(), kIndexMarker.size());
  return p;
}

Result<IndexReport> write_indexed_copy(const std::string& in, const std::string& out) {
  auto reader = LogReader::open(in);
  if (!reader) return reader.error();
  auto writer = LogWriter::create(out, Compression::kNone);
  if (!writer) return writer.error();
  std::vector<std::uint64_t> offsets;
  IndexReport report;
  while (auto rec = reader->next()) {
    if (rec->type == static_cast<std::int32_t>(MessageType::kIndex2021)) continue;
    offsets.push_back(writer->position());
    if (auto s = writer->write(*rec); !s) return s.error();
  }
  report.input_problem = reader->problem();
  report.records = offsets.size();
  const auto payload = encode_index_payload(offsets);
  if (auto s = writer->write(Timestamp::from_ns(0),
                             static_cast<std::int32_t>(MessageType::kIndex2021), payload);
      !s) {
    return s.error();
  }
  if (auto s = writer->close(); !s) return s.error();
  return report;
}

}  // namespace skillscope::log
