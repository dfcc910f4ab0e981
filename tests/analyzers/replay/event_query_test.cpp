#include "analyzers/replay/event_query.h"

#include <gtest/gtest.h>

namespace skillscope::replay {
namespace {

EventRow pass_row(double t, const std::string& outcome, std::optional<bool> threat,
                  world::TeamColor team, int robot) {
  EventRow r;
  r.kind = RowKind::kPass;
  r.t = t;
  r.t_end = t + 1;
  r.outcome = outcome;
  r.threat_at_start = threat;
  r.team = team;
  r.robot = robot;
  r.skill = "DR";
  r.sda_skill = "K";
  r.half = "first";
  return r;
}

std::vector<EventRow> rows() {
  std::vector<EventRow> v = {pass_row(1, "completed", true, world::TeamColor::kBlue, 1),
                             pass_row(2, "intercepted", true, world::TeamColor::kBlue, 2),
                             pass_row(3, "intercepted", false, world::TeamColor::kYellow, 1),
                             pass_row(4, "intercepted", std::nullopt, world::TeamColor::kBlue, 3)};
  EventRow steal;
  steal.kind = RowKind::kSteal;
  steal.t = 5;
  steal.t_end = 5;
  steal.team = world::TeamColor::kYellow;
  steal.robot = 4;
  steal.half = "second";
  v.push_back(steal);
  return v;
}

std::vector<std::size_t> run(const std::string& q) {
  auto query = EventQuery::parse(q);
  EXPECT_TRUE(query.ok()) << (query.ok() ? "" : query.error().to_string());
  EventFilter f;
  if (query) f.query = *query;
  return filter_rows(rows(), f);
}

TEST(EventQuery, OutcomeAndThreatAtStartKeepOnlyInterceptedPassesUnderThreat) {
  EXPECT_EQ(run("outcome = intercepted and threat_at_start"), (std::vector<std::size_t>{1}));
}

TEST(EventQuery, OrBindsLooserThanAndAndParenthesesRegroup) {
  EXPECT_EQ(run("team = yellow or outcome = completed and robot = 1"),
            (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_EQ(run("(team = yellow or outcome = completed) and robot = 1"),
            (std::vector<std::size_t>{0, 2}));
}

TEST(EventQuery, NotOfAnUnknownThreatIsTrueAndComparisonsOnItAreFalse) {
  EXPECT_EQ(run("kind = pass and not threat_at_start"), (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(run("threat_at_start = false"), (std::vector<std::size_t>{2}));
}

TEST(EventQuery, NumbersCompareWithEveryOperator) {
  EXPECT_EQ(run("t >= 2 and t < 4"), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(run("robot != 1 and duration > 0.5"), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(run("t == 5"), (std::vector<std::size_t>{4}));
}

TEST(EventQuery, TextIsCaseInsensitiveAndQuotedValuesWork) {
  EXPECT_EQ(run("OUTCOME = 'Intercepted' AND team = BLUE"), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(run("skill = dr and not agrees"), (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(EventQuery, EmptyQueryMatchesEveryRow) { EXPECT_EQ(run("   ").size(), rows().size()); }

TEST(EventQuery, UnknownFieldIsAnErrorNamingTheColumnAndTheKnownFields) {
  auto q = EventQuery::parse("outcome = completed and speed > 3");
  ASSERT_FALSE(q.ok());
  EXPECT_EQ(q.error().source, "query");
  EXPECT_NE(q.error().message.find("column 25"), std::string::npos) << q.error().message;
  EXPECT_NE(q.error().message.find("threat_at_start"), std::string::npos);
  EXPECT_NE(q.error().message.find("'speed'"), std::string::npos);
}

TEST(EventQuery, MalformedQueriesSayWhatWasExpected) {
  const std::pair<const char*, const char*> cases[] = {
      {"outcome =", "expected a value, found the end"},
      {"robot", "expected a comparison"},
      {"robot = blue", "expected a number"},
      {"(team = blue", "expected ')'"},
      {"team = green", "expected yellow or blue"},
      {"kind = foul", "expected a kind"},
      {"outcome < completed", "expected '=' or '!='"},
      {"shot = maybe", "expected true or false"},
      {"team = blue blue", "expected 'and', 'or' or the end"},
      {"t ! 3", "expected '!=' after '!'"},
      {"note = 'open", "not closed"},
      {"t = 3 ; drop", "unexpected character ';'"},
  };
  for (const auto& [text, expected] : cases) {
    auto q = EventQuery::parse(text);
    ASSERT_FALSE(q.ok()) << text;
    EXPECT_NE(q.error().message.find(expected), std::string::npos)
        << text << ": " << q.error().message;
  }
}

TEST(EventFilter, EachFilterNarrowsAndTheyCombine) {
  EventFilter f;
  f.kinds = {RowKind::kPass};
  f.team = world::TeamColor::kBlue;
  EXPECT_EQ(filter_rows(rows(), f), (std::vector<std::size_t>{0, 1, 3}));
  f.outcome = "INTERCEPTED";
  EXPECT_EQ(filter_rows(rows(), f), (std::vector<std::size_t>{1, 3}));
  f.from = 2.5;
  EXPECT_EQ(filter_rows(rows(), f), (std::vector<std::size_t>{3}));
  f.to = 3.5;
  EXPECT_TRUE(filter_rows(rows(), f).empty());
  EventFilter h;
  h.half = "second";
  EXPECT_EQ(filter_rows(rows(), h), (std::vector<std::size_t>{4}));
  EventFilter r;
  r.robot = 1;
  r.skill = "dr";
  EXPECT_EQ(filter_rows(rows(), r), (std::vector<std::size_t>{0, 2}));
}

TEST(EventSort, SortsByAColumnStablyInEitherDirection) {
  auto v = rows();
  std::vector<std::size_t> idx = {0, 1, 2, 3, 4};
  sort_rows(v, idx, RowColumn::kRobot, true);
  EXPECT_EQ(idx, (std::vector<std::size_t>{0, 2, 1, 3, 4}));
  sort_rows(v, idx, RowColumn::kTime, false);
  EXPECT_EQ(idx, (std::vector<std::size_t>{4, 3, 2, 1, 0}));
}

}  // namespace
}  // namespace skillscope::replay
