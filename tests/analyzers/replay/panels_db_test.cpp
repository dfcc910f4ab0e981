// The analysis panels against the database `analyze` writes: the rows a filter keeps are
// the rows the database holds, and Table 1 is what `stats` reads (over a range, the
// stored episodes that start inside it).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "analyzers/replay/event_query.h"
#include "analyzers/replay/range_stats.h"
#include "analyzers/store/stats_query.h"
#include "analyzers/table1.h"
#include "tests/analyzers/replay/panel_fixture.h"

namespace skillscope::replay {
namespace {

using analyzers::Table1Column;
using testing::stored_sample;

analyzers::store::Database open_db() {
  auto db = analyzers::store::Database::open_read_only(stored_sample().db_path);
  EXPECT_TRUE(db.ok());
  return std::move(*db);
}

// The stored times of a SELECT t_ns ... as seconds since the first record, sorted.
std::multiset<std::int64_t> stored_times(const std::string& sql) {
  auto db = open_db();
  auto st = db.prepare(sql);
  EXPECT_TRUE(st.ok()) << sql;
  st->bind(1, stored_sample().run_id);
  std::multiset<std::int64_t> out;
  while (st->step().value()) out.insert(st->int64(0) - stored_sample().origin.ns());
  return out;
}

std::multiset<std::int64_t> row_times(const std::string& query, const EventFilter& base = {}) {
  const auto& s = stored_sample();
  const auto rows = build_event_rows(s.run.result, s.run.threats, s.lanes, s.origin);
  EventFilter f = base;
  auto q = EventQuery::parse(query);
  EXPECT_TRUE(q.ok()) << query;
  if (q) f.query = *q;
  std::multiset<std::int64_t> out;
  for (std::size_t i : filter_rows(rows, f)) out.insert(std::llround(rows[i].t * 1e9));
  return out;
}

// Equal within a microsecond (the rows' seconds are doubles).
void expect_same_times(const std::multiset<std::int64_t>& a, const std::multiset<std::int64_t>& b) {
  ASSERT_EQ(a.size(), b.size());
  auto x = a.begin();
  for (auto y = b.begin(); y != b.end(); ++x, ++y)
    EXPECT_NEAR(static_cast<double>(*x), static_cast<double>(*y), 1e3);
}

TEST(PanelsAgainstDatabase, EveryFilterKeepsExactlyTheRowsTheDatabaseHolds) {
  ASSERT_FALSE(stored_sample().run.result.episodes.empty());
  const std::pair<const char*, const char*> cases[] = {
      {"kind = pass", "SELECT t_ns FROM passes WHERE run_id = ?1"},
      {"kind = pass and outcome = intercepted",
       "SELECT t_ns FROM passes WHERE run_id = ?1 AND outcome = 'intercepted'"},
      {"kind = pass and shot and team = blue",
       "SELECT t_ns FROM passes WHERE run_id = ?1 AND shot = 1 AND team = 'blue'"},
      {"kind = kick", "SELECT t_ns FROM kicks WHERE run_id = ?1"},
      {"kind = steal", "SELECT t_ns FROM steals WHERE run_id = ?1"},
      {"kind = possession", "SELECT t_ns FROM possession_changes WHERE run_id = ?1"},
      {"kind = threat", "SELECT start_t_ns FROM threats WHERE run_id = ?1"},
      {"kind = episode", "SELECT start_t_ns FROM episodes WHERE run_id = ?1"},
      {"kind = episode and threat_at_start and skill = DR",
       "SELECT start_t_ns FROM episodes WHERE run_id = ?1 AND threat_at_start = 1 AND "
       "observed_skill = 'DR'"},
      {"kind = episode and not agrees and sda_skill != ''",
       "SELECT start_t_ns FROM episodes WHERE run_id = ?1 AND sda_skill IS NOT NULL AND sda_skill "
       "<> observed_skill"},
      {"kind = episode and outcome = kicked and team = yellow",
       "SELECT start_t_ns FROM episodes WHERE run_id = ?1 AND end_reason = 'kicked' AND team = "
       "'yellow'"},
      {"kind = goal",
       "SELECT end_t_ns FROM passes WHERE run_id = ?1 AND outcome IN ('goal', 'own_goal')"},
  };
  for (const auto& [query, sql] : cases) {
    SCOPED_TRACE(query);
    expect_same_times(row_times(query), stored_times(sql));
  }
}

TEST(PanelsAgainstDatabase, PassRowsCarryTheThreatOfTheEpisodeTheirKickEnded) {
  expect_same_times(
      row_times("kind = pass and outcome = completed and threat_at_start"),
      stored_times("SELECT p.t_ns FROM passes p JOIN episodes e ON e.pass_id = p.id "
                   "WHERE p.run_id = ?1 AND p.outcome = 'completed' AND e.threat_at_start = 1"));
}

TEST(PanelsAgainstDatabase, TheTimeRangeFilterKeepsTheStoredRowsInsideIt) {
  EventFilter f;
  f.from = 10;
  f.to = 40;
  f.kinds = {RowKind::kEpisode};
  const std::int64_t o = stored_sample().origin.ns();
  expect_same_times(
      row_times("", f),
      stored_times("SELECT start_t_ns FROM episodes WHERE run_id = ?1 AND start_t_ns BETWEEN " +
                   std::to_string(o + 10'000'000'000LL) + " AND " +
                   std::to_string(o + 40'000'000'000LL)));
}

void expect_same_team(const analyzers::TeamStats& a, const analyzers::TeamStats& b) {
  EXPECT_EQ(a.color, b.color);
  EXPECT_EQ(a.name, b.name);
  ASSERT_EQ(a.skills.size(), b.skills.size());
  for (std::size_t i = 0; i < a.skills.size(); ++i) {
    SCOPED_TRACE(a.color + " " + a.skills[i].skill);
    EXPECT_EQ(a.skills[i].skill, b.skills[i].skill);
    EXPECT_EQ(a.skills[i].uses_success, b.skills[i].uses_success);
    EXPECT_EQ(a.skills[i].uses_total, b.skills[i].uses_total);
    EXPECT_EQ(a.skills[i].threat_pass_success, b.skills[i].threat_pass_success);
    EXPECT_EQ(a.skills[i].threat_pass_total, b.skills[i].threat_pass_total);
    EXPECT_EQ(a.skills[i].threat_unknown, b.skills[i].threat_unknown);
  }
  ASSERT_EQ(a.agreement.has_value(), b.agreement.has_value());
  if (a.agreement) {
    EXPECT_EQ(a.agreement->agree_total, b.agreement->agree_total);
    EXPECT_EQ(a.agreement->agree_success, b.agreement->agree_success);
    EXPECT_EQ(a.agreement->differ_total, b.agreement->differ_total);
    EXPECT_EQ(a.agreement->differ_success, b.agreement->differ_success);
  }
  const auto &f = a.figures, &g = b.figures;
  EXPECT_EQ(f.possession_s, g.possession_s);
  EXPECT_EQ(f.running_s, g.running_s);
  EXPECT_EQ(f.passes, g.passes);
  EXPECT_EQ(f.passes_completed, g.passes_completed);
  EXPECT_EQ(f.interceptions, g.interceptions);
  EXPECT_EQ(f.steals, g.steals);
  EXPECT_EQ(f.shots, g.shots);
  EXPECT_EQ(f.goals, g.goals);
}

TEST(PanelsAgainstDatabase, WholeLogTableOneEqualsWhatStatsReads) {
  auto db = open_db();
  auto stored = analyzers::store::query_stats(db, {});
  ASSERT_TRUE(stored.ok());
  ASSERT_EQ(stored->size(), 1u);
  const auto mine = range_stats(stored_sample().input(), std::nullopt);
  ASSERT_EQ(mine.size(), 2u);
  for (int t = 0; t < 2; ++t) expect_same_team(mine[t], (*stored)[0].teams[t]);
}

// The database's views say in SQL what analyzers::team_stats counts: checked on the run
// of the sample log, cell by cell.
TEST(PanelsAgainstDatabase, TheDatabaseViewsCountWhatTheOneTable1FunctionCounts) {
  const auto& s = stored_sample();
  auto db = open_db();
  auto cells = db.prepare(
      "SELECT uses_success, uses_total, threat_pass_success, threat_pass_total, threat_unknown "
      "FROM table1 WHERE run_id = ?1 AND team = ?2 AND observed_skill = ?3");
  auto agree = db.prepare(
      "SELECT agree_total, agree_success, differ_total, differ_success FROM sda_agreement WHERE "
      "run_id = ?1 AND team = ?2");
  auto figs = db.prepare(
      "SELECT possession_s, running_s, passes, passes_completed, interceptions, steals, shots, "
      "goals FROM match_figures WHERE run_id = ?1 AND team = ?2");
  ASSERT_TRUE(cells.ok() && agree.ok() && figs.ok());
  int counted = 0;
  for (world::TeamColor team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    const auto mine = analyzers::team_stats(s.run.result, team);
    const std::string color = world::team_name(team);
    for (const auto& cell : mine.skills) {
      SCOPED_TRACE(color + " " + cell.skill);
      cells->bind(1, s.run_id).bind(2, color).bind(3, cell.skill);
      const bool row = cells->step().value();
      const auto col = [&](int c) { return row ? static_cast<int>(cells->int64(c)) : 0; };
      EXPECT_EQ(cell.uses_success, col(0));
      EXPECT_EQ(cell.uses_total, col(1));
      EXPECT_EQ(cell.threat_pass_success, col(2));
      EXPECT_EQ(cell.threat_pass_total, col(3));
      EXPECT_EQ(cell.threat_unknown, col(4));
      counted += cell.uses_total;
      cells->reset();
    }
    agree->bind(1, s.run_id).bind(2, color);
    ASSERT_EQ(agree->step().value(), mine.agreement.has_value());
    if (mine.agreement) {
      EXPECT_EQ(mine.agreement->agree_total, agree->int64(0));
      EXPECT_EQ(mine.agreement->agree_success, agree->int64(1));
      EXPECT_EQ(mine.agreement->differ_total, agree->int64(2));
      EXPECT_EQ(mine.agreement->differ_success, agree->int64(3));
    }
    agree->reset();
    figs->bind(1, s.run_id).bind(2, color);
    ASSERT_TRUE(figs->step().value());
    const auto& f = mine.figures;
    EXPECT_EQ(f.possession_s, figs->real(0));
    EXPECT_EQ(f.running_s, figs->real(1));
    EXPECT_EQ(f.passes, figs->int64(2));
    EXPECT_EQ(f.passes_completed, figs->int64(3));
    EXPECT_EQ(f.interceptions, figs->int64(4));
    EXPECT_EQ(f.steals, figs->int64(5));
    EXPECT_EQ(f.shots, figs->int64(6));
    EXPECT_EQ(f.goals, figs->int64(7));
    figs->reset();
  }
  EXPECT_GT(counted, 0);
}

// The table1 view over the stored episodes starting in [lo, hi] ns, one team and skill.
analyzers::SkillStats stored_cell(std::int64_t lo, std::int64_t hi, const std::string& team,
                                  const std::string& skill) {
  auto db = open_db();
  auto st = db.prepare(
      "SELECT COALESCE(SUM(e.end_reason = 'kicked'), 0), COUNT(*), "
      "COALESCE(SUM(e.threat_at_start = 1 AND p.id IS NOT NULL AND p.shot = 0 AND p.outcome = "
      "'completed'), 0), "
      "COALESCE(SUM(e.threat_at_start = 1 AND p.id IS NOT NULL AND p.shot = 0), 0), "
      "COALESCE(SUM(e.threat_at_start IS NULL), 0) "
      "FROM episodes e LEFT JOIN passes p ON p.id = e.pass_id WHERE e.run_id = ?1 AND e.set_piece "
      "= 0 "
      "AND e.observed_skill = ?2 AND e.team = ?3 AND e.start_t_ns BETWEEN ?4 AND ?5");
  EXPECT_TRUE(st.ok());
  st->bind(1, stored_sample().run_id).bind(2, skill).bind(3, team).bind(4, lo).bind(5, hi);
  EXPECT_TRUE(st->step().value());
  return analyzers::SkillStats{skill,
                               static_cast<int>(st->int64(0)),
                               static_cast<int>(st->int64(1)),
                               static_cast<int>(st->int64(2)),
                               static_cast<int>(st->int64(3)),
                               static_cast<int>(st->int64(4))};
}

TEST(PanelsAgainstDatabase, RangeTableOneCountsExactlyTheStoredEpisodesStartingInsideTheRange) {
  const auto& s = stored_sample();
  const double end = s.lanes.end_s;
  const std::pair<double, double> ranges[] = {
      {0, end / 3}, {end / 3 + 0.0137, 2 * end / 3}, {12.345, 13.0}, {0, end}};
  int nonempty = 0;
  for (const auto& [a, b] : ranges) {
    const auto mine = range_stats(s.input(), between(a, b));
    for (const auto& team : mine) {
      for (const auto& cell : team.skills) {
        SCOPED_TRACE(team.color + " " + cell.skill + " in " + std::to_string(a) + ".." +
                     std::to_string(b));
        const auto want =
            stored_cell(s.origin.ns() + std::llround(a * 1e9),
                        s.origin.ns() + std::llround(b * 1e9), team.color, cell.skill);
        EXPECT_EQ(cell.uses_success, want.uses_success);
        EXPECT_EQ(cell.uses_total, want.uses_total);
        EXPECT_EQ(cell.threat_pass_success, want.threat_pass_success);
        EXPECT_EQ(cell.threat_pass_total, want.threat_pass_total);
        EXPECT_EQ(cell.threat_unknown, want.threat_unknown);
        nonempty += cell.uses_total > 0;
      }
    }
  }
  EXPECT_GT(nonempty, 0);
}

TEST(PanelsAgainstDatabase, ACellsEpisodesAreTheOnesItCountsAndStartInTheRange) {
  const auto& s = stored_sample();
  const auto range = between(0, s.lanes.end_s / 2);
  const auto table = range_stats(s.input(), range);
  for (const auto& team : table) {
    const auto color = team.color == "yellow" ? world::TeamColor::kYellow : world::TeamColor::kBlue;
    for (const auto& cell : team.skills) {
      const auto total =
          cell_episodes(s.input(), range, color, cell.skill, Table1Column::kUsesTotal);
      const auto kicked =
          cell_episodes(s.input(), range, color, cell.skill, Table1Column::kUsesSuccess);
      EXPECT_EQ(static_cast<int>(total.size()), cell.uses_total);
      EXPECT_EQ(static_cast<int>(kicked.size()), cell.uses_success);
      for (std::size_t i : total) {
        const auto& e = s.run.result.episodes[i];
        EXPECT_TRUE(range.contains((e.start - s.origin).to_seconds()));
        EXPECT_EQ(analyzers::to_string(e.observed), cell.skill);
        EXPECT_EQ(e.robot.team, color);
      }
    }
  }
}

TEST(PanelsAgainstDatabase, RangeFiguresStayWithinTheWholeLogsAndHalvesAddUp) {
  const auto& s = stored_sample();
  const auto whole = range_stats(s.input(), std::nullopt);
  const double mid = s.lanes.end_s / 2;
  const auto a = range_stats(s.input(), between(0, mid));
  const auto b = range_stats(s.input(), between(std::nextafter(mid, 1e9), s.lanes.end_s));
  for (int t = 0; t < 2; ++t) {
    EXPECT_EQ(a[t].figures.passes + b[t].figures.passes, whole[t].figures.passes);
    EXPECT_EQ(a[t].figures.steals + b[t].figures.steals, whole[t].figures.steals);
    EXPECT_LE(a[t].figures.possession_s, a[t].figures.running_s + 1e-9);
    EXPECT_LE(a[t].figures.running_s, mid + 1e-9);
  }
}

TEST(TimeRange, IntersectionKeepsOnlyTheCommonStretches) {
  TimeRange a{{{0, 10}, {20, 30}}};
  TimeRange r = intersect(a, between(5, 25));
  ASSERT_EQ(r.spans.size(), 2u);
  EXPECT_EQ(r.spans[0], (std::pair<double, double>{5, 10}));
  EXPECT_EQ(r.spans[1], (std::pair<double, double>{20, 25}));
  EXPECT_DOUBLE_EQ(r.overlap(0, 100), 10);
  EXPECT_TRUE(r.contains(22));
  EXPECT_FALSE(r.contains(15));
  EXPECT_TRUE(intersect(a, between(11, 19)).spans.empty());
}

}  // namespace
}  // namespace skillscope::replay
