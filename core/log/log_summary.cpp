#include "core/log/log_summary.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>

#include "core/common/overloaded.h"
#include "core/log/log_format.h"
#include "core/log/log_reader.h"
#include "core/log/message_decoder.h"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_legacy_wrapper.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "ssl_vision_wrapper_tracked.pb.h"

namespace skillscope::log {

double CameraSummary::frame_rate() const {
  const std::uint64_t open_frames = frames - closed_frames;
  const double span = closed_span_s + (open_frames > 0 ? last_capture_s - first_capture_s : 0.0);
  // Intervals: frames minus one per segment that had frames.
  const std::uint64_t segments = closed_segments + (open_frames > 0 ? 1 : 0);
  return frames > segments && span > 0 ? static_cast<double>(frames - segments) / span : 0.0;
}

bool LogSummary::clean() const {
  return std::none_of(problems.begin(), problems.end(),
                      [](const Error& e) { return e.severity == Severity::kError; });
}

namespace {

class Summarizer {
 public:
  explicit Summarizer(LogSummary& s) : s_(s) {}

  // A new log segment: the cameras' spans so far are closed.
  void new_segment() {
    for (auto& [id, c] : s_.cameras) {
      if (c.frames == c.closed_frames) continue;
      c.closed_span_s += c.last_capture_s - c.first_capture_s;
      c.closed_frames = c.frames;
      ++c.closed_segments;
    }
  }

  void detection(const SSL_DetectionFrame& d) {
    auto [it, fresh] = s_.cameras.try_emplace(d.camera_id());
    CameraSummary& c = it->second;
    if (fresh) c.id = d.camera_id();
    if (c.frames == c.closed_frames) {  // its first frame in this segment
      c.first_capture_s = d.t_capture();
      c.last_capture_s = d.t_capture();
    }
    c.first_capture_s = std::min(c.first_capture_s, d.t_capture());
    c.last_capture_s = std::max(c.last_capture_s, d.t_capture());
    ++c.frames;
    for (const auto* team : {&d.robots_yellow(), &d.robots_blue()}) {
      for (const auto& r : *team) {
        ++s_.robot_detections;
        if (!r.has_orientation()) ++s_.missing_fields["robot.orientation"];
        if (!r.has_robot_id()) ++s_.missing_fields["robot.robot_id"];
        if (!r.has_height()) ++s_.missing_fields["robot.height"];
      }
    }
    for (const auto& b : d.balls()) {
      ++s_.ball_detections;
      if (!b.has_z()) ++s_.missing_fields["ball.z"];
    }
  }

  template <typename Field>
  void geometry(const Field& f) {
    ++s_.geometry_packets;
    if constexpr (requires { f.has_penalty_area_depth(); }) {
      if (!f.has_penalty_area_depth()) ++s_.missing_fields["geometry.penalty_area"];
    }
  }

  void vision(const SSL_WrapperPacket& w) {
    if (w.has_detection()) detection(w.detection());
    if (w.has_geometry()) {
      const auto& f = w.geometry().field();
      geometry(f);
      s_.field = FieldSummary{f.field_length() / 1000.0,   f.field_width() / 1000.0,
                              f.goal_width() / 1000.0,     f.goal_depth() / 1000.0,
                              f.boundary_width() / 1000.0, false};
    }
  }

  void legacy(const RoboCup2014Legacy::Wrapper::SSL_WrapperPacket& w) {
    if (w.has_detection()) detection(w.detection());
    if (w.has_geometry()) {
      const auto& f = w.geometry().field();
      geometry(f);
      s_.field = FieldSummary{f.field_length() / 1000.0,   f.field_width() / 1000.0,
                              f.goal_width() / 1000.0,     f.goal_depth() / 1000.0,
                              f.boundary_width() / 1000.0, true};
    }
  }

