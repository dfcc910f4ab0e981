#include "core/world/world_builder.h"

#include <algorithm>
#include <cstdio>
#include <variant>

#include "core/common/overloaded.h"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_legacy_wrapper.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "ssl_vision_wrapper_tracked.pb.h"

namespace skillscope::world {
namespace {
constexpr std::size_t kMaxPendingReferee = 64;
constexpr std::uint64_t kMaxVisionWarnings = 50;
// Undecodable payloads reported one by one; the rest are counted in one line at the end,
// so that a log of well-framed garbage gives a few lines, not one per record.
constexpr std::uint64_t kMaxReportedDecodeErrors = 10;

FusionCounters plus(FusionCounters a, const FusionCounters& b) {
  a.camera_frames += b.camera_frames;
  a.duplicates += b.duplicates;
  a.late += b.late;
  a.resets += b.resets;
  a.bad_detections += b.bad_detections;
  a.duplicate_ids += b.duplicate_ids;
  a.bad_frames += b.bad_frames;
  return a;
}
}  // namespace

WorldBuilder::WorldBuilder(WorldOptions options, std::string source)
    : options_(std::move(options)),
      source_(std::move(source)),
      decoder_(std::make_unique<log::MessageDecoder>()),
      sink_(std::make_shared<Sink>(Sink{options_.on_problem, source_, 0})) {
  fusion_ = make_fusion();
  if (options_.default_field) {
    field_ = *options_.default_field;
    field_chosen_ = true;
  } else {
    field_ = FieldGeometry::division_a();
  }
}

std::unique_ptr<VisionFusion> WorldBuilder::make_fusion() const {
  // The callback holds the sink, not `this`, so that the builder stays movable.
  return std::make_unique<VisionFusion>(
      options_.fusion, [sink = sink_](const CameraFrame& f, std::string message) {
        const std::uint64_t n = ++sink->vision_warnings;
        if (!sink->callback || n > kMaxVisionWarnings) return;
        if (n == kMaxVisionWarnings) message += " (further vision warnings are only counted)";
        sink->callback(Error{sink->source, f.offset, std::move(message), Severity::kWarning});
      });
}

void WorldBuilder::start_segment(const log::RecordView& record) {
  if (fusion_->flush(step_)) emit(step_);
  release(true);  // smoothed by the filters of the segment they belong to
  apply_pending_referee();
  const FusionCounters before = fusion_->counters();
  segment_ = record.segment;
  ++stats_.segments;
  fusion_ = make_fusion();
  carried_counters_ = plus(carried_counters_, before);
  referee_ = RefereeTracker();
  tracker_uuid_.reset();
  problem(record.offset,
          "log segment " + std::to_string(segment_ + 1) +
              " starts here (a concatenated log or a clock set back): filters and referee state "
              "restart",
          Severity::kWarning);
}

WorldBuilder::~WorldBuilder() = default;
WorldBuilder::WorldBuilder(WorldBuilder&&) noexcept = default;
WorldBuilder& WorldBuilder::operator=(WorldBuilder&&) noexcept = default;

void WorldBuilder::problem(std::optional<std::uint64_t> offset, std::string message,
                           Severity severity) {
  if (options_.on_problem)
    options_.on_problem(Error{source_, offset, std::move(message), severity});
}

void WorldBuilder::add(const log::RecordView& record) {
  ++stats_.records;
  current_offset_ = record.offset;
  if (record.segment != segment_) start_segment(record);
  auto decoded = decoder_->decode(record, source_);
  if (!decoded) {
    if (++stats_.decode_errors <= kMaxReportedDecodeErrors && options_.on_problem) {
      Error e = decoded.error();
      if (stats_.decode_errors == kMaxReportedDecodeErrors)
        e.message += " (further undecodable payloads are only counted)";
      options_.on_problem(e);
    }
    return;
  }
  std::visit(Overloaded{
                 [](std::monostate) {},
                 [&](const SSL_WrapperPacket* w) {
                   if (w->has_geometry()) set_field(translate_geometry(w->geometry().field()));
                   if (w->has_detection()) on_vision(w->detection(), record, false);
                 },
                 [&](const RoboCup2014Legacy::Wrapper::SSL_WrapperPacket* w) {
                   if (w->has_geometry())
                     set_field(translate_legacy_geometry(w->geometry().field()));
                   if (w->has_detection()) on_vision(w->detection(), record, true);
                 },
                 [&](const Referee* r) { on_referee(*r, record); },
                 [&](const TrackerWrapperPacket* t) { on_tracker(*t, record); },
             },
             decoded.value());
}

void WorldBuilder::set_field(const FieldGeometry& field) {
  // A field that changes size in the middle of a log is kept (the newest geometry wins) but
  // said: positions before and after it are on different fields.
  if (geometry_seen_ && (field.length != field_.length || field.width != field_.width)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the field changed size from %.3f x %.3f m to %.3f x %.3f m",
                  field_.length, field_.width, field.length, field.width);
    problem(current_offset_, buf, Severity::kWarning);
  }
  field_ = field;
  field_chosen_ = true;
  geometry_seen_ = true;
}

