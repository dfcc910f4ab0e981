#include "analyzers/live/streams.h"

#include "core/log/log_format.h"

namespace skillscope::live {

std::string_view stream_name(Stream s) {
  switch (s) {
    case Stream::kVision: return "vision";
    case Stream::kReferee: return "referee";
    case Stream::kTracker: return "tracker";
  }
  return "?";
}

std::int32_t record_type(Stream s) {
  using log::MessageType;
  switch (s) {
    case Stream::kVision: return static_cast<std::int32_t>(MessageType::kVision2014);
    case Stream::kReferee: return static_cast<std::int32_t>(MessageType::kRefbox2013);
    case Stream::kTracker: return static_cast<std::int32_t>(MessageType::kVisionTracker2020);
  }
  return static_cast<std::int32_t>(MessageType::kUnknown);
}

std::optional<Stream> stream_of(std::int32_t type) {
  using log::MessageType;
  switch (static_cast<MessageType>(type)) {
    case MessageType::kVision2010:
    case MessageType::kVision2014: return Stream::kVision;
    case MessageType::kRefbox2013: return Stream::kReferee;
    case MessageType::kVisionTracker2020: return Stream::kTracker;
    default: return std::nullopt;
  }
}

}  // namespace skillscope::live
