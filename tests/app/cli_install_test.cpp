// The install: `cmake --install` into a temporary prefix gives tools that run on the
// installed sample logs, a bash completion, manual pages and the GUI's desktop entry; the
// Debian package (`cpack -G DEB`) holds them and declares its runtime dependencies.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace skillscope {
namespace {

using testing::run_command;
using testing::shell_quote;
using testing::TempDir;

namespace fs = std::filesystem;

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// One install per test executable: the prefix is shared by the tests below.
class Installed : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    prefix_ = dir_->file("prefix");
    const auto r =
        run_command(shell_quote(SKILLSCOPE_CMAKE) + " --install " +
                    shell_quote(SKILLSCOPE_BUILD_DIR) + " --prefix " + shell_quote(prefix_));
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string path(const std::string& rel) { return prefix_ + "/" + rel; }
  static TempDir* dir_;
  static std::string prefix_;
};
TempDir* Installed::dir_ = nullptr;
std::string Installed::prefix_;

TEST_F(Installed, TheInstalledToolAnalysesAndReportsAnInstalledSampleLog) {
  const std::string bin = shell_quote(path("bin/skillscope"));
  const std::string log = shell_quote(path("share/skillscope/sample_logs/match_seed1.log.gz"));
  const std::string db = shell_quote(dir_->file("i.db"));
  auto a = run_command(bin + " analyze " + log + " --db " + db + " -q");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  auto s = run_command(bin + " stats --db " + db);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("| Skill | Total # of uses (Success/Total) |"), std::string::npos);
  auto r = run_command(bin + " report " + log + " --variant " +
                       shell_quote(path("share/skillscope/variants/kick_only.pbtxt")) + " -o " +
                       shell_quote(dir_->file("r.html")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(dir_->file("r.html")).find("id=\"comparison\""), std::string::npos);
}

TEST_F(Installed, TheInstalledGuiRendersAnInstalledSampleLogWhenBuilt) {
  if (!fs::exists(path("bin/skillscope-gui"))) GTEST_SKIP() << "skillscope-gui was not built";
  auto r = run_command("QT_QPA_PLATFORM=offscreen " + shell_quote(path("bin/skillscope-gui")) +
                       " " + shell_quote(path("share/skillscope/sample_logs/match_seed1.log.gz")) +
                       " --screenshot " + shell_quote(dir_->file("g.png")) + " --at 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(fs::file_size(dir_->file("g.png")), 1000u);
  EXPECT_TRUE(fs::exists(path("share/applications/skillscope-gui.desktop")));
  EXPECT_TRUE(fs::exists(path("share/icons/hicolor/scalable/apps/skillscope.svg")));
  EXPECT_TRUE(fs::exists(path("share/mime/packages/skillscope-log.xml")));
  const std::string desktop = slurp(path("share/applications/skillscope-gui.desktop"));
  EXPECT_NE(desktop.find("\nExec=skillscope-gui %f\n"), std::string::npos);
  EXPECT_NE(desktop.find("\nIcon=skillscope\n"), std::string::npos);
  EXPECT_NE(desktop.find("application/x-skillscope-log"), std::string::npos);
}

TEST_F(Installed, DocsVariantsAndManualPagesAreInstalled) {
  EXPECT_TRUE(fs::exists(path("share/doc/skillscope/README.md")));
  EXPECT_TRUE(fs::exists(path("share/doc/skillscope/cli.md")));
  EXPECT_TRUE(fs::exists(path("share/doc/skillscope/report.md")));
  EXPECT_TRUE(fs::exists(path("share/skillscope/variants/kick_only.pbtxt")));
  if (run_command("command -v help2man").exit_code != 0) GTEST_SKIP() << "no help2man";
  const std::string man = slurp(path("share/man/man1/skillscope.1"));
  EXPECT_NE(man.find("skillscope report"), std::string::npos);
}

// Completes `skillscope WORDS...` (the last word is the one being typed) in a bash that
// sourced the installed script.
std::string complete_words(const std::string& script, const std::string& words, int cword) {
  const auto r =
      run_command("bash -c " + shell_quote("source " + shell_quote(script) +
                                           " && complete -p skillscope && COMP_WORDS=(" + words +
                                           ") && COMP_CWORD=" + std::to_string(cword) +
                                           " && _skillscope && echo \"${COMPREPLY[*]}\""));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

TEST_F(Installed, BashCompletionCompletesCommandsOptionsAndValues) {
  const std::string script = path("share/bash-completion/completions/skillscope");
  ASSERT_TRUE(fs::exists(script));
  const std::string commands = complete_words(script, "skillscope re", 1);
  EXPECT_NE(commands.find("complete -o bashdefault -o default -F _skillscope skillscope"),
            std::string::npos)
      << commands;
  EXPECT_NE(commands.find("report"), std::string::npos);
  EXPECT_NE(complete_words(script, "skillscope report --va", 2).find("--variant"),
            std::string::npos);
  EXPECT_NE(complete_words(script, "skillscope stats --format ''", 3).find("md csv latex json"),
            std::string::npos);
  EXPECT_NE(complete_words(script, "skillscope sim table", 2).find("table2 table3"),
            std::string::npos);
}

// The package, built into a temporary folder (a few seconds: the binaries are stripped
// and gzip-compressed).
TEST(CliPackage, DebHoldsTheToolsDataAndDeclaresItsRuntimeDependencies) {
  if (run_command("command -v cpack && command -v dpkg-deb").exit_code != 0)
    GTEST_SKIP() << "no cpack or dpkg-deb";
  TempDir dir;
  const auto r =
      run_command("cd " + shell_quote(SKILLSCOPE_BUILD_DIR) + " && " +
                  shell_quote(SKILLSCOPE_CPACK) + " -G DEB -B " + shell_quote(dir.path()));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::string deb;
  for (const auto& e : fs::directory_iterator(dir.path()))
    if (e.path().extension() == ".deb") deb = e.path().string();
  ASSERT_FALSE(deb.empty()) << r.out;
  const auto list = run_command("dpkg-deb -c " + shell_quote(deb));
  ASSERT_EQ(list.exit_code, 0) << list.err;
  for (const char* f :
       {"./usr/bin/skillscope", "./usr/share/skillscope/sample_logs/match_seed1.log.gz",
        "./usr/share/skillscope/variants/kick_only.pbtxt", "./usr/share/doc/skillscope/cli.md",
        "./usr/share/bash-completion/completions/skillscope"})
    EXPECT_NE(list.out.find(f), std::string::npos) << f;
  if (fs::exists(std::string(SKILLSCOPE_BUILD_DIR) + "/app/skillscope-gui")) {
    for (const char* f :
         {"./usr/bin/skillscope-gui", "./usr/share/applications/skillscope-gui.desktop",
          "./usr/share/icons/hicolor/scalable/apps/skillscope.svg"})
      EXPECT_NE(list.out.find(f), std::string::npos) << f;
  }
  const auto depends = run_command("dpkg-deb -f " + shell_quote(deb) + " Depends");
  ASSERT_EQ(depends.exit_code, 0) << depends.err;
  for (const char* p : {"libprotobuf32", "libsqlite3-0", "zlib1g", "libisal2", "libbox2d2",
                        "libxxhash0", "libstdc++6", "libqt6widgets6"})
    EXPECT_NE(depends.out.find(p), std::string::npos) << p << " in " << depends.out;
  EXPECT_EQ(run_command("dpkg-deb -f " + shell_quote(deb) + " Package").out, "skillscope\n");
}

}  // namespace
}  // namespace skillscope
