// `skillscope frames LOG [--from SEC --to SEC] [--csv|--json] [--world fused|tracked[:SOURCE]]`:
// dumps WorldFrames as text, CSV (one row per object) or JSON Lines (one object per frame).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "app/commands/commands.h"
#include "app/commands/option_checks.h"
#include "core/world/world_stream.h"

namespace skillscope::app {
namespace {

using world::WorldFrame;

// Fixed precision keeps the output byte-identical between runs; -0 prints as 0.
std::string num(double v, int decimals = 6) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

const char* tf(bool b) { return b ? "true" : "false"; }

constexpr const char* kCsvHeader =
    "frame,time_ns,t_capture_s,object,team,id,x_m,y_m,z_m,heading_rad,vx_mps,vy_mps,omega_radps,"
    "seen,age_s,stage,command,running\n";

void print_csv(const WorldFrame& f, std::ostream& o) {
  const std::string head =
      std::to_string(f.index) + "," + std::to_string(f.time.ns()) + "," + num(f.t_capture);
  const std::string ref = f.referee.known ? std::string(world::stage_name(f.referee.stage)) + "," +
                                                world::command_name(f.referee.command) + "," +
                                                tf(f.referee.running)
                                          : std::string(",,");
  if (f.ball) {
    const auto& b = *f.ball;
    o << head << ",ball,,," << num(b.pos.x()) << "," << num(b.pos.y()) << "," << num(b.z) << ",,"
      << num(b.vel.x()) << "," << num(b.vel.y()) << ",," << tf(b.seen) << ","
      << num(b.age.to_seconds()) << "," << ref << "\n";
  }
  for (const auto& r : f.robots) {
    o << head << ",robot," << world::team_name(r.team) << "," << r.id << "," << num(r.pos.x())
      << "," << num(r.pos.y()) << ",," << (r.heading_known ? num(r.heading) : "") << ","
      << num(r.vel.x()) << "," << num(r.vel.y()) << "," << (r.heading_known ? num(r.omega) : "")
      << "," << tf(r.seen) << "," << num(r.age.to_seconds()) << "," << ref << "\n";
  }
  if (!f.ball && f.robots.empty()) o << head << ",none,,,,,,,,,,,," << ref << "\n";
}

std::string team_json(const world::TeamInfo& t) {
  return "{\"name\":" + json_string(t.name) + ",\"score\":" + std::to_string(t.score) +
         ",\"goalkeeper\":" + std::to_string(t.goalkeeper) +
         ",\"yellow_cards\":" + std::to_string(t.yellow_cards) +
         ",\"red_cards\":" + std::to_string(t.red_cards) + "}";
}

std::string event_json(const world::GameEventInfo& e) {
  std::string s =
      "{\"type\":" + std::to_string(e.type) + ",\"by_team\":" + std::to_string(e.by_team);
  if (e.by_bot) s += ",\"by_bot\":" + std::to_string(*e.by_bot);
  if (e.has_location) s += ",\"x\":" + num(e.x) + ",\"y\":" + num(e.y);
  if (!e.id.empty()) s += ",\"id\":" + json_string(e.id);
  return s + ",\"received_ns\":" + std::to_string(e.received.ns()) + "}";
}

std::string field_json(const world::FieldGeometry& g) {
  return "{\"length\":" + num(g.length, 4) + ",\"width\":" + num(g.width, 4) +
         ",\"goal_width\":" + num(g.goal_width, 4) + ",\"goal_depth\":" + num(g.goal_depth, 4) +
         ",\"boundary_width\":" + num(g.boundary_width, 4) + ",\"defense\":\"" +
         (g.defense_shape == world::FieldGeometry::DefenseShape::kRectangle ? "rectangle"
                                                                            : "quarter_circles") +
         "\",\"penalty_area_depth\":" + num(g.penalty_area_depth, 4) +
         ",\"penalty_area_width\":" + num(g.penalty_area_width, 4) +
         ",\"from_packet\":" + tf(g.from_packet) + "}";
}

bool same_field(const world::FieldGeometry& a, const world::FieldGeometry& b) {
  return a.length == b.length && a.width == b.width && a.goal_width == b.goal_width &&
         a.penalty_area_depth == b.penalty_area_depth && a.defense_shape == b.defense_shape &&
         a.from_packet == b.from_packet;
}

// One line per frame; "field" only on the first frame and when it changes.
void print_json(const WorldFrame& f, bool with_field, std::ostream& o) {
  o << "{\"frame\":" << f.index << ",\"time_ns\":" << f.time.ns()
    << ",\"t_capture\":" << num(f.t_capture);
  if (f.ball) {
    const auto& b = *f.ball;
    o << ",\"ball\":{\"x\":" << num(b.pos.x()) << ",\"y\":" << num(b.pos.y())
      << ",\"z\":" << num(b.z) << ",\"vx\":" << num(b.vel.x()) << ",\"vy\":" << num(b.vel.y())
      << ",\"seen\":" << tf(b.seen) << ",\"age\":" << num(b.age.to_seconds()) << "}";
  } else {
    o << ",\"ball\":null";
  }
  o << ",\"robots\":[";
  for (std::size_t i = 0; i < f.robots.size(); ++i) {
    const auto& r = f.robots[i];
    o << (i ? "," : "") << "{\"team\":\"" << world::team_name(r.team) << "\",\"id\":" << r.id
      << ",\"x\":" << num(r.pos.x()) << ",\"y\":" << num(r.pos.y())
      << ",\"heading\":" << (r.heading_known ? num(r.heading) : "null")
      << ",\"vx\":" << num(r.vel.x()) << ",\"vy\":" << num(r.vel.y())
      << ",\"omega\":" << (r.heading_known ? num(r.omega) : "null") << ",\"seen\":" << tf(r.seen)
      << ",\"age\":" << num(r.age.to_seconds()) << "}";
  }
  o << "]";
  const auto& ref = f.referee;
  if (ref.known) {
    o << ",\"referee\":{\"stage\":\"" << world::stage_name(ref.stage) << "\",\"command\":\""
      << world::command_name(ref.command) << "\",\"command_counter\":" << ref.command_counter
      << ",\"running\":" << tf(ref.running) << ",\"yellow\":" << team_json(ref.yellow)
      << ",\"blue\":" << team_json(ref.blue) << ",\"blue_on_positive_half\":"
      << (ref.blue_on_positive_half ? tf(*ref.blue_on_positive_half) : "null");
    if (ref.designated_position)  // ball placement: where the ball must go
      o << ",\"designated_position\":{\"x\":" << num(ref.designated_position->x())
        << ",\"y\":" << num(ref.designated_position->y()) << "}";
    o << ",\"new_events\":[";
    for (std::size_t i = 0; i < ref.new_events.size(); ++i)
      o << (i ? "," : "") << event_json(ref.new_events[i]);
    o << "]}";
  } else {
    o << ",\"referee\":null";
  }
  if (with_field) o << ",\"field\":" << field_json(f.field);
  o << "}\n";
}

void print_text(const WorldFrame& f, std::ostream& o) {
  o << "#" << f.index << " t=" << num(f.t_capture, 4);
  if (f.referee.known)
    o << " " << world::command_name(f.referee.command) << (f.referee.running ? " running" : "");
  if (f.ball) {
    o << " ball (" << num(f.ball->pos.x(), 3) << ", " << num(f.ball->pos.y(), 3) << ") v ("
      << num(f.ball->vel.x(), 2) << ", " << num(f.ball->vel.y(), 2) << ")"
      << (f.ball->seen ? "" : " unseen");
  } else {
    o << " no ball";
  }
  for (const auto& r : f.robots) {
    o << " " << (r.team == world::TeamColor::kYellow ? 'Y' : 'B') << r.id << "("
      << num(r.pos.x(), 3) << "," << num(r.pos.y(), 3) << ","
      << (r.heading_known ? num(r.heading, 2) : "?") << ")";
  }
  for (const auto& e : f.referee.new_events) o << " event " << e.type;
  o << "\n";
}

}  // namespace

void add_frames_command(CLI::App& app, int& exit_code) {
  auto* cmd =
      app.add_subcommand("frames", "Dump the world frames of a log (fused vision or tracker)");
  struct Args {
    std::string path, world = "fused";
    double from = 0;
    std::optional<double> to;
    bool csv = false, json = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("LOG", a->path, "Log file (plain or gzip)")->required();
  cmd->add_option("--from", a->from, "First frame, seconds after the first record")
      ->check(non_negative_finite());
  cmd->add_option("--to", a->to, "Last frame (inclusive), seconds after the first record")
      ->check(non_negative_finite());
  auto* csv = cmd->add_flag("--csv", a->csv, "CSV, one row per ball or robot and frame");
  cmd->add_flag("--json", a->json, "JSON Lines, one object per frame")->excludes(csv);
  cmd->add_option("--world", a->world,
                  "fused (our fusion of raw vision, default), tracked or tracked:SOURCE");
  cmd->callback([a, &exit_code] {
    world::WorldOptions options;
    if (auto st = world::parse_world_source(a->world, options); !st.ok()) {
      std::cerr << "skillscope frames: --world: " << st.error().message << "\n";
      exit_code = exit_code_for(st.error());
      return;
    }
    if (a->to && *a->to < a->from) {
      std::cerr << "skillscope frames: --to must not be before --from\n";
      exit_code = kExitUsage;
      return;
    }
    options.from_s = a->from;
    options.to_s = a->to;
    bool failed = false;
    options.on_problem = [&failed](const Error& e) {
      std::cerr << "skillscope frames: " << e.to_string() << "\n";  // to_string marks warnings
      failed = failed || e.severity == Severity::kError;
    };
    auto stream = world::WorldStream::open(a->path, options);
    if (!stream) {
      std::cerr << "skillscope frames: " << stream.error().to_string() << "\n";
      exit_code = kExitFailed;
      return;
    }
    std::ios::sync_with_stdio(false);
    if (a->csv) std::cout << kCsvHeader;
    std::optional<world::FieldGeometry> last_field;
    stream->for_each([&](const WorldFrame& f) {
      if (a->csv) {
        print_csv(f, std::cout);
      } else if (a->json) {
        const bool changed = !last_field || !same_field(*last_field, f.field);
        print_json(f, changed, std::cout);
        last_field = f.field;
      } else {
        print_text(f, std::cout);
      }
    });
    std::cout.flush();
    exit_code = failed ? kExitFailed : kExitOk;
  });
}

}  // namespace skillscope::app
