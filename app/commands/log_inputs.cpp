#include "app/commands/log_inputs.h"

#include <algorithm>
#include <filesystem>

namespace skillscope::app {
namespace {

bool looks_like_log_name(const std::filesystem::path& p) {
  const std::string n = p.filename().string();
  auto ends = [&](const std::string& s) {
    return n.size() >= s.size() && n.compare(n.size() - s.size(), s.size(), s) == 0;
  };
  return ends(".log") || ends(".log.gz") || ends(".gz");
}

}  // namespace

std::vector<std::string> expand_log_inputs(const std::vector<std::string>& inputs,
                                           std::vector<std::string>& missing) {
  std::vector<std::string> out;
  for (const auto& in : inputs) {
    std::error_code ec;
    if (std::filesystem::is_directory(in, ec)) {
      for (const auto& e : std::filesystem::directory_iterator(in, ec))
        if (e.is_regular_file() && looks_like_log_name(e.path())) out.push_back(e.path().string());
    } else if (std::filesystem::exists(in, ec)) {
      out.push_back(in);
    } else {
      missing.push_back(in);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace skillscope::app
