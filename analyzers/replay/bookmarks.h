// Bookmarks on a log: a time with a note, a colour and tags, kept in a sidecar JSON file
// named after the log's content hash, so they survive renaming the log and rebuilding the
// tool; exported as CSV or JSON (a labelled data set).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace skillscope::replay {

struct Bookmark {
  double t = 0;  // s since the log's first record
  std::string note;
  std::string colour = "#ffb000";  // #rrggbb
  std::vector<std::string> tags;
  bool operator==(const Bookmark&) const = default;
};

struct BookmarkFile {
  std::string content_hash;         // of the log the bookmarks belong to
  std::string log_path;             // where it was last seen (informative only)
  std::vector<Bookmark> bookmarks;  // sorted by t
};

// `dir`/`content_hash`.bookmarks.json
std::string bookmark_sidecar_path(const std::string& dir, const std::string& content_hash);

// A missing file is an empty set. A damaged one, or one of another log's hash, is an error
// naming the file and the field.
Result<BookmarkFile> load_bookmarks(const std::string& path, const std::string& content_hash);
// Written to a temporary file beside it and renamed over, so a crash leaves the old one.
Status save_bookmarks(const std::string& path, const BookmarkFile& file);

// Inserts in time order; returns its index.
std::size_t add_bookmark(BookmarkFile& file, Bookmark b);
// The bookmark strictly after (forward) or before t.
std::optional<std::size_t> next_bookmark(const BookmarkFile& file, double t, bool forward);

// CSV: t,note,colour,tags (tags joined by ';'), RFC 4180 quoting. JSON: the sidecar's form.
std::string bookmarks_csv(const BookmarkFile& file);
std::string bookmarks_json(const BookmarkFile& file);

}  // namespace skillscope::replay
