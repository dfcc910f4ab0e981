#include "analyzers/replay/bookmarks.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/temp_dir.h"

namespace skillscope::replay {
namespace {

BookmarkFile sample() {
  BookmarkFile f;
  f.content_hash = "00ff00ff00ff00ff";
  f.log_path = "/logs/a.log.gz";
  add_bookmark(f, Bookmark{12.5, "pass, under pressure", "#ff0000", {"pass", "threat"}});
  add_bookmark(f, Bookmark{3.0, "kick-off", "#00ff00", {}});
  return f;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(Bookmarks, KeptInTimeOrderAndNextPreviousStepBetweenThem) {
  auto f = sample();
  ASSERT_EQ(f.bookmarks.size(), 2u);
  EXPECT_EQ(f.bookmarks[0].note, "kick-off");
  EXPECT_EQ(next_bookmark(f, 0, true), 0u);
  EXPECT_EQ(next_bookmark(f, 3.0, true), 1u);
  EXPECT_EQ(next_bookmark(f, 12.5, true), std::nullopt);
  EXPECT_EQ(next_bookmark(f, 12.5, false), 0u);
  EXPECT_EQ(next_bookmark(f, 3.0, false), std::nullopt);
}

TEST(Bookmarks, SaveThenLoadGivesTheSameBookmarks) {
  testing::TempDir dir;
  const auto path = bookmark_sidecar_path(dir.file("sub"), "00ff00ff00ff00ff");
  EXPECT_NE(path.find("00ff00ff00ff00ff.bookmarks.json"), std::string::npos);
  ASSERT_TRUE(save_bookmarks(path, sample()).ok());
  auto back = load_bookmarks(path, "00ff00ff00ff00ff");
  ASSERT_TRUE(back.ok()) << back.error().to_string();
  EXPECT_EQ(back->bookmarks, sample().bookmarks);
  EXPECT_EQ(back->log_path, "/logs/a.log.gz");
}

TEST(Bookmarks, AMissingSidecarIsAnEmptySet) {
  testing::TempDir dir;
  auto f = load_bookmarks(dir.file("none.json"), "abc");
  ASSERT_TRUE(f.ok());
  EXPECT_TRUE(f->bookmarks.empty());
  EXPECT_EQ(f->content_hash, "abc");
}

TEST(Bookmarks, ADamagedOrForeignSidecarIsAnErrorNamingFileAndField) {
  testing::TempDir dir;
  const auto path = dir.file("b.json");
  const std::pair<const char*, const char*> cases[] = {
      {"{not json", "not a JSON object"},
      {R"({"version": 2, "content_hash": "abc", "bookmarks": []})", "version"},
      {R"({"version": 1, "content_hash": "def", "bookmarks": []})", "another log"},
      {R"({"version": 1, "content_hash": "abc", "bookmarks": [{"note": "x"}]})", "bookmarks[0].t"},
      {R"({"version": 1, "content_hash": "abc", "bookmarks": [{"t": 1, "colour": "red"}]})",
       "bookmarks[0].colour"},
      {R"({"version": 1, "content_hash": "abc", "bookmarks": [{"t": 1, "tags": [3]}]})",
       "bookmarks[0].tags"},
  };
  for (const auto& [text, field] : cases) {
    write(path, text);
    auto f = load_bookmarks(path, "abc");
    ASSERT_FALSE(f.ok()) << text;
    EXPECT_EQ(f.error().source, path);
    EXPECT_NE(f.error().message.find(field), std::string::npos) << f.error().message;
  }
}

TEST(Bookmarks, CsvQuotesNotesAndJoinsTags) {
  EXPECT_EQ(bookmarks_csv(sample()),
            "t,note,colour,tags\n3.000,kick-off,#00ff00,\n12.500,\"pass, under "
            "pressure\",#ff0000,pass;threat\n");
  EXPECT_NE(bookmarks_json(sample()).find("\"content_hash\": \"00ff00ff00ff00ff\""),
            std::string::npos);
}

}  // namespace
}  // namespace skillscope::replay
