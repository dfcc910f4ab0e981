// The league's three network feeds and the log record type each becomes: what a recorder
// writes for a packet, and what a player sends a record on.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace skillscope::live {

enum class Stream { kVision, kReferee, kTracker };
inline constexpr std::array<Stream, 3> kStreams = {Stream::kVision, Stream::kReferee,
                                                   Stream::kTracker};

// "vision", "referee", "tracker".
std::string_view stream_name(Stream s);
// The record type a packet of `s` is logged as, as ssl-log-recorder does: SSL_VISION_2014,
// SSL_REFBOX_2013, SSL_VISION_TRACKER_2020.
std::int32_t record_type(Stream s);
// The feed a log record is played on: vision (types 2 and 4), referee (3), tracker (5);
// nullopt for the types no feed carries (blank, unknown, the index trailer).
std::optional<Stream> stream_of(std::int32_t record_type);

}  // namespace skillscope::live
