#include "core/config/checked_config.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "analyzers/config_from_proto.h"
#include "core/sim/sim_config_io.h"
#include "core/skills/config_io.h"

namespace skillscope::project {

Result<std::string> read_config_text(const std::string& path) {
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
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxConfigBytes) {
    return Error::of(ErrorCode::kInvalidConfig, path, std::nullopt,
                     "is " + std::to_string(size) + " bytes; a config file is at most " +
                         std::to_string(kMaxConfigBytes) + " bytes");
  }
  std::ifstream f(path, std::ios::binary);
  if (!f)
    return Error::of(ErrorCode::kInvalidConfig, path, std::nullopt, "cannot open config file");
  std::ostringstream text;
  text << f.rdbuf();
  return text.str();
}

Result<config::Config> checked_config(std::optional<std::string_view> text,
                                      const std::string& source) {
  config::Config cfg;
  if (text) {
    auto parsed = skills::parse_config_text(*text, source);
    if (!parsed) return std::move(Error(parsed.error())).with_code(ErrorCode::kInvalidConfig);
    cfg = std::move(parsed.value());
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

}  // namespace skillscope::project
