// The config library's private steps of reading a config: the file's text, read once, then
// parsed and every part validated (skills, analyzers, simulator), so that `config --check`
// and the commands that run a config accept exactly the same files.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/common/result.h"
#include "skillscope_config.pb.h"

namespace skillscope::project {

// A config file is a few kilobytes of text; one larger than this is refused unread.
inline constexpr std::uintmax_t kMaxConfigBytes = 1 << 20;

// The text of the config file `path`. A path that is not a regular file (a folder, a
// missing file) or that is larger than kMaxConfigBytes is an error.
Result<std::string> read_config_text(const std::string& path);

// `text` parsed (none: the defaults) with every field checked; errors name `source`.
Result<config::Config> checked_config(std::optional<std::string_view> text,
                                      const std::string& source);

}  // namespace skillscope::project
