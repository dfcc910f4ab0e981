// The rollouts of a comparison's divergent possessions: spans grouped into possessions and
// sampled uniformly, their frames read again from their logs, paired batches whose results
// do not depend on the threads, a start that cannot be rolled out counted.
#include "analyzers/compare/rollouts/span_rollouts.h"

#include <gtest/gtest.h>

#include "analyzers/compare/compare_run.h"
#include "core/sim/sim_config_io.h"

namespace skillscope::analyzers {
namespace {

DivergentSpan span(double t_start, double duration, std::uint64_t first_frame = 0) {
  DivergentSpan s;
  s.t_start = t_start;
  s.t_end = t_start + duration;
  s.start = Timestamp::from_seconds(t_start);
  s.end = Timestamp::from_seconds(t_start + duration);
  s.first_frame = first_frame;
  return s;
}

// Logs of one pair (baseline against variant 1): yellow's spans starting at the given
// times, and the times that end a possession of yellow.
ComparisonReport report_of(const std::vector<std::vector<double>>& starts,
                           const std::vector<std::vector<double>>& ends = {}) {
  ComparisonReport r;
  r.variants = {{"default", "a"}, {"b.pbtxt", "b"}};
  for (std::size_t l = 0; l < starts.size(); ++l) {
    LogComparison log;
    log.pairs.resize(1);
    for (double t : starts[l]) log.pairs[0].spans.push_back(span(t, 0.5));
    if (l < ends.size()) {
      for (double t : ends[l])
        log.possessions[static_cast<int>(world::TeamColor::kYellow)].ends.push_back(
            Timestamp::from_seconds(t));
      log.possessions[static_cast<int>(world::TeamColor::kYellow)].kicks = ends[l].size();
    }
    r.logs.push_back(std::move(log));
  }
  return r;
}

TEST(PickSpans, GroupsSpansIntoPossessionsStartingEachAtItsFirstSpan) {
  // Log 0: spans at 4 s and 1 s lie in yellow's first possession (it ends at 5 s), the one
  // at 6 s in the next; log 1's span is a possession of its own.
  const auto r = report_of({{4.0, 1.0, 6.0}, {2.0}}, {{5.0}, {}});
  std::size_t population = 0;
  const auto picked = pick_spans(r, 1, 10, 1, &population);
  EXPECT_EQ(population, 3u);
  ASSERT_EQ(picked.size(), 3u);
  EXPECT_EQ(picked[0].log, 0u);
  EXPECT_DOUBLE_EQ(picked[0].span.t_start, 1.0);
  EXPECT_EQ(picked[0].log_rank, 2u);
  EXPECT_EQ(picked[0].possession_spans, 2u);
  EXPECT_DOUBLE_EQ(picked[1].span.t_start, 6.0);
  EXPECT_EQ(picked[1].possession_spans, 1u);
  EXPECT_EQ(picked[2].log, 1u);
  for (std::size_t i = 0; i < picked.size(); ++i) {
    EXPECT_EQ(picked[i].rank, i + 1);
    EXPECT_EQ(picked[i].variant, 1u);
  }
}

TEST(PickSpans, SamplesPossessionsUniformlyWithinTheBudget) {
  // Ten possessions, a budget of four: every possession is drawn about as often as the
  // others over many seeds (not the longest first), each sample in time order.
  std::vector<double> starts, ends;
  for (int i = 0; i < 10; ++i) {
    starts.push_back(10.0 * i + 1);
    ends.push_back(10.0 * i + 5);
  }
  const auto r = report_of({starts}, {ends});
  std::vector<int> drawn(10, 0);
  const int draws = 2000;
  for (int seed = 1; seed <= draws; ++seed) {
    std::size_t population = 0;
    const auto picked = pick_spans(r, 1, 4, static_cast<std::uint64_t>(seed), &population);
    ASSERT_EQ(population, 10u);
    ASSERT_EQ(picked.size(), 4u);
    for (std::size_t i = 0; i < picked.size(); ++i) {
      if (i) EXPECT_LT(picked[i - 1].span.t_start, picked[i].span.t_start);
      ++drawn[static_cast<std::size_t>(picked[i].span.t_start / 10.0)];
    }
  }
  for (int n : drawn) EXPECT_NEAR(n, draws * 0.4, draws * 0.4 * 0.1);  // 800 +- 80
  EXPECT_EQ(pick_spans(r, 1, 4, 7).front().span.t_start,
            pick_spans(r, 1, 4, 7).front().span.t_start);
}

TEST(PickSpans, APairThatIsNotThereHasNoSpans) {
  const auto r = report_of({{1.0}});
  EXPECT_TRUE(pick_spans(r, 0, 10).empty());  // 0 is the baseline, not a pair
  EXPECT_TRUE(pick_spans(r, 2, 10).empty());
  EXPECT_EQ(pick_spans(r, 1, 10).size(), 1u);
}

TEST(SpanRollouts, ALogThatCannotBeReadAgainFailsNamingIt) {
  auto r = report_of({{1.0}});
  r.logs[0].log.path = "/nonexistent/skillscope/match.log.gz";
  SpanRolloutOptions o;
  o.rollouts = 1;
  auto out =
      run_span_rollouts(r, {skills::SkillsConfig::defaults(), skills::SkillsConfig::defaults()},
                        world::WorldOptions{}, o);
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().to_string().find("/nonexistent/skillscope/match.log.gz"), std::string::npos)
      << out.error().to_string();
}

// A real comparison of a sample log (the defaults against K only), its longest spans
// rolled out: every span gets K ends per side, the same for one thread and two.
TEST(SpanRollouts, EverySpanOfASampleLogGetsKPairedEndsWhateverTheThreads) {
  auto kick_only = skills::SkillsConfig::defaults();
  kick_only.kick_only = true;
  CompareOptions co;
  co.variants = {skills::SkillsConfig::defaults(), kick_only};
  co.target_groups = {0, 0};
  auto log = compare_log(std::string(SKILLSCOPE_SAMPLE_LOGS) + "/match_seed1.log.gz", co);
  ASSERT_TRUE(log.ok()) << log.error().to_string();
  std::vector<LogComparison> logs;
  logs.push_back(std::move(log.value()));
  const auto report = make_report({{"default", "a"}, {"kick_only", "b"}}, std::move(logs));
  ASSERT_FALSE(report.logs[0].pairs[0].spans.empty());

  SpanRolloutOptions o;
  o.rollouts = 3;
  o.max_spans = 3;
  o.params =
      sim::rollout_params_from(sim::sim_settings_from(config::SimConfig(), "defaults").value());
  o.params.horizon = 1.0;
  o.team = world::TeamColor::kYellow;
  std::vector<std::vector<world::RolloutEnd>> ends_by_jobs[2];
  for (unsigned jobs : {1u, 2u}) {
    o.jobs = jobs;
    auto out = run_span_rollouts(report, co.variants, world::WorldOptions{}, o);
    ASSERT_TRUE(out.ok()) << out.error().to_string();
    EXPECT_EQ(out->settings.rollouts, 3);
    ASSERT_EQ(out->sampling.size(), 1u);
    // The team's possessions: yellow's kicks and the steals from it in the log.
    EXPECT_EQ(out->sampling[0].team_possessions,
              report.logs[0].possessions[static_cast<int>(world::TeamColor::kYellow)].count());
    ASSERT_EQ(out->spans.size(), std::min<std::size_t>(3, out->sampling[0].divergent_possessions));
    int rolled = 0;
    for (const auto& s : out->spans) {
      EXPECT_TRUE(s.baseline.size() == 3u || s.not_started.has_value());
      EXPECT_EQ(s.baseline_flags.kicked.size(), s.baseline.size());
      EXPECT_EQ(s.baseline.size(), s.variant_ends.size());
      rolled += s.baseline.empty() ? 0 : 1;
      ends_by_jobs[jobs - 1].push_back(s.baseline);
      ends_by_jobs[jobs - 1].push_back(s.variant_ends);
    }
    EXPECT_GT(rolled, 0);
  }
  EXPECT_EQ(ends_by_jobs[0], ends_by_jobs[1]);
}

}  // namespace
}  // namespace skillscope::analyzers
