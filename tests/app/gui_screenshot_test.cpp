// `skillscope-gui --screenshot`, run as a user runs it: no display, an image, exit codes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/log_builder.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace skillscope {
namespace {

using testing::run_command;
using testing::shell_quote;

std::string gui() { return "env -u DISPLAY -u QT_QPA_PLATFORM " + shell_quote(SKILLSCOPE_GUI_BIN); }
std::string sample() {
  return shell_quote(std::string(SKILLSCOPE_SAMPLE_LOGS) + "/match_seed1.log.gz");
}

TEST(GuiScreenshot, RendersTheFrameAtATimeWithoutADisplay) {
  testing::TempDir dir;
  const std::string out = dir.file("f.png");
  auto r = run_command(gui() + " " + sample() + " --screenshot " + shell_quote(out) +
                       " --at 21.5 --size 800x500 --overlays skill,threat,path");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("at 21.4"), std::string::npos) << r.err;
  const std::string png = testing::read_file(out);
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST(GuiScreenshot, AnSvgNameWritesAnSvgDrawing) {
  testing::TempDir dir;
  const std::string out = dir.file("f.svg");
  auto r = run_command(gui() + " " + sample() + " --screenshot " + shell_quote(out) + " --at 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(testing::read_file(out).find("<svg"), std::string::npos);
}

TEST(GuiScreenshot, AnUnknownOverlayIsAUsageErrorNamingIt) {
  auto r = run_command(gui() + " " + sample() + " --screenshot /tmp/x.png --overlays skill,laser");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("laser"), std::string::npos);
  EXPECT_NE(r.err.find("trail"), std::string::npos);  // the known ones are listed
}

TEST(GuiScreenshot, ABadSizeIsAUsageError) {
  auto r = run_command(gui() + " " + sample() + " --screenshot /tmp/x.png --size huge");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--size"), std::string::npos);
}

TEST(GuiScreenshot, AMissingLogFailsNamingIt) {
  testing::TempDir dir;
  auto r =
      run_command(gui() + " /nonexistent/m.log.gz --screenshot " + shell_quote(dir.file("x.png")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/m.log.gz"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.png")));
}

TEST(GuiScreenshot, APanelRendersTheWholeWindowWithThatPanelInFront) {
  testing::TempDir dir;
  const std::string out = dir.file("w.png");
  const std::string env =
      "XDG_CONFIG_HOME=" + shell_quote(dir.path()) + " XDG_DATA_HOME=" + shell_quote(dir.path());
  auto r = run_command("env " + env + " " + gui() + " " + sample() + " --screenshot " +
                       shell_quote(out) +
                       " --panel events --query 'kind = pass' --at 21.5 --size 1200x800");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("events in front"), std::string::npos) << r.err;
  const std::string png = testing::read_file(out);
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

// Width and height from a PNG's IHDR chunk.
std::pair<unsigned, unsigned> png_size(const std::string& png) {
  auto be32 = [&](std::size_t at) {
    unsigned v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(png.at(at + i));
    return v;
  };
  return {be32(16), be32(20)};
}

TEST(GuiScreenshot, AWindowShotHasExactlyTheAskedSize) {
  testing::TempDir dir;
  const std::string out = dir.file("w.png");
  const std::string env =
      "XDG_CONFIG_HOME=" + shell_quote(dir.path()) + " XDG_DATA_HOME=" + shell_quote(dir.path());
  auto r = run_command("env " + env + " " + gui() + " " + sample() + " --screenshot " +
                       shell_quote(out) + " --panel window --at 21.5 --size 1600x1000");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string png = testing::read_file(out);
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png_size(png), std::make_pair(1600u, 1000u));
}

TEST(GuiScreenshot, ABadPanelQueryFailsNamingTheFieldAndAnUnknownPanelIsAUsageError) {
  testing::TempDir dir;
  const std::string env = "env XDG_CONFIG_HOME=" + shell_quote(dir.path()) +
                          " XDG_DATA_HOME=" + shell_quote(dir.path());
  auto r = run_command(env + " " + gui() + " " + sample() + " --screenshot " +
                       shell_quote(dir.file("w.png")) + " --panel events --query 'speed > 3'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("speed"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("w.png")));
  r = run_command(gui() + " " + sample() + " --screenshot /tmp/x.png --panel radar");
  EXPECT_EQ(r.exit_code, 2);
  r = run_command(gui() + " " + sample() + " --query 'kind = pass'");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(GuiScreenshot, TheVariantPanelRendersWithConfigBAndABadVariantFileFailsBeforeAnyWindow) {
  testing::TempDir dir;
  const std::string env = "env XDG_CONFIG_HOME=" + shell_quote(dir.path()) +
                          " XDG_DATA_HOME=" + shell_quote(dir.path());
  const std::string variant =
      std::string(SKILLSCOPE_SAMPLE_LOGS) + "/../docs/variants/kick_only.pbtxt";
  const std::string out = dir.file("v.png");
  auto r = run_command(env + " " + gui() + " " + sample() + " --variant " + shell_quote(variant) +
                       " --screenshot " + shell_quote(out) +
                       " --panel variant --at 21.5 --size 1200x800");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("variant in front"), std::string::npos) << r.err;
  EXPECT_EQ(testing::read_file(out).substr(1, 3), "PNG");

  const std::string bad = dir.file("bad.pbtxt");
  {
    std::ofstream f(bad);
    f << "skills {\n  sda { delta: 7 }\n}\n";
  }
  r = run_command(gui() + " " + sample() + " --variant " + shell_quote(bad) + " --screenshot " +
                  shell_quote(dir.file("b.png")) + " --panel variant");
  EXPECT_EQ(r.exit_code, 1) << r.err;  // as every command exits on a bad config
  EXPECT_NE(r.err.find("bad.pbtxt: line 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("delta"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("b.png")));
}

}  // namespace
}  // namespace skillscope
