#include "analyzers/replay/bookmarks.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analyzers/report/escape.h"

namespace skillscope::replay {
namespace {

using nlohmann::json;
constexpr int kFormatVersion = 1;

Error bad(const std::string& path, const std::string& what) {
  return Error::of(ErrorCode::kDamaged, path, std::nullopt, what);
}

bool valid_colour(const std::string& c) {
  return c.size() == 7 && c[0] == '#' && std::all_of(c.begin() + 1, c.end(), [](char ch) {
           return std::isxdigit(static_cast<unsigned char>(ch));
         });
}

json to_json(const BookmarkFile& f) {
  json marks = json::array();
  for (const Bookmark& b : f.bookmarks) {
    marks.push_back({{"t", b.t}, {"note", b.note}, {"colour", b.colour}, {"tags", b.tags}});
  }
  return {{"version", kFormatVersion},
          {"content_hash", f.content_hash},
          {"log_path", f.log_path},
          {"bookmarks", marks}};
}

Result<Bookmark> bookmark_of(const json& j, const std::string& path, std::size_t i) {
  const std::string where = "bookmarks[" + std::to_string(i) + "]";
  if (!j.is_object() || !j.contains("t") || !j["t"].is_number())
    return bad(path, where + ".t: expected a number");
  Bookmark b;
  b.t = j["t"].get<double>();
  if (j.contains("note")) {
    if (!j["note"].is_string()) return bad(path, where + ".note: expected a string");
    b.note = j["note"].get<std::string>();
  }
  if (j.contains("colour")) {
    if (!j["colour"].is_string() || !valid_colour(j["colour"].get<std::string>())) {
      return bad(path, where + ".colour: expected #rrggbb");
    }
    b.colour = j["colour"].get<std::string>();
  }
  if (j.contains("tags")) {
    if (!j["tags"].is_array()) return bad(path, where + ".tags: expected a list of strings");
    for (const json& t : j["tags"]) {
      if (!t.is_string()) return bad(path, where + ".tags: expected a list of strings");
      b.tags.push_back(t.get<std::string>());
    }
  }
  return b;
}

}  // namespace

std::string bookmark_sidecar_path(const std::string& dir, const std::string& content_hash) {
  return (std::filesystem::path(dir) / (content_hash + ".bookmarks.json")).string();
}

Result<BookmarkFile> load_bookmarks(const std::string& path, const std::string& content_hash) {
  BookmarkFile out;
  out.content_hash = content_hash;
  std::ifstream in(path);
  if (!in) {
    if (!std::filesystem::exists(path)) return out;
    return Error::of(ErrorCode::kIo, path, std::nullopt, "cannot be read");
  }
  json j = json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return bad(path, "not a JSON object");
  if (!j.contains("version") || j["version"] != kFormatVersion)
    return bad(path, "version: expected 1");
  if (!j.contains("content_hash") || j["content_hash"] != content_hash) {
    return bad(path, "content_hash: expected " + content_hash + " (the bookmarks of another log)");
  }
  if (j.contains("log_path") && j["log_path"].is_string())
    out.log_path = j["log_path"].get<std::string>();
  if (!j.contains("bookmarks") || !j["bookmarks"].is_array())
    return bad(path, "bookmarks: expected a list");
  for (std::size_t i = 0; i < j["bookmarks"].size(); ++i) {
    auto b = bookmark_of(j["bookmarks"][i], path, i);
    if (!b) return b.error();
    add_bookmark(out, std::move(*b));
  }
  return out;
}

Status save_bookmarks(const std::string& path, const BookmarkFile& file) {
  std::error_code ec;
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << to_json(file).dump(2) << "\n";
    if (!out.flush()) return Error::of(ErrorCode::kIo, tmp, std::nullopt, "cannot be written");
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec)
    return Error::of(ErrorCode::kIo, path, std::nullopt, "cannot be replaced: " + ec.message());
  return {};
}

std::size_t add_bookmark(BookmarkFile& file, Bookmark b) {
  auto it = std::upper_bound(file.bookmarks.begin(), file.bookmarks.end(), b.t,
                             [](double t, const Bookmark& x) { return t < x.t; });
  return static_cast<std::size_t>(file.bookmarks.insert(it, std::move(b)) - file.bookmarks.begin());
}

std::optional<std::size_t> next_bookmark(const BookmarkFile& file, double t, bool forward) {
  constexpr double kEps = 1e-6;
  const auto& v = file.bookmarks;
  if (forward) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i].t > t + kEps) return i;
    }
    return std::nullopt;
  }
  for (std::size_t i = v.size(); i-- > 0;) {
    if (v[i].t < t - kEps) return i;
  }
  return std::nullopt;
}

std::string bookmarks_csv(const BookmarkFile& file) {
  using analyzers::report::csv_cell;
  std::ostringstream out;
  out << "t,note,colour,tags\n";
  for (const Bookmark& b : file.bookmarks) {
    std::string tags;
    for (const std::string& t : b.tags) tags += (tags.empty() ? "" : ";") + t;
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", b.t);
    out << t << ',' << csv_cell(b.note) << ',' << b.colour << ',' << csv_cell(tags) << '\n';
  }
  return out.str();
}

std::string bookmarks_json(const BookmarkFile& file) { return to_json(file).dump(2) + "\n"; }

}  // namespace skillscope::replay
