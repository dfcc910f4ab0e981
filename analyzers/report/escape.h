// What each export format reserves, escaped in one place: every report writer (stats,
// compare tables, events, the HTML report) prints text through these, so a team name or log
// path made of a format's special characters comes out intact and the file still parses.
#pragma once

#include <string>
#include <string_view>

namespace skillscope::analyzers::report {

// LaTeX text: `& % $ # _ { }` get a backslash, `~ ^ \` become \textasciitilde{},
// \textasciicircum{} and \textbackslash{}; a line break becomes a space (a cell is one line).
std::string latex_escape(std::string_view s);

// A LaTeX comment's text (after `%`): one line, whatever it holds.
std::string latex_comment(std::string_view s);

// Markdown text in a table cell or a heading: `|` and `\` get a backslash (GitHub's table
// rule), a line break becomes a space, so the row and the heading stay one line.
std::string markdown_escape(std::string_view s);

// A CSV cell (RFC 4180): quoted, with quotes doubled, when it holds a comma, a quote, a
// carriage return or a line feed; as it is otherwise.
std::string csv_cell(std::string_view s);

// HTML text and attribute values (quoted with "): `& < > " '` as character references.
std::string html_escape(std::string_view s);

// Any nlohmann JSON value as text, indented by 2, with a final newline. A string that is
// not valid UTF-8 (a log path's raw bytes) has its bad bytes replaced by U+FFFD instead of
// failing the export; JSON's own escapes are nlohmann's.
template <typename Json>
std::string json_text(const Json& j) {
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace skillscope::analyzers::report
