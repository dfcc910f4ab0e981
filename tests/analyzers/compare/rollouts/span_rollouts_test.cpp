// The rollouts of a comparison's divergent spans: which spans are picked, the spans' frames
// read again from their logs, paired batches whose results do not depend on the threads.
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
  s.first_frame = first_frame;
  return s;
}

// Two logs, one pair (baseline against variant 1): spans of the given durations.
ComparisonReport report_of(const std::vector<std::vector<double>>& durations) {
  ComparisonReport r;
  r.variants = {{"default", "a"}, {"b.pbtxt", "b"}};
  for (const auto& log : durations) {
    LogComparison l;
    l.pairs.resize(1);
    double t = 0;
    for (double d : log) {
      l.pairs[0].spans.push_back(span(t, d));
      t += d + 1;
    }
    r.logs.push_back(std::move(l));
  }
  return r;
}

TEST(PickSpans, TakesTheLongestSpansOverAllLogsWithTiesInLogOrder) {
  const auto r = report_of({{0.5, 2.0, 1.0}, {1.0, 3.0}});
  const auto picked = pick_spans(r, 1, 4);
  ASSERT_EQ(picked.size(), 4u);
  // 3.0 (log 1), 2.0 (log 0), then the two of 1.0: log 0's before log 1's.
  EXPECT_DOUBLE_EQ(picked[0].span.duration(), 3.0);
  EXPECT_EQ(picked[0].log, 1u);
  EXPECT_EQ(picked[0].log_rank, 2u);
  EXPECT_DOUBLE_EQ(picked[1].span.duration(), 2.0);
  EXPECT_EQ(picked[1].log, 0u);
  EXPECT_EQ(picked[2].log, 0u);
  EXPECT_EQ(picked[2].log_rank, 3u);
  EXPECT_EQ(picked[3].log, 1u);
  EXPECT_EQ(picked[3].log_rank, 1u);
  for (std::size_t i = 0; i < picked.size(); ++i) {
    EXPECT_EQ(picked[i].rank, i + 1);
    EXPECT_EQ(picked[i].variant, 1u);
  }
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
  std::vector<std::vector<world::RolloutEnd>> ends_by_jobs[2];
  for (unsigned jobs : {1u, 2u}) {
    o.jobs = jobs;
    auto out = run_span_rollouts(report, co.variants, world::WorldOptions{}, o);
    ASSERT_TRUE(out.ok()) << out.error().to_string();
    EXPECT_EQ(out->settings.rollouts, 3);
    ASSERT_EQ(out->spans.size(), std::min<std::size_t>(3, report.logs[0].pairs[0].spans.size()));
    int rolled = 0;
    for (const auto& s : out->spans) {
      EXPECT_TRUE(s.baseline.size() == 3u || s.baseline.empty());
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
