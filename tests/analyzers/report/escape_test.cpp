// Every export escapes what its format reserves: a team name or log path made of the
// formats' special characters comes out intact and the file still parses.
#include "analyzers/report/escape.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analyzers/report/stats_format.h"
#include "analyzers/report/table_format.h"

namespace skillscope::analyzers::report {
namespace {

// Every character one of the formats reserves, and a line break.
const std::string kHostile = "A&B %1 $2 #3 _4 {5} ~6 ^7 \\8 |9| \"q\", <b>'x'\nline2";

// LaTeX text back to the characters it stands for (the inverse of latex_escape, but for
// the line break, which becomes a space); fails the test on a bare special character.
std::string latex_unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\\') {
      for (auto [macro, ch] :
           {std::pair{"textasciitilde{}", '~'}, std::pair{"textasciicircum{}", '^'},
            std::pair{"textbackslash{}", '\\'}}) {
        if (s.compare(i + 1, std::string(macro).size(), macro) == 0) {
          out += ch;
          i += std::string(macro).size();
          goto next;
        }
      }
      EXPECT_NE(std::string("&%$#_{}").find(s[i + 1]), std::string::npos) << s;
      out += s[++i];
    } else {
      EXPECT_EQ(std::string("&%$#_{}~^").find(c), std::string::npos) << "bare " << c << " in " << s;
      out += c;
    }
  next:;
  }
  return out;
}

// RFC 4180 records of a CSV text.
std::vector<std::vector<std::string>> parse_csv(const std::string& s) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (quoted) {
      if (c == '"' && i + 1 < s.size() && s[i + 1] == '"') {
        rows.back().back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        rows.back().back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\n') {
      rows.emplace_back(1);
    } else {
      rows.back().back() += c;
    }
  }
  EXPECT_FALSE(quoted) << "unterminated quote";
  return rows;
}

// The cells of a Markdown table row, split at unescaped pipes, escapes undone.
std::vector<std::string> markdown_cells(const std::string& row) {
  std::vector<std::string> cells;
  std::string cur;
  for (std::size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '\\' && i + 1 < row.size()) {
      cur += row[++i];
    } else if (row[i] == '|') {
      cells.push_back(cur.substr(1, cur.size() - 2));  // the spaces around a cell
      cur.clear();
    } else {
      cur += row[i];
    }
  }
  return cells;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s;
}

store::MatchStats hostile_match() {
  store::MatchStats m;
  m.log_path = "/logs/" + kHostile + ".log.gz";
  m.config_hash = "abc";
  TeamStats t;
  t.color = "yellow";
  t.name = kHostile;
  t.skills = {{"K", 1, 2, 0, 1, 0}};
  m.teams = {t};
  return m;
}

TEST(LatexEscape, EverySpecialCharacterIsEscapedAndReadsBack) {
  EXPECT_EQ(latex_escape("a&b%c$d#e_f{g}h"), "a\\&b\\%c\\$d\\#e\\_f\\{g\\}h");
  EXPECT_EQ(latex_escape("~^\\"), "\\textasciitilde{}\\textasciicircum{}\\textbackslash{}");
  EXPECT_EQ(latex_unescape(latex_escape(kHostile)), one_line(kHostile));
}

TEST(MarkdownEscape, PipesAndBackslashesAreEscapedAndLineBreaksJoined) {
  EXPECT_EQ(markdown_escape("a|b\\c\nd"), "a\\|b\\\\c d");
}

