#include "app/commands/project_config.h"

#include <fstream>
#include <sstream>

#include "analyzers/config_from_proto.h"
#include "app/commands/checked_config.h"
#include "core/skills/config_io.h"
#include "core/world/fusion_config_io.h"

namespace skillscope::app {
namespace {

// A field's range error names the line that sets it as well ("line 3: skills.sda.delta =
// ..."); the message starts with the field's text-format path.
Error with_field_line(Error e, const std::string& path) {
  if (path.empty() || e.code != ErrorCode::kInvalidConfig || e.message.rfind("line ", 0) == 0)
    return e;
  const std::string field = e.message.substr(0, e.message.find_first_of(" :"));
  if (field.find('.') == std::string::npos) return e;
  std::ifstream f(path, std::ios::binary);
  std::ostringstream text;
  text << f.rdbuf();
  if (auto line = skills::config_field_line(text.str(), field))
    e.message = "line " + std::to_string(*line) + ": " + e.message;
  return e;
}

Result<ProjectConfig> load_unlocated(const std::string& path) {
  // A regular file, parsed, its skills, analyzers and simulator parts validated.
  auto checked = load_checked_config(path);
  if (!checked) return checked.error();
  ProjectConfig out;
  out.proto = std::move(checked.value());
  const std::string source = path.empty() ? "defaults" : path;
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
  auto r = load_unlocated(path);
  if (!r) return with_field_line(r.error(), path);
  return r;
}

}  // namespace skillscope::app
