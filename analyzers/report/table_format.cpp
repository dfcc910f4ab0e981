#include "analyzers/report/table_format.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analyzers/report/escape.h"
#include "core/common/overloaded.h"

namespace skillscope::analyzers::report {
namespace {

std::string text(const Cell& c) {
  return std::visit(Overloaded{[](std::monostate) { return std::string(); },
                               [](const std::string& s) { return s; },
                               [](std::int64_t v) { return std::to_string(v); },
                               [](double v) {
                                 char buf[32];
                                 std::snprintf(buf, sizeof buf, "%.3f", v);
                                 return std::string(buf);
                               }},
                    c);
}

nlohmann::ordered_json json_of(const Cell& c) {
  return std::visit(Overloaded{[](std::monostate) { return nlohmann::ordered_json(nullptr); },
                               [](const std::string& s) { return nlohmann::ordered_json(s); },
                               [](std::int64_t v) { return nlohmann::ordered_json(v); },
                               [](double v) { return nlohmann::ordered_json(v); }},
                    c);
}

void markdown(std::ostream& o, const Table& t) {
  o << "### " << markdown_escape(t.title) << "\n\n|";
  for (const auto& c : t.columns) o << ' ' << markdown_escape(c) << " |";
  o << "\n|";
  for (std::size_t i = 0; i < t.columns.size(); ++i) o << "---|";
  o << "\n";
  for (const auto& r : t.rows) {
    o << "|";
    for (const auto& c : r) o << ' ' << markdown_escape(text(c)) << " |";
    o << "\n";
  }
  if (!t.note.empty()) o << "\n" << t.note << "\n";
  o << "\n";
}

void csv(std::ostream& o, const Table& t, bool first) {
  if (!first) o << "\n";
  o << "# " << latex_comment(t.name) << "\n";
  for (std::size_t i = 0; i < t.columns.size(); ++i) o << (i ? "," : "") << csv_cell(t.columns[i]);
  o << "\n";
  for (const auto& r : t.rows) {
    for (std::size_t i = 0; i < r.size(); ++i) o << (i ? "," : "") << csv_cell(text(r[i]));
    o << "\n";
  }
}

void latex(std::ostream& o, const Table& t) {
  o << "% " << latex_comment(t.name) << "\n\\begin{tabular}{" << std::string(t.columns.size(), 'l')
    << "}\n\\hline\n"
    << "\\multicolumn{" << t.columns.size() << "}{l}{" << latex_escape(t.title)
    << "}\\\\\n\\hline\n";
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    o << (i ? " & " : "") << latex_escape(t.columns[i]);
  o << " \\\\\n\\hline\n";
  for (const auto& r : t.rows) {
    for (std::size_t i = 0; i < r.size(); ++i) o << (i ? " & " : "") << latex_escape(text(r[i]));
    o << " \\\\\n";
  }
  o << "\\hline\n\\end{tabular}\n";
  if (!t.note.empty()) o << "% " << latex_comment(t.note) << "\n";
  o << "\n";
}

std::string json(const std::vector<Table>& tables) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& t : tables) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const auto& r : t.rows) {
      nlohmann::ordered_json row = nlohmann::ordered_json::object();
      for (std::size_t i = 0; i < r.size() && i < t.columns.size(); ++i)
        row[t.columns[i]] = json_of(r[i]);
      rows.push_back(row);
    }
    out[t.name] = {{"title", t.title}, {"note", t.note}, {"rows", rows}};
  }
  return json_text(out);
}

}  // namespace

std::string format_tables(const std::vector<Table>& tables, Format format) {
  if (format == Format::kJson) return json(tables);
  std::ostringstream o;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    switch (format) {
      case Format::kMarkdown: markdown(o, tables[i]); break;
      case Format::kCsv: csv(o, tables[i], i == 0); break;
      case Format::kLatex: latex(o, tables[i]); break;
      case Format::kJson: break;
    }
  }
  return o.str();
}

}  // namespace skillscope::analyzers::report
