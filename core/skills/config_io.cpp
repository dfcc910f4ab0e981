#include "core/skills/config_io.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/text_format.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/common/range_check.h"

namespace skillscope::skills {
namespace {

namespace pb = google::protobuf;

class CollectFirstError : public pb::io::ErrorCollector {
 public:
  void AddError(int line, pb::io::ColumnNumber column, const std::string& message) override {
    if (first_.empty()) {
      first_ = "line " + std::to_string(line + 1) + ", column " + std::to_string(column + 1) +
               ": " + message;
    }
  }
  const std::string& first() const { return first_; }

 private:
  std::string first_;
};

void fill_defaults(pb::Message& msg) {
  const pb::Descriptor* d = msg.GetDescriptor();
  const pb::Reflection* r = msg.GetReflection();
  for (int i = 0; i < d->field_count(); ++i) {
    const pb::FieldDescriptor* f = d->field(i);
    if (f->is_repeated()) continue;
    if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
      fill_defaults(*r->MutableMessage(&msg, f));
      continue;
    }
    if (r->HasField(msg, f)) continue;
    switch (f->cpp_type()) {
      case pb::FieldDescriptor::CPPTYPE_DOUBLE: r->SetDouble(&msg, f, f->default_value_double()); break;
      case pb::FieldDescriptor::CPPTYPE_FLOAT: r->SetFloat(&msg, f, f->default_value_float()); break;
      case pb::FieldDescriptor::CPPTYPE_UINT32: r->SetUInt32(&msg, f, f->default_value_uint32()); break;
      case pb::FieldDescriptor::CPPTYPE_UINT64: r->SetUInt64(&msg, f, f->default_value_uint64()); break;
      case pb::FieldDescriptor::CPPTYPE_INT32: r->SetInt32(&msg, f, f->default_value_int32()); break;
      case pb::FieldDescriptor::CPPTYPE_INT64: r->SetInt64(&msg, f, f->default_value_int64()); break;
      case pb::FieldDescriptor::CPPTYPE_BOOL: r->SetBool(&msg, f, f->default_value_bool()); break;
      case pb::FieldDescriptor::CPPTYPE_STRING: r->SetString(&msg, f, f->default_value_string()); break;
      case pb::FieldDescriptor::CPPTYPE_ENUM: r->SetEnum(&msg, f, f->default_value_enum()); break;
      case pb::FieldDescriptor::CPPTYPE_MESSAGE: break;
    }
  }
}

// Collects the first range violation; fields are named by their text-format path.
class RangeChecker {
 public:
  explicit RangeChecker(std::string source) : source_(std::move(source)) {}
  // lo <= v <= hi (or lo < v when lo_open).
  void check(const char* field, double v, double lo, double hi, bool lo_open = false) {
    if (!error_.empty()) return;
    if (auto message = range_error({field, v, lo, hi, lo_open})) error_ = *message;
  }
  void require(bool ok, const std::string& message) {
    if (error_.empty() && !ok) error_ = message;
  }
  Status status() const {
    if (error_.empty()) return Status::Ok();
    return Error{source_, std::nullopt, error_};
  }

 private:
  std::string source_;
  std::string error_;
};

constexpr double kInf = HUGE_VAL;

}  // namespace

