#include "core/config/project_config.h"

#include "analyzers/config_from_proto.h"
#include "core/config/checked_config.h"
#include "core/skills/config_io.h"
#include "core/world/fusion_config_io.h"

namespace skillscope::project {
namespace {

// A field's range error names the line that sets it as well ("line 3: skills.sda.delta =
// ..."); the message starts with the field's text-format path.
Error with_field_line(Error e, std::string_view text) {
  if (e.code != ErrorCode::kInvalidConfig || e.message.rfind("line ", 0) == 0) return e;
  const std::string field = e.message.substr(0, e.message.find_first_of(" :"));
  if (field.find('.') == std::string::npos) return e;
  if (auto line = skills::config_field_line(text, field))
    e.message = "line " + std::to_string(*line) + ": " + e.message;
  return e;
}

// The file's parts, validated alike, as typed configurations.
Result<ProjectConfig> typed(config::Config proto, const std::string& source) {
  ProjectConfig out;
  out.proto = std::move(proto);
  auto sim = sim::sim_settings_from(out.proto.sim(), source);
  if (!sim) return Error(sim.error()).with_code(ErrorCode::kInvalidConfig);
  if (Status st = world::validate_fusion_config(out.proto.fusion(), source); !st) {
    return Error(st.error()).with_code(ErrorCode::kInvalidConfig);
  }
  out.hash = skills::config_hash_hex(out.proto);
  out.skills = skills::SkillsConfig::from_proto(out.proto.skills());
  out.analyzers = analyzers::analyzer_config_from(out.proto.analyzers());
  out.sim = std::move(sim.value());
  out.fusion = world::fusion_config_from(out.proto.fusion());
  return out;
}

}  // namespace

Result<ProjectConfig> load_project_config(const std::string& path) {
  if (path.empty()) {
    auto checked = checked_config(std::nullopt, "defaults");
    if (!checked) return checked.error();
    return typed(std::move(checked.value()), "defaults");
  }
  // The text is read once: parsed, and searched for the line of a field an error names.
  auto text = read_config_text(path);
  if (!text) return text.error();
  auto checked = checked_config(*text, path);
  if (!checked) return with_field_line(checked.error(), *text);
  auto r = typed(std::move(checked.value()), path);
  if (!r) return with_field_line(r.error(), *text);
  return r;
}

}  // namespace skillscope::project

namespace skillscope::project {

Result<config::SimConfig> load_sim_part(const std::string& path) {
  auto text = read_config_text(path);
  if (!text) return text.error();
  // The part is the sim part of a project config: parsed and checked as one, on the same
  // lines (the wrapper opens on the part's first line).
  const std::string wrapped = "sim { " + *text + "\n}";
  auto checked = checked_config(wrapped, path);
  if (!checked) return with_field_line(checked.error(), wrapped);
  return checked->sim();
}

}  // namespace skillscope::project
