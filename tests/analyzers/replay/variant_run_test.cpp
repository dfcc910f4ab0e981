// The variant view's engine against `skillscope compare`: the divergent spans of config B
// computed over the session's frames, or read from the database `compare --db` wrote,
// equal the comparison compare_log makes of the same log and configs.
#include "analyzers/replay/variant_run.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "analyzers/compare/compare_run.h"
#include "analyzers/compare/comparison_store.h"
#include "analyzers/replay/variant_lanes.h"
#include "core/config/project_config.h"
#include "tests/analyzers/replay/replay_test_support.h"
#include "tests/support/temp_dir.h"

namespace skillscope::replay {
namespace {

using analyzers::DivergentSpan;

std::string variant_file() {
  return std::string(SKILLSCOPE_SAMPLE_LOGS) + "/../docs/variants/kick_only.pbtxt";
}

struct Configs {
  project::ProjectConfig a, b;
};

Configs configs() {
  auto a = project::load_project_config("");
  auto b = project::load_project_config(variant_file());
  EXPECT_TRUE(a.ok() && b.ok());
  return {std::move(*a), std::move(*b)};
}

// What `skillscope compare LOG --variant default --variant kick_only.pbtxt` computes.
analyzers::LogComparison compare_of(const Configs& c) {
  analyzers::CompareOptions o;
  o.variants = {c.a.skills, c.b.skills};
  o.analyzers = c.a.analyzers;
  o.world.fusion = c.a.fusion;
  auto r = analyzers::compare_log(testing::sample_log(), o);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().to_string());
  return std::move(*r);
}

class VariantRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    configs_ = new Configs(configs());
    expected_ = new analyzers::LogComparison(compare_of(*configs_));
  }
  static void TearDownTestSuite() {
    delete configs_;
    delete expected_;
  }
  std::shared_ptr<ReplaySession> open_session() {
    auto o = testing::default_options();
    o.skills = configs_->a.skills;
    o.config_hash = configs_->a.hash;
    auto s = ReplaySession::open(testing::sample_log(), std::move(o));
    EXPECT_TRUE(s.ok());
    (*s)->start();
    return std::move(*s);
  }
  static VariantOptions variant_options(const std::string& db = "") {
    VariantOptions v;
    v.skills = configs_->b.skills;
    v.name = variant_file();
    v.config_hash = configs_->b.hash;
    v.baseline_hash = configs_->a.hash;
    v.database = db;
    v.merge_gap_s = configs_->a.analyzers.compare_span_merge_gap;
    v.jobs = 2;
    return v;
  }
  static Configs* configs_;
  static analyzers::LogComparison* expected_;
};
Configs* VariantRunTest::configs_ = nullptr;
analyzers::LogComparison* VariantRunTest::expected_ = nullptr;

void expect_same_spans(const std::vector<DivergentSpan>& got,
                       const std::vector<DivergentSpan>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    SCOPED_TRACE("span " + std::to_string(i));
    EXPECT_EQ(got[i].team, want[i].team);
    EXPECT_EQ(got[i].robot, want[i].robot);
    EXPECT_EQ(got[i].first_frame, want[i].first_frame);
    EXPECT_EQ(got[i].last_frame, want[i].last_frame);
    EXPECT_EQ(got[i].frames, want[i].frames);
    EXPECT_EQ(got[i].start, want[i].start);
    EXPECT_EQ(got[i].end, want[i].end);
    EXPECT_STREQ(side_skill(got[i].baseline), side_skill(want[i].baseline));
    EXPECT_STREQ(side_skill(got[i].variant), side_skill(want[i].variant));
    ASSERT_EQ(got[i].baseline.has_value(), want[i].baseline.has_value());
    if (got[i].baseline) {
      EXPECT_DOUBLE_EQ(got[i].baseline->e, want[i].baseline->e);
      EXPECT_EQ(got[i].baseline->aligned, want[i].baseline->aligned);
      EXPECT_EQ(got[i].baseline->threat, want[i].baseline->threat);
    }
  }
}

TEST_F(VariantRunTest, ComputedDivergencesEqualThoseOfCompare) {
  const auto& want = expected_->pairs.at(0);
  ASSERT_FALSE(want.spans.empty()) << "kick_only diverges from the defaults on this log";
  auto session = open_session();
  VariantRun run(session, variant_options());
  run.wait();
  const auto r = run.result();
  ASSERT_TRUE(r->final);
  EXPECT_FALSE(r->stored);
  EXPECT_EQ(r->source, "computed");
  EXPECT_EQ(r->carrier_frames, want.carrier_frames);
  EXPECT_EQ(r->agree_frames, want.agree_frames);
  EXPECT_EQ(run.progress().decisions, expected_->decisions.at(1));
  expect_same_spans(r->spans, by_start(want.spans, *session->origin()));
  // The divergence lane: one span per divergence, on the session's clock.
  ASSERT_EQ(r->divergence.spans.size(), want.spans.size());
  for (std::size_t i = 0; i < r->spans.size(); ++i) {
    EXPECT_DOUBLE_EQ(r->divergence.spans[i].t0, session->t_rel_of(r->spans[i].start));
    EXPECT_DOUBLE_EQ(r->divergence.spans[i].t1, session->t_rel_of(r->spans[i].end));
  }
  EXPECT_FALSE(r->a.spans.empty());
  EXPECT_FALSE(r->b.spans.empty());
}