Status validate_config(const config::Config& cfg, const std::string& source) {
  const config::SkillsConfig& s = cfg.skills();
  RangeChecker c(source);
  const auto& sda = s.sda();
  c.check("skills.sda.delta", sda.delta(), 0, 1);
  c.check("skills.sda.align_cos", sda.align_cos(), -1, 1);
  c.check("skills.sda.align_distance", sda.align_distance(), 0, 10, true);
  c.check("skills.sda.m_enter", sda.m_enter(), 0, 100);
  c.check("skills.sda.m_exit", sda.m_exit(), 0, 10);
  const auto& r = s.robot();
  c.check("skills.robot.robot_radius", r.robot_radius(), 0, 0.5, true);
  c.check("skills.robot.ball_radius", r.ball_radius(), 0, 0.2, true);
  c.check("skills.robot.dribbler_width", r.dribbler_width(), 0, 0.5, true);
  c.check("skills.robot.center_to_dribbler", r.center_to_dribbler(), 0, r.robot_radius(), true);
  c.check("skills.robot.mu", r.mu(), 0, 10, true);
  c.check("skills.robot.g", r.g(), 0, 100, true);
  const auto& d = s.dribble();
  c.check("skills.dribble.alpha_deg", d.alpha_deg(), 0, 180, true);
  c.check("skills.dribble.gamma", d.gamma(), 0, 1, true);
  c.check("skills.dribble.d_min", d.d_min(), 0, 5);
  c.check("skills.dribble.rotate_omega", d.rotate_omega(), 0, 50, true);
  c.check("skills.dribble.turn_in_place_omega", d.turn_in_place_omega(), 0, 50, true);
  c.check("skills.dribble.turning_threat_distance", d.turning_threat_distance(), 0, 10);
  c.check("skills.dribble.rotate_done_deg", d.rotate_done_deg(), 0, 90, true);
  c.check("skills.dribble.rotate_speed", d.rotate_speed(), 0, 10);
  const auto& rrt = s.rrt();
  c.check("skills.rrt.max_nodes", rrt.max_nodes(), 2, 100000);
  c.check("skills.rrt.step", rrt.step(), 0, 5, true);
  c.check("skills.rrt.goal_bias", rrt.goal_bias(), 0, 1);
  c.check("skills.rrt.waypoint_bias", rrt.waypoint_bias(), 0, 1);
  c.require(rrt.goal_bias() + rrt.waypoint_bias() <= 1,
            "skills.rrt.goal_bias + skills.rrt.waypoint_bias must not exceed 1");
  c.check("skills.rrt.waypoint_cache_size", rrt.waypoint_cache_size(), 0, 10000);
  c.check("skills.rrt.goal_tolerance", rrt.goal_tolerance(), 0, 5, true);
  c.check("skills.rrt.obstacle_margin", rrt.obstacle_margin(), 0, 1);
  c.check("skills.rrt.field_margin", rrt.field_margin(), -1, 2);
  const auto& p = s.pass();
  c.check("skills.pass.angle_mid_deg", p.angle_mid_deg(), 0, 180);
  c.check("skills.pass.angle_scale_deg", p.angle_scale_deg(), 0, 90, true);
  c.check("skills.pass.receive_radius", p.receive_radius(), 0, 5, true);
  c.check("skills.pass.intercept_margin_mid", p.intercept_margin_mid(), -10, 10);
  c.check("skills.pass.intercept_margin_scale", p.intercept_margin_scale(), 0, 10, true);
  c.check("skills.pass.pass_short", p.pass_short(), 0, 20);
  c.check("skills.pass.pass_long", p.pass_long(), 0, 50, true);
  c.require(p.pass_short() < p.pass_long(), "skills.pass.pass_short must be below skills.pass.pass_long");
  c.check("skills.pass.shot_long", p.shot_long(), 0, 50, true);
  c.check("skills.pass.distance_scale", p.distance_scale(), 0, 10, true);
  c.check("skills.pass.max_kick_speed", p.max_kick_speed(), 0, 20, true);  // before the field it bounds
  c.check("skills.pass.receive_speed", p.receive_speed(), 0, p.max_kick_speed());
  c.check("skills.pass.ball_acc_slide", p.ball_acc_slide(), -100, 0, false);
  c.require(p.ball_acc_slide() < 0, "skills.pass.ball_acc_slide must be negative (a deceleration)");
  c.check("skills.pass.ball_acc_roll", p.ball_acc_roll(), -100, 0);
  c.require(p.ball_acc_roll() < 0, "skills.pass.ball_acc_roll must be negative (a deceleration)");
  c.check("skills.pass.ball_k_switch", p.ball_k_switch(), 0, 1);
  c.check("skills.pass.kick_delay", p.kick_delay(), 0, 5);
  const auto& m = s.motion();
  c.check("skills.motion.opponent_v_max", m.opponent_v_max(), 0, 20, true);
  c.check("skills.motion.opponent_a_max", m.opponent_a_max(), 0, 50, true);
  c.check("skills.motion.dribble_v_max", m.dribble_v_max(), 0, 20, true);
  c.check("skills.motion.dribble_a_max", m.dribble_a_max(), 0, 50, true);
  c.check("skills.carrier.max_distance", s.carrier().max_distance(), 0, 5, true);
  c.check("skills.carrier.chunk_frames", s.carrier().chunk_frames(), 1, kInf);
  c.check("skills.carrier.hindsight_horizon", s.carrier().hindsight_horizon(), 0, 600, true);
  c.check("skills.carrier.reach", s.carrier().reach(), 0, 5, true);
  c.check("skills.carrier.claim_ball_speed", s.carrier().claim_ball_speed(), 0, 20, true);
  c.check("skills.carrier.hysteresis", s.carrier().hysteresis(), 0, 2);
  c.require(s.carrier().reach() >= s.carrier().max_distance(),
            "skills.carrier.reach must be at least skills.carrier.max_distance");
  return c.status();
}

Result<config::Config> parse_config_text(std::string_view text, const std::string& source) {
  config::Config cfg;
  pb::TextFormat::Parser parser;
  CollectFirstError errors;
  parser.RecordErrorsTo(&errors);
  pb::io::ArrayInputStream in(text.data(), static_cast<int>(text.size()));
  if (!parser.Parse(&in, &cfg)) {
    return Error{source, std::nullopt,
                 "malformed config: " + (errors.first().empty() ? "parse failed" : errors.first())};
  }
  if (Status st = validate_config(cfg, source); !st) return st.error();
  return cfg;
}

Result<config::Config> load_config_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return Error{path, std::nullopt, "cannot open config file"};
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_config_text(ss.str(), path);
}

config::Config with_defaults(const config::Config& cfg) {
  config::Config out = cfg;
  fill_defaults(out);
  return out;
}

std::string config_to_text(const config::Config& cfg) {
  std::string out;
  pb::TextFormat::Printer printer;
  printer.PrintToString(with_defaults(cfg), &out);
  return out;
}

std::uint64_t config_hash(const config::Config& cfg) {
  std::string bytes;
  {
    pb::io::StringOutputStream os(&bytes);
    pb::io::CodedOutputStream cos(&os);
    cos.SetSerializationDeterministic(true);
    with_defaults(cfg).SerializeToCodedStream(&cos);
  }
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64 offset basis
  for (unsigned char b : bytes) {
    h ^= b;
    h *= 0x100000001b3ULL;  // FNV prime
  }
  return h;
}

std::string config_hash_hex(const config::Config& cfg) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(config_hash(cfg)));
  return buf;
}

}  // namespace skillscope::skills
