// The house rules on libraries (docs/architecture.md), checked by library, not by folder:
// the build writes a manifest (SKILLSCOPE_LIBRARY_MANIFEST, from skillscope_library in the
// top CMakeLists.txt) with each library's sources, public and private headers and links.
// A library includes only its own headers and the public headers of the libraries it sees
// (those it links, and what they pass on PUBLIC); a private header is its library's alone;
// every engine file belongs to exactly one library.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace skillscope::testing {
namespace {

namespace fs = std::filesystem;

struct Library {
  std::set<std::string> sources, public_headers, private_headers;
  std::set<std::string> links, public_links, external;
  bool owns(const std::string& f) const {
    return sources.count(f) || public_headers.count(f) || private_headers.count(f);
  }
};

using Manifest = std::map<std::string, Library>;

const Manifest& manifest() {
  static const Manifest m = [] {
    Manifest out;
    std::ifstream in(SKILLSCOPE_LIBRARY_MANIFEST);
    std::string line;
    Library* lib = nullptr;
    while (std::getline(in, line)) {
      const auto sp = line.find(' ');
      if (sp == std::string::npos) continue;
      const std::string kind = line.substr(0, sp), value = line.substr(sp + 1);
      if (kind == "library") {
        lib = &out[value];
        continue;
      }
      if (!lib) continue;
      if (kind == "source") lib->sources.insert(value);
      if (kind == "public") lib->public_headers.insert(value);
      if (kind == "private") lib->private_headers.insert(value);
      if (kind == "link") lib->links.insert(value);
      if (kind == "public_link") lib->public_links.insert(value);
      if (kind == "external") lib->external.insert(value);
    }
    return out;
  }();
  return m;
}

struct Include {
  int line = 0;
  std::string path;
};

std::vector<Include> includes_of(const std::string& file) {
  static const std::regex include_re(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::vector<Include> out;
  std::ifstream in(std::string(SKILLSCOPE_SOURCE_DIR) + "/" + file);
  std::string line;
  std::smatch m;
  for (int n = 1; std::getline(in, line); ++n) {
    if (std::regex_search(line, m, include_re)) out.push_back({n, m[1]});
  }
  return out;
}

// The library (or program) a file belongs to, "" for none.
std::string owner_of(const Manifest& m, const std::string& file) {
  for (const auto& [name, lib] : m) {
    if (lib.owns(file)) return name;
  }
  return "";
}

// What `name` may include: itself, what it links, and what those pass on PUBLIC (and so
// on), as the compiler's include paths would have it with one include folder per library.
std::set<std::string> visible_from(const Manifest& m, const std::string& name) {
  std::set<std::string> seen = {name};
  std::vector<std::string> todo(m.at(name).links.begin(), m.at(name).links.end());
  while (!todo.empty()) {
    const std::string l = todo.back();
    todo.pop_back();
    if (!seen.insert(l).second || !m.count(l)) continue;
    for (const auto& p : m.at(l).public_links) todo.push_back(p);
  }
  return seen;
}

// Every library it links, PUBLIC or PRIVATE, through every level.
std::set<std::string> linked_closure(const std::string& name) {
  std::set<std::string> seen;
  std::vector<std::string> todo(manifest().at(name).links.begin(), manifest().at(name).links.end());
  while (!todo.empty()) {
    const std::string l = todo.back();
    todo.pop_back();
    if (!seen.insert(l).second || !manifest().count(l)) continue;
    for (const auto& p : manifest().at(l).links) todo.push_back(p);
  }
  return seen;
}

// The engine's and the programs' own files, relative to the source root.
std::vector<std::string> engine_files() {
  const std::string root = SKILLSCOPE_SOURCE_DIR;
  std::vector<std::string> out;
  for (const char* dir : {"core", "analyzers", "ui", "app"}) {
    for (const auto& e : fs::recursive_directory_iterator(root + "/" + dir)) {
      const auto ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
      const std::string rel = e.path().string().substr(root.size() + 1);
      // Without the GUI (-DSKILLSCOPE_BUILD_GUI=OFF) its files are in no library.
      if (!SKILLSCOPE_WITH_GUI && (rel.rfind("ui/", 0) == 0 || rel == "app/gui_main.cpp")) continue;
      out.push_back(rel);
    }
  }
  return out;
}

TEST(HouseRules, TheManifestNamesEveryLibraryWithItsHeaders) {
  for (const char* lib :
       {"skillscope_common", "skillscope_log", "skillscope_motion", "skillscope_world",
        "skillscope_skills", "skillscope_sim", "skillscope_analyzers", "skillscope_config",
        "skillscope_compare", "skillscope_compare_rollouts", "skillscope_replay",
        "skillscope_commands", "skillscope"}) {
    ASSERT_TRUE(manifest().count(lib)) << lib << " is not in " << SKILLSCOPE_LIBRARY_MANIFEST;
    EXPECT_FALSE(manifest().at(lib).sources.empty()) << lib;
  }
  if (SKILLSCOPE_WITH_GUI) {
    EXPECT_TRUE(manifest().count("skillscope_ui"));
    EXPECT_TRUE(manifest().count("skillscope-gui"));
  }
  EXPECT_TRUE(manifest().at("skillscope_world").public_headers.count("core/world/world_frame.h"));
}

TEST(HouseRules, EveryEngineFileBelongsToExactlyOneLibrary) {
  int checked = 0;
  for (const std::string& f : engine_files()) {
    int owners = 0;
    for (const auto& [name, lib] : manifest()) owners += lib.owns(f) ? 1 : 0;
    EXPECT_EQ(owners, 1) << f << " belongs to " << owners << " libraries";
    ++checked;
  }
  EXPECT_GT(checked, 300);
}

// Every include of a library's files that reaches a library it does not see, or a
// private header of another library; `checked` counts the project includes looked at.
std::vector<std::string> include_violations(
    const Manifest& m, const std::function<std::vector<Include>(const std::string&)>& includes,
    int& checked) {
  std::vector<std::string> out;
  for (const auto& [name, lib] : m) {
    const auto visible = visible_from(m, name);
    std::set<std::string> files = lib.sources;
    files.insert(lib.public_headers.begin(), lib.public_headers.end());
    files.insert(lib.private_headers.begin(), lib.private_headers.end());
    for (const std::string& f : files) {
      for (const Include& inc : includes(f)) {
        const std::string target = owner_of(m, inc.path);
        if (target.empty()) continue;  // generated protobuf headers
        ++checked;
        if (target == name) continue;
        const std::string at = f + ":" + std::to_string(inc.line) + ": " + name + " includes " +
                               inc.path + " of " + target;
        if (!visible.count(target)) out.push_back(at + ", which it does not link");
        if (!m.at(target).public_headers.count(inc.path)) out.push_back(at + ", a private header");
      }
    }
  }
  return out;
}

TEST(HouseRules, TheCheckFindsAnUnlinkedLibraryAndAnotherLibrarysPrivateHeader) {
  Manifest m;
  m["a"].sources = {"a/x.cpp"};
  m["a"].links = {"b"};
  m["b"].public_headers = {"b/pub.h"};
  m["b"].private_headers = {"b/priv.h"};
  m["b"].links = {"c"};  // PRIVATE: a does not see c
  m["c"].public_headers = {"c/q.h"};
  const std::map<std::string, std::vector<Include>> inc = {
      {"a/x.cpp", {{1, "b/pub.h"}, {2, "b/priv.h"}, {3, "c/q.h"}, {4, "x.pb.h"}}}};
  int checked = 0;
  const auto found = include_violations(
      m,
      [&](const std::string& f) {
        const auto it = inc.find(f);
        return it == inc.end() ? std::vector<Include>{} : it->second;
      },
      checked);
  EXPECT_EQ(checked, 3);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_NE(found[0].find("a/x.cpp:2: a includes b/priv.h of b, a private header"),
            std::string::npos)
      << found[0];
  EXPECT_NE(found[1].find("a/x.cpp:3: a includes c/q.h of c, which it does not link"),
            std::string::npos)
      << found[1];
  m["b"].public_links = {"c"};  // PUBLIC: now a sees c
  checked = 0;
  EXPECT_EQ(
      include_violations(
          m,
          [&](const std::string& f) { return inc.count(f) ? inc.at(f) : std::vector<Include>{}; },
          checked)
          .size(),
      1u);
}

TEST(HouseRules, EachLibraryIncludesOnlyItsOwnHeadersAndThePublicHeadersOfWhatItSees) {
  int checked = 0;
  for (const std::string& v : include_violations(manifest(), includes_of, checked))
    ADD_FAILURE() << v;
  EXPECT_GT(checked, 700);
}

TEST(HouseRules, PrivateHeadersAreDeclaredAndIncludedOnlyByTheirOwnLibrary) {
  const std::map<std::string, std::string> declared = {
      {"core/log/inflater.h", "skillscope_log"},
      {"core/log/posix_file.h", "skillscope_log"},
      {"core/sim/box2d_bodies.h", "skillscope_sim"},
      {"analyzers/store/content_hash.h", "skillscope_analyzers"},
      {"analyzers/store/schema.h", "skillscope_analyzers"},
      {"core/config/checked_config.h", "skillscope_config"},
  };
  for (const auto& [header, lib] : declared) {
    ASSERT_TRUE(manifest().count(lib)) << lib;
    EXPECT_TRUE(manifest().at(lib).private_headers.count(header)) << header << " of " << lib;
  }
  for (const std::string& f : engine_files()) {
    for (const Include& inc : includes_of(f)) {
      for (const auto& [name, lib] : manifest()) {
        if (!lib.private_headers.count(inc.path)) continue;
        EXPECT_TRUE(lib.owns(f)) << f << ":" << inc.line << " includes " << inc.path
                                 << ", a private header of " << name;
      }
    }
  }
}

TEST(HouseRules, OnlyTheSimulatorLinksBox2DAndTheAnalyzersAndCompareDoNotLinkIt) {
  for (const auto& [name, lib] : manifest()) {
    for (const auto& e : lib.external) {
      if (e.find("box2d") != std::string::npos) EXPECT_EQ(name, "skillscope_sim") << e;
    }
  }
  for (const char* lib : {"skillscope_analyzers", "skillscope_compare", "skillscope_fit_play"}) {
    EXPECT_FALSE(linked_closure(lib).count("skillscope_sim")) << lib << " links the simulator";
  }
  EXPECT_TRUE(linked_closure("skillscope_compare_rollouts").count("skillscope_sim"));
}

TEST(HouseRules, NoLibraryButTheProgramsLinksTheCommands) {
  for (const auto& [name, lib] : manifest()) {
    if (name == "skillscope" || name == "skillscope-gui" || name == "skillscope_commands") continue;
    EXPECT_FALSE(linked_closure(name).count("skillscope_commands"))
        << name << " links the command line's library";
  }
}

}  // namespace
}  // namespace skillscope::testing