void WorldBuilder::on_vision(const SSL_DetectionFrame& detection, const log::RecordView& record,
                             bool legacy) {
  if (!field_chosen_) {
    field_ = legacy ? FieldGeometry::division_a_2015() : FieldGeometry::division_a();
    field_chosen_ = true;
  }
  if (options_.source != WorldSource::kFused) return;
  CameraFrame& frame = fusion_->staging();
  translate_detection(detection, options_.fusion.min_confidence, frame);
  frame.received = record.timestamp;
  frame.offset = record.offset;
  if (fusion_->add_staged(step_)) emit(step_);
  // Referee messages that came before this packet belong to the cycle it opened or joined.
  apply_pending_referee();
}

void WorldBuilder::apply_pending_referee() {
  if (pending_referee_.empty()) return;
  for (const auto& [message, received] : pending_referee_) referee_.apply(message, received);
  pending_referee_.clear();
}

void WorldBuilder::on_referee(const Referee& referee, const log::RecordView& record) {
  RefereeMessage m = translate_referee(referee);
  if (options_.source == WorldSource::kFused && fusion_->has_open_cycle()) {
    // The open cycle's frame must not see a message that arrived after its last packet.
    pending_referee_.emplace_back(std::move(m), record.timestamp);
    if (pending_referee_.size() > kMaxPendingReferee) {
      referee_.apply(pending_referee_.front().first, pending_referee_.front().second);
      pending_referee_.pop_front();
    }
  } else {
    referee_.apply(m, record.timestamp);
  }
}

void WorldBuilder::on_tracker(const TrackerWrapperPacket& packet, const log::RecordView& record) {
  if (options_.source != WorldSource::kTracked || !packet.has_tracked_frame()) return;
  const std::string& want = options_.tracker_source;
  const bool matches = want.empty() ? (!tracker_uuid_ || *tracker_uuid_ == packet.uuid())
                                    : (packet.source_name() == want || packet.uuid() == want);
  if (!matches) {
    ++stats_.tracker_frames_skipped;
    if (std::find(ignored_trackers_.begin(), ignored_trackers_.end(), packet.uuid()) ==
            ignored_trackers_.end() &&
        ignored_trackers_.size() < 16) {
      ignored_trackers_.push_back(packet.uuid());
      problem(record.offset,
              "tracker \"" + packet.source_name() + "\" (uuid " + packet.uuid() +
                  ") ignored: following " +
                  (want.empty() ? "the first tracker" : "\"" + want + "\""),
              Severity::kWarning);
    }
    return;
  }
  if (!tracker_uuid_) tracker_uuid_ = packet.uuid();
  ++stats_.tracker_frames_used;
  TrackedSnapshot s = translate_tracked(packet);
  FusedStep step;
  step.t_capture = s.timestamp;
  step.time = record.timestamp;
  step.ball = s.ball;
  step.robots = std::move(s.robots);
  emit(step);
}