  void referee(const Referee& r) {
    ++s_.referee_messages;
    if (!r.has_stage_time_left()) ++s_.missing_fields["referee.stage_time_left"];
    if (!r.has_blue_team_on_positive_half())
      ++s_.missing_fields["referee.blue_team_on_positive_half"];
    s_.yellow_name = r.yellow().name();
    s_.blue_name = r.blue().name();
    s_.yellow_score = r.yellow().score();
    s_.blue_score = r.blue().score();
    const std::string& stage = Referee::Stage_Name(r.stage());
    if (std::find(s_.stages.begin(), s_.stages.end(), stage) == s_.stages.end()) {
      s_.stages.push_back(stage);
    }
    if (last_counter_ != static_cast<std::int64_t>(r.command_counter())) {
      ++s_.commands[Referee::Command_Name(r.command())];
      last_counter_ = r.command_counter();
    }
  }

  void tracker(const TrackerWrapperPacket& t) {
    auto it = std::find_if(s_.trackers.begin(), s_.trackers.end(), [&](const TrackerSource& x) {
      return x.uuid == t.uuid() && x.source_name == t.source_name();
    });
    if (it == s_.trackers.end()) {
      s_.trackers.push_back({t.uuid(), t.source_name(), 0});
      it = s_.trackers.end() - 1;
    }
    if (t.has_tracked_frame()) ++it->frames;
  }

 private:
  LogSummary& s_;
  std::int64_t last_counter_ = -1;  // command_counter of the last command counted
};

}  // namespace

Result<LogSummary> summarize_log(const std::string& path,
                                 const std::function<void(const Error&)>& on_problem) {
  auto reader = LogReader::open(path);
  if (!reader) return reader.error();
  LogSummary s;
  s.path = path;
  s.version = reader->header().version;
  s.compression = reader->header().compression;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) s.file_size = static_cast<std::uint64_t>(st.st_size);

  auto report = [&](Error e) {
    if (on_problem) on_problem(e);
    s.problems.push_back(std::move(e));
  };
  constexpr std::size_t kMaxReportedDecodeErrors = 20;
  MessageDecoder decoder;
  Summarizer sum(s);
  std::uint32_t segment = 0;
  while (auto rec = reader->next()) {
    if (rec->segment != segment) {
      segment = rec->segment;
      sum.new_segment();
      const SegmentStart& st = reader->segment_starts().back();
      char jump[64];
      std::snprintf(jump, sizeof jump, "%.3f", -st.jump.to_seconds());
      Error e{
          path, st.offset,
          "log segment " + std::to_string(segment + 1) + " starts here: " +
              (st.repeated_header ? std::string("a second SSL_LOG_FILE header (a concatenated log)")
                                  : "the receive time jumps back " + std::string(jump) + " s"),
          Severity::kWarning};
      report(std::move(e));
    }
    ++s.records;
    ++s.records_by_type[rec->type];
    if (rec->type == static_cast<std::int32_t>(MessageType::kIndex2021)) {
      s.has_index = true;
      continue;
    }
    if (!s.first || rec->timestamp < *s.first) s.first = rec->timestamp;
    if (!s.last || rec->timestamp > *s.last) s.last = rec->timestamp;
    auto msg = decoder.decode(*rec, path);
    if (!msg) {
      if (++s.decode_errors <= kMaxReportedDecodeErrors) report(msg.error());
      continue;
    }
    std::visit(
        Overloaded{[](std::monostate) {}, [&](const SSL_WrapperPacket* m) { sum.vision(*m); },
                   [&](const RoboCup2014Legacy::Wrapper::SSL_WrapperPacket* m) { sum.legacy(*m); },
                   [&](const Referee* m) { sum.referee(*m); },
                   [&](const TrackerWrapperPacket* m) { sum.tracker(*m); }},
        msg.value());
  }
  if (s.decode_errors > kMaxReportedDecodeErrors) {
    report(Error{path, std::nullopt,
                 std::to_string(s.decode_errors - kMaxReportedDecodeErrors) +
                     " more payloads failed to decode"});
  }
  if (reader->problem()) report(*reader->problem());
  s.bytes_read = reader->position();
  s.segments = reader->segment() + 1;
  s.segment_starts = reader->segment_starts();
  return s;
}

}  // namespace skillscope::log
