// Reading, validating, printing and hashing the project's config (protobuf text format).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>
#include <string_view>

#include "core/common/result.h"
#include "skillscope_config.pb.h"

namespace skillscope::skills {

// Parses text format; malformed text and unknown fields are errors with line and column.
// The result is validated (validate_config) before it is returned.
Result<config::Config> parse_config_text(std::string_view text, const std::string& source);
Result<config::Config> load_config_file(const std::string& path);

// Range checks on every field; the error names the field, e.g. "skills.sda.delta".
Status validate_config(const config::Config& cfg, const std::string& source);

// A copy with every unset field set to its default, recursively: what actually runs.
config::Config with_defaults(const config::Config& cfg);

// One field whose value differs between two configs (defaults filled in), by its
// text-format path ("skills.sda.delta") with both values as text format prints them.
struct ConfigFieldDiff {
  std::string field;
  std::string a, b;
};
// The fields of with_defaults(a) and with_defaults(b) that differ, in field-number order:
// `skillscope config diff`.
std::vector<ConfigFieldDiff> config_diff(const config::Config& a, const config::Config& b);

// The 1-based line of `text` (a config in text format) that sets the field at
// `field_path` ("skills.sda.delta"); nullopt when the text does not parse or does not
// set it. Lets a range error name the line as well as the field.
std::optional<int> config_field_line(std::string_view text, std::string_view field_path);

// Text format of with_defaults(cfg): `skillscope config --defaults` prints this.
std::string config_to_text(const config::Config& cfg);

// FNV-1a 64 of the deterministic binary serialization of with_defaults(cfg): equal for
// configs that run the same, whether a value is given or defaulted.
std::uint64_t config_hash(const config::Config& cfg);
std::string config_hash_hex(const config::Config& cfg);  // 16 lowercase hex digits

}  // namespace skillscope::skills
