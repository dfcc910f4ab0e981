#include "core/log/log_format.h"

#include <array>
#include <string>

namespace skillscope::log {
namespace {
constexpr std::array<std::string_view, kMessageTypeCount> kNames = {
    "blank",     "unknown", "vision_2010", "refbox_2013", "vision_2014", "vision_tracker_2020",
    "index_2021"};
}

std::string_view message_type_name(std::int32_t type) {
  if (type >= 0 && type < kMessageTypeCount) return kNames[static_cast<std::size_t>(type)];
  static thread_local std::string other;
  other = "type_" + std::to_string(type);
  return other;
}

std::optional<std::int32_t> message_type_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<std::int32_t>(i);
  return std::nullopt;
}

}  // namespace skillscope::log
