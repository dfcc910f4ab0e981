// The house rule: core/ and analyzers/ never include a Qt header.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace {

TEST(HouseRules, EngineAndAnalyzersIncludeNoQtHeader) {
  const std::regex qt_include(R"re(^\s*#\s*include\s*[<"]Q[A-Za-z])re");
  int files = 0;
  for (const char* dir : {"core", "analyzers"}) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(
             std::string(SKILLSCOPE_SOURCE_DIR) + "/" + dir)) {
      const auto ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
      ++files;
      std::ifstream in(e.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        EXPECT_FALSE(std::regex_search(line, qt_include)) << e.path() << ":" << n << ": " << line;
      }
    }
  }
  EXPECT_GT(files, 50);
}

}  // namespace
