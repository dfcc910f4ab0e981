// The report's HTML: one self-contained page per match (styles and SVG inline, no script,
// nothing fetched), and a tournament page over several matches that links to them.
#pragma once

#include <string>
#include <vector>

#include "analyzers/html_report/match_report.h"
#include "analyzers/report/table_format.h"

namespace skillscope::analyzers::html {

struct PageOptions {
  // The log as the `skillscope-gui LOG --at T` lines name it (the path given).
  std::string gui_log;
  // A link back to the tournament page, when the match page is one of its.
  std::string tournament_href;
};

std::string match_page(const MatchReport& r, const PageOptions& options);

// One Table 1 per team over all `matches` (tournament_teams), and a link to each match's
// page: `hrefs[i]` is the page of `matches[i]`, relative to the tournament page.
std::string tournament_page(const std::vector<MatchReport>& matches,
                            const std::vector<std::string>& hrefs);

// A report table as an HTML table: a caption from its title, its note under it.
std::string html_table(const report::Table& t);

// A word for a POSIX shell: as it is when it holds only safe characters, else in single
// quotes (a quote inside written '\'').
std::string shell_word(const std::string& s);

}  // namespace skillscope::analyzers::html
