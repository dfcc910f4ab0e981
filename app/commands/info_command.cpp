// `skillscope info LOG [--json]`: what a log holds, and what went wrong reading it.
#include <cstdio>
#include <iostream>
#include <string_view>
#include <nlohmann/json.hpp>

#include "analyzers/report/escape.h"
#include "app/commands/commands.h"
#include "core/log/log_format.h"
#include "core/log/log_summary.h"

namespace skillscope::app {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

nlohmann::ordered_json to_json(const log::LogSummary& s) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["path"] = s.path;
  j["format_version"] = s.version;
  j["compression"] = s.compression == log::Compression::kGzip ? "gzip" : "none";
  j["file_size_bytes"] = s.file_size;
  j["decompressed_bytes_read"] = s.bytes_read;
  j["records"] = s.records;
  ordered_json by_type = ordered_json::object();
  for (const auto& [type, n] : s.records_by_type)
    by_type[std::string(log::message_type_name(type))] = n;
  j["records_by_type"] = by_type;
  j["first_timestamp_ns"] = s.first ? ordered_json(s.first->ns()) : ordered_json();
  j["last_timestamp_ns"] = s.last ? ordered_json(s.last->ns()) : ordered_json();
  j["duration_s"] = s.duration().to_seconds();
  ordered_json cams = ordered_json::array();
  for (const auto& [id, c] : s.cameras) {
    cams.push_back({{"id", id}, {"frames", c.frames}, {"frame_rate_hz", c.frame_rate()}});
  }
  j["cameras"] = cams;
  if (s.field) {
    j["field"] = {{"length_m", s.field->length_m},
                  {"width_m", s.field->width_m},
                  {"goal_width_m", s.field->goal_width_m},
                  {"goal_depth_m", s.field->goal_depth_m},
                  {"boundary_width_m", s.field->boundary_width_m},
                  {"legacy_geometry", s.field->legacy}};
  } else {
    j["field"] = nullptr;
  }
  j["teams"] = {{"yellow", s.yellow_name ? ordered_json(*s.yellow_name) : ordered_json()},
                {"blue", s.blue_name ? ordered_json(*s.blue_name) : ordered_json()}};
  j["final_score"] = {{"yellow", s.yellow_score ? ordered_json(*s.yellow_score) : ordered_json()},
                      {"blue", s.blue_score ? ordered_json(*s.blue_score) : ordered_json()}};
  j["stages"] = s.stages;
  j["commands"] = s.commands;
  ordered_json tr = ordered_json::array();
  for (const auto& t : s.trackers) {
    tr.push_back({{"uuid", t.uuid}, {"source_name", t.source_name}, {"frames", t.frames}});
  }
  j["tracker_sources"] = tr;
  j["has_index"] = s.has_index;
  j["segments"] = s.segments;
  ordered_json segs = ordered_json::array();
  for (const auto& st : s.segment_starts) {
    segs.push_back({{"segment", st.segment + 1},
                    {"offset", st.offset},
                    {"cause", st.repeated_header ? "repeated_header" : "time_jump_back"},
                    {"jump_s", st.jump.to_seconds()}});
  }
  j["segment_starts"] = segs;
  j["decode_errors"] = s.decode_errors;
  j["robot_detections"] = s.robot_detections;
  j["ball_detections"] = s.ball_detections;
  j["referee_messages"] = s.referee_messages;
  j["geometry_packets"] = s.geometry_packets;
  j["missing_fields"] = nlohmann::ordered_json::object();
  for (const auto& [field, n] : s.missing_fields) j["missing_fields"][field] = n;
  ordered_json probs = ordered_json::array();
  for (const auto& p : s.problems) {
    probs.push_back({{"severity", p.severity == Severity::kError ? "error" : "warning"},
                     {"offset", p.offset ? ordered_json(*p.offset) : ordered_json()},
                     {"message", p.to_string()}});
  }
  j["problems"] = probs;
  j["complete"] = s.clean();
  return j;
}

