// The house rules on libraries (docs/architecture.md): a library includes only the headers
// of the libraries it links, and a library's private headers are included by that library
// (and its tests) alone.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace skillscope::testing {
namespace {

namespace fs = std::filesystem;

// Each library folder and the library folders its sources may include (its own included),
// as linked in the CMakeLists: app -> analyzers -> skills -> world -> log -> common, with
// motion beside; the simulator is linked by the app, not by the analyzers.
const std::map<std::string, std::set<std::string>>& allowed() {
  static const std::map<std::string, std::set<std::string>> m = {
      {"core/common", {"core/common"}},
      {"core/log", {"core/common", "core/log"}},
      {"core/motion", {"core/common", "core/motion"}},
      {"core/world", {"core/common", "core/log", "core/world"}},
      {"core/skills", {"core/common", "core/log", "core/world", "core/motion", "core/skills"}},
      {"core/sim",
       {"core/common", "core/log", "core/world", "core/motion", "core/skills", "core/sim"}},
      {"analyzers",
       {"core/common", "core/log", "core/world", "core/motion", "core/skills", "analyzers"}},
      {"analyzers/replay",
       {"core/common", "core/log", "core/world", "core/motion", "core/skills", "analyzers",
        "analyzers/compare", "analyzers/replay"}},
      {"analyzers/compare",
       {"core/common", "core/log", "core/world", "core/motion", "core/skills", "analyzers",
        "analyzers/compare"}},
      {"ui",
       {"core/common", "core/log", "core/world", "core/motion", "core/skills", "analyzers",
        "analyzers/replay", "ui"}},
  };
  return m;
}

// Headers no other library includes: implementation details behind a library's public
// headers (Box2D stays inside core/sim; zlib and ISA-L inside core/log).
const std::map<std::string, std::string>& private_headers() {
  static const std::map<std::string, std::string> m = {
      {"core/log/inflater.h", "core/log"},       {"core/log/posix_file.h", "core/log"},
      {"core/sim/box2d_bodies.h", "core/sim"},   {"analyzers/store/content_hash.h", "analyzers"},
      {"analyzers/store/schema.h", "analyzers"},
  };
  return m;
}

// The library folder of an included path ("core/world/x.h" -> "core/world"), or "": the
// longest that matches ("analyzers/replay/x.h" is the replay's, not the analyzers').
std::string library_of(const std::string& include) {
  std::string best;
  for (const auto& [lib, _] : allowed()) {
    if (include.rfind(lib + "/", 0) == 0 && lib.size() > best.size()) best = lib;
  }
  return best;
}

struct Include {
  std::string file;
  int line = 0;
  std::string path;
};

std::vector<Include> project_includes(const fs::path& dir) {
  static const std::regex include_re(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::vector<Include> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
    std::ifstream in(e.path());
    std::string line;
    std::smatch m;
    for (int n = 1; std::getline(in, line); ++n) {
      if (std::regex_search(line, m, include_re)) out.push_back({e.path().string(), n, m[1]});
    }
  }
  return out;
}

TEST(HouseRules, EachLibraryIncludesOnlyTheLibrariesItLinks) {
  const std::string root = SKILLSCOPE_SOURCE_DIR;
  int checked = 0;
  for (const auto& [lib, may_include] : allowed()) {
    for (const Include& inc : project_includes(root + "/" + lib)) {
      if (library_of(inc.file.substr(root.size() + 1)) != lib) continue;  // a sub-library's file
      const std::string target = library_of(inc.path);
      if (target.empty()) continue;  // generated protobuf headers, "app/..." is caught below
      ++checked;
      EXPECT_TRUE(may_include.count(target))
          << inc.file << ":" << inc.line << ": " << lib << " includes " << inc.path;
    }
    for (const Include& inc : project_includes(root + "/" + lib)) {
      EXPECT_NE(inc.path.rfind("app/", 0), 0u) << inc.file << ":" << inc.line;
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(HouseRules, PrivateHeadersAreIncludedOnlyByTheirOwnLibrary) {
  const std::string root = SKILLSCOPE_SOURCE_DIR;
  for (const char* dir : {"core", "analyzers", "ui", "app"}) {
    for (const Include& inc : project_includes(root + "/" + dir)) {
      const auto it = private_headers().find(inc.path);
      if (it == private_headers().end()) continue;
      const std::string own = root + "/" + it->second + "/";
      EXPECT_EQ(inc.file.rfind(own, 0), 0u)
          << inc.file << ":" << inc.line << " includes the private header " << inc.path;
    }
  }
  for (const auto& [header, lib] : private_headers()) {
    EXPECT_TRUE(fs::exists(root + "/" + header)) << header;
  }
}

}  // namespace
}  // namespace skillscope::testing
