// Fuzz target: the config text parser with every validator; a config that passes prints
// and parses back to the same config hash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "analyzers/config_from_proto.h"
#include "core/sim/sim_config_io.h"
#include "core/skills/config_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto cfg = skillscope::skills::parse_config_text(text, "fuzz.pbtxt");
  if (!cfg) return 0;
  if (!skillscope::analyzers::validate_analyzer_config(cfg->analyzers(), "fuzz.pbtxt")) return 0;
  auto sim = skillscope::sim::sim_settings_from(cfg->sim(), "fuzz.pbtxt");
  if (!sim) return 0;
  (void)skillscope::analyzers::analyzer_config_from(cfg->analyzers());
  const std::string printed = skillscope::skills::config_to_text(*cfg);
  auto again = skillscope::skills::parse_config_text(printed, "printed.pbtxt");
  if (!again) std::abort();  // what we print must parse and validate
  if (skillscope::skills::config_hash(*again) != skillscope::skills::config_hash(*cfg))
    std::abort();
  return 0;
}