TEST_F(VariantRunTest, GhostDecisionsAreConfigBsOnTheirFrames) {
  auto session = open_session();
  VariantRun run(session, variant_options());
  run.wait();
  // kick_only: every decision of B is K, with a target and a command.
  std::size_t seen = 0;
  for (std::uint64_t i = 0; i < session->frame_count(); i += 97) {
    auto d = run.decision(i);
    if (!d) continue;
    ++seen;
    EXPECT_EQ(d->frame_index, i);
    EXPECT_EQ(d->decision.skill, skills::Skill::kKick);
  }
  EXPECT_GT(seen, 0u);
  EXPECT_FALSE(run.decision(session->frame_count() + 10).has_value());
}

TEST_F(VariantRunTest, ReadsTheSpansCompareStoredWhenTheDatabaseHasThem) {
  testing::TempDir dir;
  const std::string path = dir.file("c.db");
  {
    auto db = analyzers::store::Database::open(path);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(analyzers::write_comparisons(
                    *db, *expected_,
                    {{"default", configs_->a.hash}, {variant_file(), configs_->b.hash}}, "both",
                    "test")
                    .ok());
  }
  auto session = open_session();
  VariantRun run(session, variant_options(path));
  run.wait();
  auto r = run.result();
  EXPECT_TRUE(r->stored);
  EXPECT_NE(r->source.find("comparison"), std::string::npos) << r->source;
  expect_same_spans(r->spans, by_start(expected_->pairs.at(0).spans, *session->origin()));
  EXPECT_TRUE(run.problems().empty());

  // The spans shown are the stored rows: one deleted is one fewer in the view.
  {
    auto db = analyzers::store::Database::open(path);
    ASSERT_TRUE(db->exec("DELETE FROM divergences WHERE rank = 1").ok());
  }
  VariantRun again(session, variant_options(path));
  again.wait();
  EXPECT_EQ(again.result()->spans.size(), expected_->pairs.at(0).spans.size() - 1);
}

TEST_F(VariantRunTest, ADatabaseWithoutTheComparisonIsReportedAndTheSpansComputed) {
  testing::TempDir dir;
  const std::string path = dir.file("empty.db");
  { ASSERT_TRUE(analyzers::store::Database::open(path).ok()); }
  auto session = open_session();
  VariantRun run(session, variant_options(path));
  run.wait();
  EXPECT_EQ(run.result()->source, "computed");
  ASSERT_EQ(run.problems().size(), 1u);
  EXPECT_NE(run.problems()[0].message.find("holds no comparison"), std::string::npos);
  EXPECT_EQ(run.result()->spans.size(), expected_->pairs.at(0).spans.size());

  VariantRun missing(session, variant_options(dir.file("nope.db")));
  missing.wait();
  ASSERT_EQ(missing.problems().size(), 1u);
  EXPECT_NE(missing.problems()[0].message.find("no such database"), std::string::npos);
}

// Until `run` has decided on some frames (the stop then lands inside run_decisions).
bool has_started(const VariantRun& run) {
  const auto t0 = std::chrono::steady_clock::now();
  while (run.progress().frames == 0) {
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(30)) return false;
    std::this_thread::yield();
  }
  return true;
}

TEST_F(VariantRunTest, StoppingWhileItComputesEndsTheWorkerEarly) {
  auto session = open_session();
  VariantRun run(session, variant_options());
  ASSERT_TRUE(has_started(run));
  const auto t0 = std::chrono::steady_clock::now();
  run.stop();
  run.wait();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  session->wait();
  const auto p = run.progress();
  EXPECT_GT(p.frames, 0u);
  EXPECT_LT(p.frames, session->frame_count());
  EXPECT_LT(p.decisions, expected_->decisions.at(1));
  EXPECT_FALSE(p.done);
  EXPECT_FALSE(run.result()->final);
}

TEST_F(VariantRunTest, DestroyingWhileItComputesStopsTheWorkerWithinABound) {
  auto session = open_session();
  auto run = std::make_unique<VariantRun>(session, variant_options());
  ASSERT_TRUE(has_started(*run));
  const auto t0 = std::chrono::steady_clock::now();
  run.reset();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  session->wait();
  EXPECT_TRUE(session->progress().all_done());
}

TEST_F(VariantRunTest, TheRunKeepsItsSessionAliveAfterItsOwnerLetsGo) {
  auto session = open_session();
  const std::weak_ptr<ReplaySession> watch = session;
  auto run = std::make_unique<VariantRun>(session, variant_options());
  session.reset();  // as a window replacing its log would
  EXPECT_FALSE(watch.expired());
  run->wait();  // reads the session to the end and compares with A
  const auto r = run->result();
  ASSERT_TRUE(r->final);
  EXPECT_EQ(r->spans.size(), expected_->pairs.at(0).spans.size());
  run.reset();
  EXPECT_TRUE(watch.expired());  // the run held the last reference
}

TEST_F(VariantRunTest, ARunOverASessionThatNeverStartsEndsOnStop) {
  auto o = testing::default_options();
  auto opened = ReplaySession::open(testing::sample_log(), std::move(o));
  ASSERT_TRUE(opened.ok());
  std::shared_ptr<ReplaySession> session = std::move(*opened);  // never started: no frame
  VariantRun run(session, variant_options());
  EXPECT_EQ(run.progress().frames, 0u);
  const auto t0 = std::chrono::steady_clock::now();
  run.stop();
  run.wait();  // the wait for the first frame ends on the stop
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2));
  EXPECT_FALSE(run.progress().done);
}

}  // namespace
}  // namespace skillscope::replay
