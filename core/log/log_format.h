// SSL_LOG_FILE container constants (ssl-protocol.md section 1) and byte-order helpers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace skillscope::log {

inline constexpr std::string_view kMagic = "SSL_LOG_FILE";
inline constexpr std::int32_t kSupportedVersion = 1;
inline constexpr std::size_t kFileHeaderSize = 16;    // magic + int32 version
inline constexpr std::size_t kRecordHeaderSize = 16;  // int64 ts + int32 type + int32 size
// A record larger than this is treated as corruption, never allocated.
inline constexpr std::int64_t kMaxRecordSize = 16 * 1024 * 1024;
inline constexpr std::string_view kIndexMarker = "INDEXED";
// A record stamped more than this before the latest receive time so far starts a new
// segment (a log concatenated with another, a recorder restarted with its clock set back):
// smaller steps back are jitter or reordering between sources and stay in the segment.
inline constexpr std::int64_t kSegmentBackwardJumpNs = 5'000'000'000;

enum class MessageType : std::int32_t {
  kBlank = 0,
  kUnknown = 1,
  kVision2010 = 2,
  kRefbox2013 = 3,
  kVision2014 = 4,
  kVisionTracker2020 = 5,
  kIndex2021 = 6,
};
inline constexpr int kMessageTypeCount = 7;

// Stable lower-case name ("vision_2014"); "type_N" for values outside the table.
std::string_view message_type_name(std::int32_t type);
std::optional<std::int32_t> message_type_from_name(std::string_view name);

inline std::uint32_t load_be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}
inline std::uint64_t load_be64(const std::uint8_t* p) {
  return (std::uint64_t{load_be32(p)} << 32) | load_be32(p + 4);
}
inline void store_be32(std::uint8_t* p, std::uint32_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 24);
  p[1] = static_cast<std::uint8_t>(v >> 16);
  p[2] = static_cast<std::uint8_t>(v >> 8);
  p[3] = static_cast<std::uint8_t>(v);
}
inline void store_be64(std::uint8_t* p, std::uint64_t v) {
  store_be32(p, static_cast<std::uint32_t>(v >> 32));
  store_be32(p + 4, static_cast<std::uint32_t>(v));
}

}  // namespace skillscope::log
