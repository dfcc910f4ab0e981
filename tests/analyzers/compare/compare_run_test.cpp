#include "analyzers/compare/compare_run.h"

#include <gtest/gtest.h>

#include "analyzers/compare/compare_report.h"
#include "core/skills/decision_run.h"
#include "core/world/world_stream.h"
#include "tests/support/synthetic_match.h"
#include "tests/support/temp_dir.h"

namespace skillscope::analyzers {
namespace {

skills::SkillsConfig kick_only() {
  auto c = skills::SkillsConfig::defaults();
  c.kick_only = true;
  return c;
}

skills::SkillsConfig low_delta() {
  auto c = skills::SkillsConfig::defaults();
  c.delta = 0.02;
  return c;
}

class CompareLog : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir;
    ASSERT_TRUE(testing::write_synthetic_match_file(log(), 20, 7).ok());
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string log() { return dir_->file("match.log.gz"); }

  static CompareOptions options(unsigned jobs) {
    CompareOptions o;
    o.variants = {skills::SkillsConfig::defaults(), kick_only(), low_delta()};
    o.jobs = jobs;
    o.keep_decisions = true;
    o.target_groups = {0, 0, 0};  // the three differ only in skills.sda: one planner for all
    return o;
  }

  static testing::TempDir* dir_;
};
testing::TempDir* CompareLog::dir_ = nullptr;

// What `skillscope decisions` gets for one config: run_decisions straight over the log.
std::vector<VariantDecision> direct_decisions(const std::string& path,
                                              const skills::SkillsConfig& cfg) {
  auto stream = world::WorldStream::open(path, world::WorldOptions{});
  EXPECT_TRUE(stream.ok());
  skills::FrameSource source = [&](world::WorldFrame& out) {
    auto f = stream->next();
    if (!f) return false;
    out = std::move(*f);
    return true;
  };
  std::vector<VariantDecision> rows;
  skills::run_decisions(
      source, skills::PlannerTargets{}, cfg, {},
      [&](const skills::DecisionRow& r) { rows.push_back(to_variant_decision(r)); });
  return rows;
}

TEST_F(CompareLog, EachVariantsDecisionsAreThoseOfRunDecisionsWithItsConfig) {
  auto r = compare_log(log(), options(1));
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  ASSERT_EQ(r->rows.size(), 3u);
  for (std::size_t v = 0; v < 3; ++v) {
    const auto direct = direct_decisions(log(), options(1).variants[v]);
    ASSERT_EQ(r->rows[v].size(), direct.size()) << "variant " << v;
    ASSERT_FALSE(direct.empty());
    for (std::size_t i = 0; i < direct.size(); ++i) {
      EXPECT_EQ(r->rows[v][i].frame_index, direct[i].frame_index);
      EXPECT_EQ(r->rows[v][i].skill, direct[i].skill);
      EXPECT_EQ(r->rows[v][i].branch, direct[i].branch);
      EXPECT_EQ(r->rows[v][i].e, direct[i].e);
    }
  }
}

TEST_F(CompareLog, SharingThePlannersTargetsChangesNoDecision) {
  auto apart = options(1);
  apart.target_groups.clear();
  auto a = compare_log(log(), apart);
  auto b = compare_log(log(), options(1));
  ASSERT_TRUE(a.ok() && b.ok());
  for (std::size_t v = 0; v < 3; ++v) {
    ASSERT_EQ(a->rows[v].size(), b->rows[v].size());
    for (std::size_t i = 0; i < a->rows[v].size(); ++i) {
      EXPECT_EQ(a->rows[v][i].skill, b->rows[v][i].skill);
      EXPECT_EQ(a->rows[v][i].e, b->rows[v][i].e);
    }
  }
}

TEST_F(CompareLog, TheReportIsTheSameBytesForOneAndTwoJobs) {
  auto one = compare_log(log(), options(1));
  auto two = compare_log(log(), options(2));
  ASSERT_TRUE(one.ok() && two.ok());
  const std::vector<Variant> names = {{"default", "a"}, {"k", "b"}, {"d", "c"}};
  ReportOptions ro;
  ro.episodes = true;
  const auto a = report::format_tables(
      report_tables(make_report(names, {std::move(one.value())}), ro), report::Format::kJson);
  const auto b = report::format_tables(
      report_tables(make_report(names, {std::move(two.value())}), ro), report::Format::kJson);
  EXPECT_EQ(a, b);
}

TEST_F(CompareLog, KickOnlyDivergesWhereverTheSdaDidNotKick) {
  auto r = compare_log(log(), options(1));
  ASSERT_TRUE(r.ok());
  const auto& k = r->pairs[0];
  std::uint64_t not_kick = 0;
  for (const auto& d : r->rows[0]) not_kick += d.skill != skills::Skill::kKick;
  EXPECT_EQ(k.carrier_frames - k.agree_frames, not_kick);
  EXPECT_EQ(k.confusion[kNoChoice][0] + k.confusion[0][kNoChoice], 0u);
}

TEST(CompareLogErrors, AMissingLogIsAnErrorNamingIt) {
  CompareOptions o;
  o.variants = {skills::SkillsConfig::defaults(), kick_only()};
  auto r = compare_log("/nonexistent/x.log", o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().to_string().find("/nonexistent/x.log"), std::string::npos);
}

}  // namespace
}  // namespace skillscope::analyzers