void print_text(const log::LogSummary& s, std::ostream& o) {
  o << "file:        " << s.path << "\n";
  o << "format:      SSL_LOG_FILE version " << s.version << ", "
    << (s.compression == log::Compression::kGzip ? "gzip" : "uncompressed") << ", " << s.file_size
    << " bytes" << (s.has_index ? ", indexed" : "") << "\n";
  o << "records:     " << s.records << "\n";
  for (const auto& [type, n] : s.records_by_type) {
    o << "  " << log::message_type_name(type) << ": " << n << "\n";
  }
  if (s.first) {
    o << "time:        " << s.first->ns() << " .. " << s.last->ns() << " ns ("
      << fmt("%.3f", s.duration().to_seconds()) << " s)\n";
  }
  o << "cameras:     " << s.cameras.size() << "\n";
  for (const auto& [id, c] : s.cameras) {
    o << "  camera " << id << ": " << c.frames << " frames, " << fmt("%.2f", c.frame_rate())
      << " Hz\n";
  }
  if (s.field) {
    o << "field:       " << fmt("%.3f", s.field->length_m) << " x " << fmt("%.3f", s.field->width_m)
      << " m, goal " << fmt("%.3f", s.field->goal_width_m) << " m"
      << (s.field->legacy ? " (legacy geometry)" : "") << "\n";
  } else {
    o << "field:       no geometry packet\n";
  }
  if (s.yellow_name) {
    o << "teams:       yellow \"" << *s.yellow_name << "\" vs blue \"" << *s.blue_name << "\"\n";
    o << "score:       yellow " << *s.yellow_score << " - " << *s.blue_score << " blue\n";
    o << "stages:     ";
    for (const auto& st : s.stages) o << " " << st;
    o << "\ncommands:   ";
    for (const auto& [c, n] : s.commands) o << " " << c << " x" << n;
    o << "\n";
  } else {
    o << "referee:     no referee messages\n";
  }
  if (!s.trackers.empty()) {
    o << "trackers:\n";
    for (const auto& t : s.trackers) {
      o << "  " << t.uuid << " \"" << t.source_name << "\": " << t.frames << " frames\n";
    }
  }
  if (s.segments > 1) {
    o << "segments:    " << s.segments << " (analysed apart: trackers restart at each)\n";
    for (const auto& st : s.segment_starts) {
      o << "  segment " << st.segment + 1 << " at byte " << st.offset << ": "
        << (st.repeated_header
                ? std::string("second SSL_LOG_FILE header")
                : "receive time jumps back " + fmt("%.3f", -st.jump.to_seconds()) + " s")
        << "\n";
    }
  }
  if (s.decode_errors > 0) o << "undecodable: " << s.decode_errors << " payloads\n";
  if (!s.missing_fields.empty()) {
    o << "missing fields (left out by the log; nothing is invented for them):\n";
    for (const auto& [field, n] : s.missing_fields) {
      const std::string_view kind(field.data(), field.find('.'));
      const std::uint64_t of = kind == "robot"     ? s.robot_detections
                               : kind == "ball"    ? s.ball_detections
                               : kind == "referee" ? s.referee_messages
                                                   : s.geometry_packets;
      o << "  " << field << ": " << n << " of " << of << " "
        << (kind == "robot"     ? "robot detections"
            : kind == "ball"    ? "ball detections"
            : kind == "referee" ? "referee messages"
                                : "geometry packets")
        << (of ? " (" + fmt("%.1f", 100.0 * static_cast<double>(n) / static_cast<double>(of)) + "%)"
               : "")
        << "\n";
    }
  }
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "info", "Summarise a log: records, time span, cameras, field, teams, score");
  auto path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("LOG", *path, "Log file (plain or gzip)")->required();
  cmd->add_flag("--json", *json, "Print JSON instead of text");
  cmd->callback([path, json, &exit_code] {
    auto s = log::summarize_log(
        *path, [](const Error& e) { std::cerr << "skillscope info: " << e.to_string() << "\n"; });
    if (!s) {
      std::cerr << "skillscope info: " << s.error().to_string() << "\n";
      exit_code = kExitFailed;
      return;
    }
    if (*json) {
      std::cout << analyzers::report::json_text(to_json(*s));
    } else {
      print_text(*s, std::cout);
    }
    exit_code = s->clean() ? kExitOk : kExitFailed;
  });
}

}  // namespace skillscope::app
