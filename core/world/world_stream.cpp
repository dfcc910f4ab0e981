#include "core/world/world_stream.h"

namespace skillscope::world {

Result<WorldStream> WorldStream::open(const std::string& path, WorldOptions options) {
  auto reader = log::LogReader::open(path);
  if (!reader) return reader.error();
  return WorldStream(std::move(reader).value(), std::move(options));
}

WorldStream::WorldStream(log::LogReader reader, WorldOptions options)
    : reader_(std::move(reader)), options_(options), builder_(std::move(options), reader_.path()) {}

std::optional<WorldFrame> WorldStream::next() {
  WorldFrame frame;
  if (!next(frame)) return std::nullopt;
  return frame;
}

bool WorldStream::next(WorldFrame& out) {
  while (!past_window_) {
    if (builder_.pop(out)) {
      const double t = first_ ? (out.time - *first_).to_seconds() : 0.0;
      if (options_.to_s && t > *options_.to_s) {
        past_window_ = true;
        return false;
      }
      if (t < options_.from_s) continue;
      return true;
    }
    if (finished_) return false;
    if (auto record = reader_.next()) {
      if (!first_) first_ = record->timestamp;
      builder_.add(*record);
    } else {
      if (reader_.problem() && options_.on_problem) options_.on_problem(*reader_.problem());
      builder_.finish();
      finished_ = true;
    }
  }
  return false;
}

}  // namespace skillscope::world