void WorldBuilder::emit(FusedStep& step) {
  if (ready_count_ == ready_.size()) {
    // Full: grow, after rotating the oldest frame to the front so the ring stays in order.
    const auto head = static_cast<std::ptrdiff_t>(ready_head_);
    std::rotate(ready_.begin(), ready_.begin() + head, ready_.end());
    std::rotate(ready_track_.begin(), ready_track_.begin() + head, ready_track_.end());
    ready_head_ = 0;
    ready_.emplace_back();
    ready_track_.emplace_back();
  }
  const std::size_t slot = (ready_head_ + ready_count_) % ready_.size();
  WorldFrame& f = ready_[slot];
  ready_track_[slot] = step.ball_track;
  ++ready_count_;
  f.index = next_index_++;
  f.segment = segment_;
  f.time = step.time;
  f.t_capture = step.t_capture;
  f.ball = step.ball;
  f.robots.swap(step.robots);  // both keep their capacity for later cycles
  referee_.take_frame_state(f.referee);
  f.field = field_;
  ++stats_.frames;
  release(false);
}

void WorldBuilder::release(bool all) {
  const double lag =
      options_.source == WorldSource::kFused ? options_.fusion.ball_smoothing_lag_s : 0;
  if (lag <= 0 || ready_count_ == 0) {
    released_ = ready_count_;
    return;
  }
  const double newest = ready_[(ready_head_ + ready_count_ - 1) % ready_.size()].t_capture;
  while (released_ < ready_count_) {
    const std::size_t slot = (ready_head_ + released_) % ready_.size();
    WorldFrame& f = ready_[slot];
    if (!all && newest - f.t_capture < lag) break;
    if (f.ball && ready_track_[slot])
      fusion_->smooth_ball(*ready_track_[slot], f.t_capture, *f.ball);
    fusion_->forget_ball_history_before(f.t_capture);
    ++released_;
  }
}

void WorldBuilder::finish() {
  if (fusion_->flush(step_)) emit(step_);
  release(true);
  apply_pending_referee();
  stats_.fusion = plus(fusion_->counters(), carried_counters_);
  if (stats_.decode_errors > kMaxReportedDecodeErrors) {
    Error e = Error::of(
        ErrorCode::kDamaged, source_, std::nullopt,
        std::to_string(stats_.decode_errors) + " payloads in all failed to decode (" +
            std::to_string(stats_.decode_errors - kMaxReportedDecodeErrors) + " not shown)");
    if (options_.on_problem) options_.on_problem(e);
  }
  if (options_.source == WorldSource::kTracked && stats_.tracker_frames_used == 0) {
    problem(std::nullopt,
            options_.tracker_source.empty()
                ? std::string("no tracker (type 5) frames in the log")
                : "no tracker frames with source_name or uuid \"" + options_.tracker_source + "\"",
            Severity::kError);
  }
}

std::optional<WorldFrame> WorldBuilder::pop() {
  WorldFrame f;
  if (!pop(f)) return std::nullopt;
  return f;
}

bool WorldBuilder::pop(WorldFrame& out) {
  stats_.fusion = plus(fusion_->counters(), carried_counters_);
  if (released_ == 0) return false;
  // Vectors trade places (no copy, both keep capacity); the rest is copied, which for the
  // referee's strings reuses out's storage and is cheaper than swapping whole frames.
  WorldFrame& f = ready_[ready_head_];
  out.index = f.index;
  out.segment = f.segment;
  out.time = f.time;
  out.t_capture = f.t_capture;
  out.ball = f.ball;
  out.robots.swap(f.robots);
  std::vector<GameEventInfo> events;
  events.swap(f.referee.new_events);
  out.referee = f.referee;
  out.referee.new_events.swap(events);
  f.referee.new_events.swap(events);
  f.referee.new_events.clear();
  out.field = f.field;
  ready_head_ = (ready_head_ + 1) % ready_.size();
  --ready_count_;
  --released_;
  return true;
}

}  // namespace skillscope::world
