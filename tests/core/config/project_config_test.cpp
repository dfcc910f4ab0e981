// The one project-config loader: the defaults, files it refuses and how it names what is
// wrong (file, line, field), each part validated alike.
#include "core/config/project_config.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/config/checked_config.h"
#include "tests/support/temp_dir.h"

namespace skillscope::project {
namespace {

std::string write(const testing::TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.file(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(ProjectConfig, NoPathGivesTheDefaultsWithTheirHash) {
  auto a = load_project_config("");
  ASSERT_TRUE(a.ok()) << a.error().to_string();
  EXPECT_EQ(a->hash.size(), 16u);
  testing::TempDir dir;
  auto b = load_project_config(write(dir, "empty.pbtxt", ""));
  ASSERT_TRUE(b.ok()) << b.error().to_string();
  EXPECT_EQ(a->hash, b->hash);  // an empty file is the defaults
}

TEST(ProjectConfig, AMissingFileAndAFolderAreRefusedWithTheirKind) {
  testing::TempDir dir;
  auto missing = load_project_config(dir.file("nope.pbtxt"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kNotFound);
  auto folder = load_project_config(dir.path());
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error().code, ErrorCode::kInvalidConfig);
  EXPECT_NE(folder.error().to_string().find("is a directory"), std::string::npos);
}

TEST(ProjectConfig, AFileLargerThanAConfigIsRefusedUnread) {
  testing::TempDir dir;
  const std::string path =
      write(dir, "huge.pbtxt", std::string(static_cast<std::size_t>(kMaxConfigBytes) + 1, ' '));
  auto r = load_project_config(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidConfig);
  EXPECT_NE(r.error().to_string().find("a config file is at most 1048576 bytes"), std::string::npos)
      << r.error().to_string();
}

TEST(ProjectConfig, AFieldOutOfRangeIsNamedWithItsLine) {
  testing::TempDir dir;
  const std::string path =
      write(dir, "bad.pbtxt", "# a variant\nskills {\n  sda { delta: 7 }\n}\n");
  auto r = load_project_config(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidConfig);
  const std::string msg = r.error().to_string();
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 3: skills.sda.delta"), std::string::npos) << msg;
}

TEST(ProjectConfig, EveryPartIsValidatedAlike) {
  testing::TempDir dir;
  for (const char* text :
       {"analyzers { possession { hold_time: -1 } }", "sim { experiment { steal_time: -1 } }",
        "fusion { robot_meas_sigma_m: -1 }"}) {
    auto r = load_project_config(write(dir, "part.pbtxt", text));
    EXPECT_FALSE(r.ok()) << text;
    if (!r.ok()) {
      EXPECT_EQ(r.error().code, ErrorCode::kInvalidConfig) << text;
    }
  }
}

TEST(ProjectConfig, TheTypedPartsFollowTheFile) {
  testing::TempDir dir;
  auto r = load_project_config(write(dir, "v.pbtxt", "skills { sda { delta: 0.3 } }"));
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  EXPECT_DOUBLE_EQ(r->skills.delta, 0.3);
  EXPECT_NE(r->hash, load_project_config("")->hash);
}

}  // namespace
}  // namespace skillscope::project
