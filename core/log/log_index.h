// The SSL_INDEX_2021 trailer (ssl-protocol.md section 6): read it, build it, write it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace skillscope::log {

struct LogIndex {
  std::vector<std::uint64_t> offsets;  // absolute offsets of the data records, first is 16
  std::uint64_t trailer_offset = 0;    // where the type 6 record starts
};

// Reads the trailer of an uncompressed log without scanning it. nullopt when the file
// has no trailer (or is compressed); an error when a trailer is present but damaged.
Result<std::optional<LogIndex>> read_index(const std::string& path);

// Payload of a type 6 record listing `offsets`, for a trailer starting at `trailer_offset`.
std::vector<std::uint8_t> encode_index_payload(const std::vector<std::uint64_t>& offsets);

struct IndexReport {
  std::uint64_t records = 0;
  std::optional<Error> input_problem;  // what ended reading early, if anything
};

// Copies every record of `in` (plain or gzip) except an old trailer to an uncompressed
// `out` and appends a fresh trailer.
Result<IndexReport> write_indexed_copy(const std::string& in, const std::string& out);

}  // namespace skillscope::log
