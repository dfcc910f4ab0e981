// The match and tournament pages: every section, one arrow per pass, Table 1 as
// team_stats counts it, and hostile names escaped.
#include "analyzers/html_report/html_page.h"

#include <gtest/gtest.h>

#include "analyzers/html_report/svg_plots.h"
#include "analyzers/report/escape.h"
#include "tests/analyzers/html_report/report_fixture.h"

namespace skillscope::analyzers::html {
namespace {

using testing::count_of;
using testing::sample_report;

TEST(MatchPage, HasEverySectionAndOneArrowPerPass) {
  const MatchReport& r = sample_report();
  ASSERT_FALSE(r.result.passes.empty());
  const std::string page = match_page(r, {"sample.log.gz", {}});
  for (const char* id :
       {"match-header", "table1", "plots", "possession-timeline", "pass-map-yellow",
        "pass-map-blue", "heat-map", "table1-bars", "ept-outcome", "episodes", "passes"})
    EXPECT_NE(page.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  EXPECT_EQ(count_of(page, "<line class=\"pass "), r.result.passes.size());
  EXPECT_EQ(count_of(page, "<tr class=\"pass-row\">"), r.result.passes.size());
  EXPECT_EQ(count_of(page, "<tr class=\"episode\">"), r.result.episodes.size());
  EXPECT_EQ(page.find("id=\"comparison\""), std::string::npos);
}

TEST(MatchPage, IsSelfContainedWithNoScriptAndNothingFetched) {
  const std::string page = match_page(sample_report(), {"sample.log.gz", {}});
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);
  EXPECT_EQ(page.find("http://www.w3.org/2000/svg"), page.find("http"));  // the SVG namespace only
  EXPECT_NE(page.find("prefers-color-scheme: dark"), std::string::npos);
  EXPECT_NE(page.find("@media print"), std::string::npos);
}

TEST(MatchPage, Table1CellsAreTeamStatsCounts) {
  const MatchReport& r = sample_report();
  const std::string page = match_page(r, {"x", {}});
  const TeamStats yellow = team_stats(r.result, world::TeamColor::kYellow);
  for (const SkillStats& s : yellow.skills)
    EXPECT_NE(page.find("<td>" + s.skill + "</td><td>" + std::to_string(s.uses_success) + "/" +
                        std::to_string(s.uses_total) + "</td>"),
              std::string::npos)
        << s.skill;
}

TEST(MatchPage, EveryListedEventHasTheGuiLineThatOpensItsLog) {
  const std::string page = match_page(sample_report(), {"logs/it's here.log.gz", {}});
  EXPECT_EQ(count_of(page, "skillscope-gui &#39;logs/it&#39;\\&#39;&#39;s here.log.gz&#39; --at "),
            sample_report().result.passes.size() + sample_report().result.episodes.size());
}

TEST(MatchPage, HostileTeamNamesAndPathsAreEscapedOnce) {
  MatchReport r = sample_report();
  const std::string hostile = "<script>alert(1)</script> & \"q\" 'x'";
  r.header.yellow_name = hostile;
  r.header.log_path = hostile + ".log";
  r.teams[0].name = hostile;
  const std::string page = match_page(r, {hostile, {}});
  EXPECT_EQ(page.find("<script>"), std::string::npos);
  EXPECT_NE(page.find(report::html_escape(hostile)), std::string::npos);
  EXPECT_EQ(page.find("&amp;lt;"), std::string::npos);  // not escaped twice
}

TEST(MatchPage, AVariantComparisonGetsItsSection) {
  MatchReport r = sample_report();
  r.comparison.push_back({"verdict",
                          "Verdict",
                          {"variant", "verdict"},
                          {{std::string("kick|only"), std::string("higher")}},
                          "note"});
  const std::string page = match_page(r, {"x", {}});
  EXPECT_NE(page.find("id=\"comparison\""), std::string::npos);
  EXPECT_NE(page.find("<td>higher</td>"), std::string::npos);
}

TEST(TournamentPage, SumsEachTeamOverItsMatchesAndLinksEveryMatch) {
  const MatchReport& r = sample_report();
  const std::vector<MatchReport> two{r, r};
  const auto teams = tournament_teams(two);
  ASSERT_EQ(teams.size(), 2u);
  EXPECT_EQ(teams[0].figures.passes, 2 * r.teams[0].figures.passes);
  EXPECT_EQ(teams[0].skills[1].uses_total, 2 * r.teams[0].skills[1].uses_total);
  const std::string page = tournament_page(two, {"a.html", "b & c.html"});
  EXPECT_NE(page.find("href=\"a.html\""), std::string::npos);
  EXPECT_NE(page.find("href=\"b &amp; c.html\""), std::string::npos);
  EXPECT_EQ(count_of(page, "<div class=\"card team"), 2u);
}

TEST(ShellWord, QuotesOnlyWhatTheShellWouldSplitOrExpand) {
  EXPECT_EQ(shell_word("logs/a_b-1.log.gz"), "logs/a_b-1.log.gz");
  EXPECT_EQ(shell_word("a b"), "'a b'");
  EXPECT_EQ(shell_word("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_word("$HOME"), "'$HOME'");
}

TEST(PassMap, DrawsOnlyTheTeamsPassesAndMarksThreatenedOnes) {
  const MatchReport& r = sample_report();
  std::size_t yellow = 0;
  for (const auto& p : r.result.passes) yellow += p.kick.kicker.team == world::TeamColor::kYellow;
  const std::string svg = pass_map_svg(r, world::TeamColor::kYellow);
  EXPECT_EQ(count_of(svg, "<line class=\"pass "), yellow);
  EXPECT_EQ(count_of(svg, " threat\""), count_of(svg, "<circle class=\"threat-mark\""));
}

}  // namespace
}  // namespace skillscope::analyzers::html
