#include "core/skills/config_io.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/common/declared_ranges.h"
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
      case pb::FieldDescriptor::CPPTYPE_DOUBLE:
        r->SetDouble(&msg, f, f->default_value_double());
        break;
      case pb::FieldDescriptor::CPPTYPE_FLOAT:
        r->SetFloat(&msg, f, f->default_value_float());
        break;
      case pb::FieldDescriptor::CPPTYPE_UINT32:
        r->SetUInt32(&msg, f, f->default_value_uint32());
        break;
      case pb::FieldDescriptor::CPPTYPE_UINT64:
        r->SetUInt64(&msg, f, f->default_value_uint64());
        break;
      case pb::FieldDescriptor::CPPTYPE_INT32:
        r->SetInt32(&msg, f, f->default_value_int32());
        break;
      case pb::FieldDescriptor::CPPTYPE_INT64:
        r->SetInt64(&msg, f, f->default_value_int64());
        break;
      case pb::FieldDescriptor::CPPTYPE_BOOL: r->SetBool(&msg, f, f->default_value_bool()); break;
      case pb::FieldDescriptor::CPPTYPE_STRING:
        r->SetString(&msg, f, f->default_value_string());
        break;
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

}  // namespace

Status validate_config(const config::Config& cfg, const std::string& source) {
  const config::SkillsConfig& s = cfg.skills();
  if (Status st = check_declared_ranges(s, "skills.", source); !st) return st;
  // The bounds that depend on another field; the static ones are declared in the proto.
  RangeChecker c(source);
  const auto& r = s.robot();
  c.check("skills.robot.center_to_dribbler", r.center_to_dribbler(), 0, r.robot_radius(), true);
  const auto& rrt = s.rrt();
  c.require(rrt.goal_bias() + rrt.waypoint_bias() <= 1,
            "skills.rrt.goal_bias + skills.rrt.waypoint_bias must not exceed 1");
  const auto& p = s.pass();
  c.require(p.pass_short() < p.pass_long(),
            "skills.pass.pass_short must be below skills.pass.pass_long");
  c.check("skills.pass.receive_speed", p.receive_speed(), 0, p.max_kick_speed());
  c.require(p.ball_acc_slide() < 0, "skills.pass.ball_acc_slide must be negative (a deceleration)");
  c.require(p.ball_acc_roll() < 0, "skills.pass.ball_acc_roll must be negative (a deceleration)");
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

namespace {

std::string field_text(const pb::Message& m, const pb::FieldDescriptor* f, int index) {
  std::string out;
  pb::TextFormat::PrintFieldValueToString(m, f, index, &out);
  return out;
}

void diff_messages(const pb::Message& a, const pb::Message& b, const std::string& prefix,
                   std::vector<ConfigFieldDiff>& out) {
  const pb::Descriptor* d = a.GetDescriptor();
  const pb::Reflection* ra = a.GetReflection();
  const pb::Reflection* rb = b.GetReflection();
  for (int i = 0; i < d->field_count(); ++i) {
    const pb::FieldDescriptor* f = d->field(i);
    const std::string path = prefix.empty() ? f->name() : prefix + "." + f->name();
    if (f->is_repeated()) {
      const int na = ra->FieldSize(a, f), nb = rb->FieldSize(b, f);
      for (int k = 0; k < std::max(na, nb); ++k) {
        const std::string va = k < na ? field_text(a, f, k) : "(none)";
        const std::string vb = k < nb ? field_text(b, f, k) : "(none)";
        if (va != vb) out.push_back({path + "[" + std::to_string(k) + "]", va, vb});
      }
    } else if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
      diff_messages(ra->GetMessage(a, f), rb->GetMessage(b, f), path, out);
    } else {
      const std::string va = field_text(a, f, -1), vb = field_text(b, f, -1);
      if (va != vb) out.push_back({path, va, vb});
    }
  }
}

}  // namespace

std::optional<int> config_field_line(std::string_view text, std::string_view field_path) {
  config::Config cfg;
  pb::TextFormat::Parser parser;
  CollectFirstError errors;
  parser.RecordErrorsTo(&errors);
  pb::TextFormat::ParseInfoTree tree;
  parser.WriteLocationsTo(&tree);
  pb::io::ArrayInputStream in(text.data(), static_cast<int>(text.size()));
  if (!parser.Parse(&in, &cfg)) return std::nullopt;
  const pb::Descriptor* d = cfg.GetDescriptor();
  const pb::TextFormat::ParseInfoTree* node = &tree;
  std::string_view rest = field_path;
  while (d && node) {
    const auto dot = rest.find('.');
    const std::string name(rest.substr(0, dot));
    const pb::FieldDescriptor* f = d->FindFieldByName(name);
    if (!f) return std::nullopt;
    if (dot == std::string_view::npos) {
      const auto loc = node->GetLocation(f, f->is_repeated() ? 0 : -1);
      if (loc.line < 0) return std::nullopt;
      return loc.line + 1;
    }
    if (f->cpp_type() != pb::FieldDescriptor::CPPTYPE_MESSAGE) return std::nullopt;
    node = node->GetTreeForNested(f, f->is_repeated() ? 0 : -1);
    d = f->message_type();
    rest = rest.substr(dot + 1);
  }
  return std::nullopt;
}

std::vector<ConfigFieldDiff> config_diff(const config::Config& a, const config::Config& b) {
  std::vector<ConfigFieldDiff> out;
  diff_messages(with_defaults(a), with_defaults(b), "", out);
  return out;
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
