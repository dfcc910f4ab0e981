#include "analyzers/compare/compare_report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace skillscope::analyzers {
namespace {

using skills::Skill;

VariantDecision at(std::uint64_t index, Skill s) {
  VariantDecision d;
  d.frame_index = index;
  d.t_rel = static_cast<double>(index) / 60.0;
  d.time = Timestamp::from_seconds(d.t_rel);
  d.skill = s;
  return d;
}

// Two logs: the first diverges on 3 frames of 10, the second agrees throughout.
ComparisonReport two_logs() {
  std::vector<LogComparison> logs(2);
  std::vector<VariantDecision> base, var;
  for (std::uint64_t i = 0; i < 10; ++i) {
    base.push_back(at(i, i < 3 ? Skill::kDribbleMove : Skill::kKick));
    var.push_back(at(i, Skill::kKick));
  }
  logs[0].log.path = "a_log";
  logs[0].decisions = {10, 10};
  logs[0].pairs = {compare_decisions(base, var, 0.1)};
  logs[1].log.path = "b_log";
  logs[1].decisions = {10, 10};
  logs[1].pairs = {compare_decisions(var, var, 0.1)};
  return make_report({{"default", "h0"}, {"k.pbtxt", "h1"}}, std::move(logs));
}

TEST(CompareReport, PoolsTheLogsIntoAnAllLogsScope) {
  const auto r = two_logs();
  ASSERT_EQ(r.pooled.size(), 1u);
  EXPECT_EQ(r.pooled[0].carrier_frames, 20u);
  EXPECT_EQ(r.pooled[0].agree_frames, 17u);
  EXPECT_EQ(r.pooled[0].spans.size(), 1u);
}

TEST(CompareReport, JsonHasEveryTableWithTypedCells) {
  const auto text = report::format_tables(report_tables(two_logs(), {}), report::Format::kJson);
  const auto j = nlohmann::json::parse(text);
  for (const char* t : {"summary", "confusion", "branches", "spans", "estimate"})
    EXPECT_TRUE(j.contains(t)) << t;
  const auto& rows = j["summary"]["rows"];
  ASSERT_EQ(rows.size(), 6u);  // two variants in each of two logs and all logs
  EXPECT_EQ(rows[1]["agree_frames"], 7);
  EXPECT_NEAR(rows[1]["agreement"].get<double>(), 0.7, 1e-12);
  EXPECT_TRUE(rows[0]["agreement"].is_null());  // the baseline against itself
  EXPECT_NE(j["estimate"]["note"].get<std::string>().find("not a causal effect"),
            std::string::npos);
}

TEST(CompareReport, CsvNamesEachTableAndQuotesNothingUnneeded) {
  const auto text = report::format_tables(report_tables(two_logs(), {}), report::Format::kCsv);
  EXPECT_EQ(text.rfind("# summary\nscope,variant,config,", 0), 0u) << text.substr(0, 80);
  EXPECT_NE(text.find("\n\n# spans\n"), std::string::npos);
  EXPECT_NE(text.find("a_log,k.pbtxt,1,yellow,0,0.000,0.033,3,DM,"), std::string::npos);
}

TEST(CompareReport, LatexEscapesUnderscoresAndMarkdownHasHeadings) {
  const auto r = two_logs();
  const auto tex = report::format_tables(report_tables(r, {}), report::Format::kLatex);
  EXPECT_NE(tex.find("a\\_log"), std::string::npos);
  EXPECT_NE(tex.find("\\begin{tabular}"), std::string::npos);
  const auto md = report::format_tables(report_tables(r, {}), report::Format::kMarkdown);
  EXPECT_NE(md.find("### Divergent spans, longest first"), std::string::npos);
}

TEST(CompareReport, MaxSpansLimitsTheListedSpans) {
  ReportOptions o;
  o.max_spans = 0;
  for (const auto& t : report_tables(two_logs(), o)) {
    if (t.name == "spans") {
      EXPECT_TRUE(t.rows.empty());
    }
  }
}

// An estimate cell of `s` successes in `n` matched episodes with the interval [lo, hi].
EstimateCell cell(std::uint64_t s, std::uint64_t n, double lo, double hi) {
  EstimateCell c;
  c.successes = s;
  c.matched = n;
  c.ci = {lo, hi};
  return c;
}

TEST(VerdictTable, ReadsHigherLowerOrNoClearDifferenceFromTheTwoIntervals) {
  ComparisonReport r;
  r.variants = {{"base", "h0"}, {"up", "h1"}, {"down", "h2"}};
  r.estimates.resize(3);
  r.estimates[0].cells = {cell(5, 10, 0.3, 0.7), cell(1, 10, 0.0, 0.3), cell(5, 10, 0.3, 0.7)};
  r.estimates[1].cells = {cell(9, 10, 0.75, 0.99), cell(2, 10, 0.05, 0.5), cell(0, 0, 0, 1)};
  r.estimates[2].cells = {cell(1, 10, 0.01, 0.25), cell(1, 10, 0.0, 0.3), cell(5, 10, 0.3, 0.7)};
  const report::Table t = verdict_table(r);
  ASSERT_EQ(t.rows.size(), 6u);
  auto verdict = [&](std::size_t row) { return std::get<std::string>(t.rows[row].back()); };
  EXPECT_EQ(verdict(0), "higher");
  EXPECT_EQ(verdict(1), "no clear difference");
  EXPECT_EQ(verdict(2), "not enough episodes");
  EXPECT_EQ(verdict(3), "lower");
  EXPECT_EQ(std::get<std::string>(t.rows[0][0]), "up");
  EXPECT_EQ(std::get<std::string>(t.rows[0][3]), "[0.300, 0.700]");
}

}  // namespace
}  // namespace skillscope::analyzers
