// Turns log records, one at a time, into WorldFrames (fused vision or tracker frames).
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "core/log/log_reader.h"
#include "core/log/message_decoder.h"
#include "core/world/proto_translation.h"
#include "core/world/referee_tracker.h"
#include "core/world/vision_fusion.h"
#include "core/world/world_frame.h"
#include "core/world/world_options.h"

namespace skillscope::world {

struct WorldStats {
  std::uint64_t records = 0;
  std::uint64_t frames = 0;
  std::uint64_t decode_errors = 0;
  std::uint32_t segments = 1;  // log segments met (see log::RecordView::segment)
  std::uint64_t tracker_frames_used = 0;
  std::uint64_t tracker_frames_skipped = 0;  // other sources
  FusionCounters fusion;
};

class WorldBuilder {
 public:
  // `source` names the log in problem reports.
  explicit WorldBuilder(WorldOptions options, std::string source = {});
  ~WorldBuilder();
  WorldBuilder(WorldBuilder&&) noexcept;
  WorldBuilder& operator=(WorldBuilder&&) noexcept;

  // Feeds one record; frames it completes become available through pop().
  void add(const log::RecordView& record);
  // End of input: fuses the open camera cycle; reports a tracked mode without frames.
  void finish();
  // The oldest frame not yet taken, if any.
  std::optional<WorldFrame> pop();
  // The same into `out`, false when there is none. The builder keeps out's previous
  // buffers for a later frame, so a caller that reuses one frame allocates nothing.
  bool pop(WorldFrame& out);
  const WorldStats& stats() const { return stats_; }
  const FieldGeometry& field() const { return field_; }

 private:
  void on_vision(const SSL_DetectionFrame& detection, const log::RecordView& record, bool legacy);
  // A geometry packet's field; a change of size after the first is a warning.
  void set_field(const FieldGeometry& field);
  void on_referee(const Referee& referee, const log::RecordView& record);
  void on_tracker(const TrackerWrapperPacket& packet, const log::RecordView& record);
  // Moves the step's robots into the frame (the step gets the frame slot's old buffer).
  void emit(FusedStep& step);
  // Makes frames available to pop(): at once without smoothing; with a smoothing lag, the
  // frames that lie that far behind the newest (all of them at the end or a new segment),
  // their ball smoothed first.
  void release(bool all);
  void apply_pending_referee();
  void problem(std::optional<std::uint64_t> offset, std::string message, Severity severity);
  // A new log segment: fuses what is open, then starts with fresh filters and referee state.
  void start_segment(const log::RecordView& record);
  std::unique_ptr<VisionFusion> make_fusion() const;

  struct Sink {
    std::function<void(const Error&)> callback;
    std::string source;
    std::uint64_t vision_warnings = 0;
  };

  WorldOptions options_;
  std::string source_;
  std::unique_ptr<log::MessageDecoder> decoder_;
  std::shared_ptr<Sink> sink_;
  std::unique_ptr<VisionFusion> fusion_;
  RefereeTracker referee_;
  std::deque<std::pair<RefereeMessage, Timestamp>> pending_referee_;  // arrived mid-cycle
  FieldGeometry field_;
  bool field_chosen_ = false;
  bool geometry_seen_ = false;               // a geometry packet set field_
  std::optional<std::string> tracker_uuid_;  // the tracker followed in kTracked mode
  std::vector<std::string> ignored_trackers_;
  // Frames not yet taken: a ring (rarely more than one) whose slots are reused.
  std::vector<WorldFrame> ready_;
  std::size_t ready_head_ = 0, ready_count_ = 0;
  std::size_t released_ = 0;  // the first released_ frames of the ring can be popped
  std::vector<std::optional<int>> ready_track_;  // per slot: the ball track of its frame
  FusedStep step_;                               // reused for every fused cycle
  std::uint64_t next_index_ = 0;
  std::uint64_t current_offset_ = 0;
  std::uint32_t segment_ = 0;
  FusionCounters carried_counters_;  // of the fusions of earlier segments
  WorldStats stats_;
};

}  // namespace skillscope::world
