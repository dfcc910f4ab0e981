// What is in a log: counts, time span, cameras, field, teams, score, referee, trackers.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/common/time.h"
#include "core/log/byte_source.h"
#include "core/log/log_reader.h"

namespace skillscope::log {

struct CameraSummary {
  std::uint32_t id = 0;
  std::uint64_t frames = 0;
  double first_capture_s = 0;  // t_capture of its first and last frame
  double last_capture_s = 0;
  // Earlier log segments: their frames and t_capture spans (a concatenated log's cameras
  // start again; the rate is taken within segments, not across them).
  std::uint64_t closed_frames = 0;
  double closed_span_s = 0;
  std::uint64_t closed_segments = 0;
  // Frames per second over its t_capture span; 0 with fewer than two frames.
  double frame_rate() const;
};

struct FieldSummary {
  double length_m = 0, width_m = 0, goal_width_m = 0, goal_depth_m = 0, boundary_width_m = 0;
  bool legacy = false;  // from a 2010-era geometry packet
};

struct TrackerSource {
  std::string uuid;
  std::string source_name;
  std::uint64_t frames = 0;
};

struct LogSummary {
  std::string path;
  std::int32_t version = 0;
  Compression compression = Compression::kNone;
  std::uint64_t file_size = 0;
  std::uint64_t bytes_read = 0;  // decompressed bytes, header included
  std::map<std::int32_t, std::uint64_t> records_by_type;
  std::uint64_t records = 0;
  std::optional<Timestamp> first, last;  // over data records (the index trailer is excluded)
  std::map<std::uint32_t, CameraSummary> cameras;
  std::optional<FieldSummary> field;  // from the last geometry packet
  std::optional<std::string> yellow_name, blue_name;
  std::optional<std::uint32_t> yellow_score, blue_score;  // from the last referee message
  std::vector<std::string> stages;                        // in order of first appearance
  std::map<std::string, std::uint64_t> commands;          // command name -> times it was issued
  std::vector<TrackerSource> trackers;                    // in order of first appearance
  bool has_index = false;
  std::uint64_t decode_errors = 0;
  // Optional fields a log may leave out, and how often it did: the detections, referee
  // messages and geometry packets seen, and per field ("robot.orientation",
  // "robot.robot_id", "robot.height", "ball.z", "referee.stage_time_left",
  // "referee.blue_team_on_positive_half", "geometry.penalty_area") how many of them lacked
  // it. Only fields missing at least once are listed.
  std::uint64_t robot_detections = 0, ball_detections = 0, referee_messages = 0,
                geometry_packets = 0;
  std::map<std::string, std::uint64_t> missing_fields;
  // 1 + the segments that start later (log::SegmentStart: a second SSL_LOG_FILE header, or
  // the receive time jumping back); the time span covers every segment.
  std::uint32_t segments = 1;
  std::vector<SegmentStart> segment_starts;
  std::vector<Error> problems;  // everything reported while reading, in order

  Duration duration() const { return first && last ? *last - *first : Duration(); }
  // True when nothing worse than a warning was met.
  bool clean() const;
};

// Reads the whole log once. Returns an error only if the log cannot be opened at all;
// faults met while reading end in `problems`, and what was read before them is kept.
// Each problem is also passed to `on_problem` as it is found, if given.
Result<LogSummary> summarize_log(const std::string& path,
                                 const std::function<void(const Error&)>& on_problem = {});

}  // namespace skillscope::log
