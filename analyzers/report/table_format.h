// Plain tables (a title, columns, typed cells, a note) as Markdown, CSV, LaTeX or JSON:
// the comparison report of `skillscope compare` (docs/compare.md).
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "analyzers/report/escape.h"
#include "analyzers/report/stats_format.h"

namespace skillscope::analyzers::report {

// Empty (null in JSON), text, a count, or a real printed with 3 decimals (full in JSON).
using Cell = std::variant<std::monostate, std::string, std::int64_t, double>;

struct Table {
  std::string name;   // machine name: the CSV section and the JSON key ("summary")
  std::string title;  // heading in Markdown and LaTeX
  std::vector<std::string> columns;
  std::vector<std::vector<Cell>> rows;
  std::string note;  // printed under the table (e.g. what an estimate is and is not)
};

// Markdown: a heading per table; CSV: each table after a `# name` line, tables apart by a
// blank line; LaTeX: a tabular per table; JSON: one object, a key per table holding
// {title, note, rows: [{column: value}]}.
std::string format_tables(const std::vector<Table>& tables, Format format);

}  // namespace skillscope::analyzers::report
