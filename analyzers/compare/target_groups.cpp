#include "analyzers/compare/target_groups.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

#include <algorithm>
#include <string>

#include "core/skills/config_io.h"

namespace skillscope::analyzers {

std::vector<std::size_t> planner_target_groups(const std::vector<config::Config>& configs) {
  std::vector<std::string> keys;
  std::vector<std::size_t> groups;
  for (const auto& c : configs) {
    config::SkillsConfig s = skills::with_defaults(c).skills();
    s.clear_sda();
    std::string key;
    {
      google::protobuf::io::StringOutputStream os(&key);
      google::protobuf::io::CodedOutputStream cos(&os);
      cos.SetSerializationDeterministic(true);
      s.SerializeToCodedStream(&cos);
    }
    auto it = std::find(keys.begin(), keys.end(), key);
    groups.push_back(static_cast<std::size_t>(it - keys.begin()));
    if (it == keys.end()) keys.push_back(std::move(key));
  }
  return groups;
}

}  // namespace skillscope::analyzers
