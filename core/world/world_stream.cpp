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
  while (!past_window_) {
    if (auto frame = builder_.pop()) {
      const double t = first_ ? (frame->time - *first_).to_seconds() : 0.0;
      if (options_.to_s && t > *options_.to_s) {
        past_window_ = true;
        return std::nullopt;
      }
      if (t < options_.from_s) continue;
      return frame;
    }
    if (finished_) return std::nullopt;
    if (auto record = reader_.next()) {
      if (!first_) first_ = record->timestamp;
      builder_.add(*record);
    } else {
      if (reader_.problem() && options_.on_problem) options_.on_problem(*reader_.problem());
      builder_.finish();
      finished_ = true;
    }
  }
  return std::nullopt;
}

}  // namespace skillscope::world
