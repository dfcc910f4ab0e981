#include "app/commands/checked_config.h"

#include <filesystem>

#include "analyzers/config_from_proto.h"
#include "core/sim/sim_config_io.h"
#include "core/skills/config_io.h"

namespace skillscope::app {

Result<config::Config> load_checked_config(const std::string& path) {
  config::Config cfg;
  const std::string source = path.empty() ? "defaults" : path;
  if (!path.empty()) {
    std::error_code ec;
    const auto st = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(st)) {
      return Error::of(ErrorCode::kNotFound, path, std::nullopt, "no such config file");
    }
    if (!std::filesystem::is_regular_file(st)) {
      return Error::of(ErrorCode::kInvalidConfig, path, std::nullopt,
                       std::filesystem::is_directory(st)
                           ? "is a directory, not a config file"
                           : "is not a regular file, not a config file");
    }
    auto loaded = skills::load_config_file(path);
    if (!loaded) return std::move(Error(loaded.error())).with_code(ErrorCode::kInvalidConfig);
    cfg = std::move(loaded.value());
  }
  if (Status s = skills::validate_config(cfg, source); !s)
    return Error(s.error()).with_code(ErrorCode::kInvalidConfig);
  if (Status s = analyzers::validate_analyzer_config(cfg.analyzers(), source); !s) {
    return Error(s.error()).with_code(ErrorCode::kInvalidConfig);
  }
  if (Status s = sim::validate_sim_config(cfg.sim(), source); !s) {
    return Error(s.error()).with_code(ErrorCode::kInvalidConfig);
  }
  return cfg;
}

}  // namespace skillscope::app