TEST(CsvCell, QuotesCellsWithCommasQuotesAndLineBreaksAndDoublesQuotes) {
  EXPECT_EQ(csv_cell("plain"), "plain");
  EXPECT_EQ(csv_cell("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_cell("a\rb"), "\"a\rb\"");
  EXPECT_EQ(csv_cell("a\nb"), "\"a\nb\"");
}

TEST(HtmlEscape, MarkupCharactersBecomeCharacterReferences) {
  EXPECT_EQ(html_escape("<a href=\"x\">&'</a>"),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
}

TEST(JsonText, InvalidUtf8IsReplacedInsteadOfFailingTheExport) {
  nlohmann::ordered_json j{{"log", std::string("bad\xff.log")}};
  std::string text;
  ASSERT_NO_THROW(text = json_text(j));
  EXPECT_EQ(nlohmann::json::parse(text)["log"], "bad\xEF\xBF\xBD.log");
}

TEST(StatsFormats, HostileTeamNameAndLogPathComeOutIntactInJson) {
  const auto j = nlohmann::json::parse(format_stats({hostile_match()}, Format::kJson));
  EXPECT_EQ(j[0]["log"], hostile_match().log_path);
  EXPECT_EQ(j[0]["teams"][0]["name"], kHostile);
}

TEST(StatsFormats, HostileTeamNameAndLogPathComeOutIntactInCsv) {
  const auto rows = parse_csv(format_stats({hostile_match()}, Format::kCsv));
  ASSERT_GE(rows.size(), 2u);
  ASSERT_EQ(rows[1].size(), rows[0].size());
  EXPECT_EQ(rows[1][0], hostile_match().log_path);
  EXPECT_EQ(rows[1][2], kHostile);
}

TEST(StatsFormats, HostileTeamNameStaysInOneMarkdownHeadingAndRowsKeepTheirCells) {
  const std::string md = format_stats({hostile_match()}, Format::kMarkdown);
  EXPECT_NE(md.find("### " + markdown_escape(kHostile) + " (yellow)\n"), std::string::npos);
  EXPECT_NE(md.find("## " + markdown_escape(hostile_match().log_path) + "\n"), std::string::npos);
}

TEST(StatsFormats, HostileTeamNameAndLogPathReadBackFromTheLatexTable) {
  const std::string tex = format_stats({hostile_match()}, Format::kLatex);
  const auto from = tex.find("\\multicolumn{4}{c}{") + 19;
  const auto to = tex.find("}\\\\\n", from);
  ASSERT_NE(to, std::string::npos);
  EXPECT_EQ(latex_unescape(tex.substr(from, to - from)),
            one_line(kHostile) + " --- " + one_line(hostile_match().log_path));
}

Table hostile_table() {
  return Table{
      "summary", kHostile, {"log", "n|x"}, {{std::string(kHostile), std::int64_t{3}}}, kHostile};
}

TEST(TableFormats, HostileCellsReadBackFromEveryFormat) {
  const auto t = hostile_table();
  const auto j = nlohmann::json::parse(format_tables({t}, Format::kJson));
  EXPECT_EQ(j["summary"]["rows"][0]["log"], kHostile);

  const auto rows = parse_csv(format_tables({t}, Format::kCsv));
  ASSERT_GE(rows.size(), 3u);
  EXPECT_EQ(rows[2][0], kHostile);
  EXPECT_EQ(rows[2][1], "3");

  const std::string md = format_tables({t}, Format::kMarkdown);
  const auto row_at = md.find("\n| A&B");
  ASSERT_NE(row_at, std::string::npos);
  const auto row = md.substr(row_at + 1, md.find('\n', row_at + 1) - row_at - 1);
  EXPECT_EQ(markdown_cells(row), (std::vector<std::string>{one_line(kHostile), "3"}));

  const std::string tex = format_tables({t}, Format::kLatex);
  const auto cell_at = tex.find("\\hline\nA");
  ASSERT_NE(cell_at, std::string::npos);
  const auto cell_end = tex.find(" & 3 \\\\", cell_at);
  EXPECT_EQ(latex_unescape(tex.substr(cell_at + 7, cell_end - cell_at - 7)), one_line(kHostile));
  // The note is a comment: one line.
  EXPECT_NE(tex.find("% " + one_line(kHostile) + "\n"), std::string::npos);
}

}  // namespace
}  // namespace skillscope::analyzers::report
