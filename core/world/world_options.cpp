#include "core/world/world_options.h"

namespace skillscope::world {

Status parse_world_source(std::string_view text, WorldOptions& options) {
  if (text == "fused") {
    options.source = WorldSource::kFused;
    options.tracker_source.clear();
    return Status::Ok();
  }
  constexpr std::string_view kTracked = "tracked";
  if (text.substr(0, kTracked.size()) == kTracked &&
      (text.size() == kTracked.size() || text[kTracked.size()] == ':')) {
    options.source = WorldSource::kTracked;
    options.tracker_source =
        std::string(text.size() > kTracked.size() ? text.substr(kTracked.size() + 1) : "");
    return Status::Ok();
  }
  return Error::of(ErrorCode::kInvalidArgument, "world source", std::nullopt,
                   "expected fused, tracked or tracked:SOURCE, got \"" + std::string(text) + "\"");
}

}  // namespace skillscope::world
