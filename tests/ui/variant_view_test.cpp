// The variant view with real widgets: a window replaying the sample log with the defaults
// (A) opens docs/variants/kick_only.pbtxt (B); its lanes and divergence table equal what
// `skillscope compare` computes for the same log and configs, and the controls seek there.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QImage>
#include <QTest>
#include <chrono>

#include "analyzers/compare/compare_run.h"
#include "analyzers/replay/variant_lanes.h"
#include "core/config/project_config.h"
#include "analyzers/replay/replay_options.h"
#include "tests/analyzers/replay/replay_test_support.h"
#include "tests/support/temp_dir.h"
#include "tests/ui/window_wait.h"
#include "ui/main_window.h"

namespace skillscope::ui {
namespace {

std::string variant_file() {
  return std::string(SKILLSCOPE_SAMPLE_LOGS) + "/../docs/variants/kick_only.pbtxt";
}

// compare_log over the sample log, defaults against kick_only: the spans by start time.
const std::vector<analyzers::DivergentSpan>& expected_spans() {
  static const auto spans = [] {
    auto a = project::load_project_config("");
    auto b = project::load_project_config(variant_file());
    EXPECT_TRUE(a.ok() && b.ok());
    analyzers::CompareOptions o;
    o.variants = {a->skills, b->skills};
    o.analyzers = a->analyzers;
    o.world.fusion = a->fusion;
    auto r = analyzers::compare_log(testing::sample_log(), o);
    EXPECT_TRUE(r.ok());
    return replay::by_start(r->pairs.at(0).spans, Timestamp{});  // compared by time
  }();
  return spans;
}

class VariantWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    GuiOptions o;
    o.replay = testing::default_options();
    o.dialogs = false;
    w_ = std::make_unique<MainWindow>(o);
    w_->resize(1500, 1000);
    w_->show();
    ASSERT_TRUE(w_->open_log(QString::fromStdString(testing::sample_log())));
  }
  void open_and_wait() {
    ASSERT_TRUE(w_->open_variant(QString::fromStdString(variant_file())))
        << w_->status_text().toStdString();
    ASSERT_NE(w_->variant_panel()->run(), nullptr);
    ASSERT_TRUE(testing::wait_until_settled(*w_));
    // The panel's timer takes B's final result.
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return w_->variant_panel()->result() && w_->variant_panel()->result()->final; },
        60000));
  }
  double now() const { return w_->playback()->time(); }
  std::unique_ptr<MainWindow> w_;
};

TEST_F(VariantWindow, LanesAndTableEqualTheDivergencesOfCompare) {
  open_and_wait();
  const auto& want = expected_spans();
  ASSERT_FALSE(want.empty());
  const auto& lanes = w_->timeline()->variant_lanes();
  ASSERT_EQ(lanes.size(), 3u);
  EXPECT_EQ(lanes[0].kind, replay::LaneKind::kVariantA);
  EXPECT_EQ(lanes[1].kind, replay::LaneKind::kVariantB);
  const auto& div = lanes[2];
  EXPECT_EQ(div.kind, replay::LaneKind::kDivergence);
  ASSERT_EQ(div.spans.size(), want.size());
  auto* s = w_->host()->session();
  for (std::size_t i = 0; i < want.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_DOUBLE_EQ(div.spans[i].t0, s->t_rel_of(want[i].start));
    EXPECT_DOUBLE_EQ(div.spans[i].t1, s->t_rel_of(want[i].end));
    EXPECT_EQ(div.spans[i].label, std::string(replay::side_skill(want[i].baseline)) + ">" +
                                      replay::side_skill(want[i].variant));
  }
  auto* table = w_->variant_panel()->table();
  ASSERT_EQ(table->rowCount(), static_cast<int>(want.size()));
  EXPECT_EQ(table->item(0, VariantPanel::kSkillA)->text().toStdString(),
            replay::side_skill(want[0].baseline));
  EXPECT_EQ(table->item(0, VariantPanel::kSkillB)->text().toStdString(), "K");
  EXPECT_TRUE(w_->status_text().contains("kick_only.pbtxt: agreement"))
      << w_->status_text().toStdString();
  // The lanes are drawn below the others.
  EXPECT_GT(w_->timeline()->lane_y(replay::LaneKind::kDivergence),
            w_->timeline()->lane_y(replay::LaneKind::kDataQuality));
}

TEST_F(VariantWindow, ARowClickAndNextPreviousDivergenceSeekToTheSpans) {
  open_and_wait();
  const auto& want = expected_spans();
  ASSERT_GE(want.size(), 2u);
  auto* s = w_->host()->session();
  const int last = static_cast<int>(want.size()) - 1;
  w_->variant_panel()->table()->cellClicked(last, 0);
  EXPECT_NEAR(now(), s->t_rel_of(want.back().start), 1e-9);
  w_->seek(0);
  // Strictly after the cursor: a span starting at 0 itself is passed over.
  const double first = s->t_rel_of(want[0].start);
  w_->action("divergence_next")->trigger();
  EXPECT_NEAR(now(), first > 1e-9 ? first : s->t_rel_of(want[1].start), 1e-9);
  const double here = now();
  w_->action("divergence_next")->trigger();
  EXPECT_GT(now(), here);
  w_->action("divergence_prev")->trigger();
  EXPECT_NEAR(now(), here, 1e-9);
}

TEST_F(VariantWindow, TheGhostShowsConfigBsDecisionAndTogglesLikeTheOtherOverlays) {
  open_and_wait();
  const auto& want = expected_spans();
  ASSERT_FALSE(want.empty());
  w_->show_index(static_cast<std::size_t>(want[0].first_frame));
  const auto* view = w_->field_view()->view();
  ASSERT_NE(view, nullptr);
  ASSERT_TRUE(view->variant_decision.has_value());
  EXPECT_EQ(view->variant_decision->decision.skill, skills::Skill::kKick);
  const QImage with = w_->field_view()->grab().toImage();
  w_->action("overlay_variant")->trigger();  // off
  QApplication::processEvents();
  const QImage without = w_->field_view()->grab().toImage();
  EXPECT_NE(with, without);
  w_->action("overlay_variant")->trigger();  // on again
  QApplication::processEvents();
  EXPECT_EQ(w_->field_view()->grab().toImage(), with);
}

TEST_F(VariantWindow, ABadVariantFileIsNamedWithItsLineAndNothingOpens) {
  testing::TempDir dir;
  const std::string bad = dir.file("bad.pbtxt");
  {
    QFile f(QString::fromStdString(bad));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("skills {\n  sda { no_such_field: 3 }\n}\n");
  }
  EXPECT_FALSE(w_->open_variant(QString::fromStdString(bad)));
  EXPECT_TRUE(w_->status_text().contains("bad.pbtxt")) << w_->status_text().toStdString();
  EXPECT_TRUE(w_->status_text().contains("no_such_field")) << w_->status_text().toStdString();
  EXPECT_EQ(w_->variant_panel()->run(), nullptr);
}

TEST_F(VariantWindow, ClosingTheVariantRemovesItsLanesAndOpeningAnotherLogKeepsIt) {
  open_and_wait();
  w_->close_variant();
  EXPECT_TRUE(w_->timeline()->variant_lanes().empty());
  EXPECT_EQ(w_->variant_panel()->run(), nullptr);
  ASSERT_TRUE(w_->open_variant(QString::fromStdString(variant_file())));
  ASSERT_TRUE(w_->open_log(QString::fromStdString(testing::sample_log())));
  EXPECT_NE(w_->variant_panel()->run(), nullptr);  // restarted over the new session
}

TEST_F(VariantWindow, ClosingTheWindowWhileBIsComputedStopsItsWorkerAndLetsGoOfTheSession) {
  ASSERT_TRUE(w_->open_variant(QString::fromStdString(variant_file())));
  ASSERT_NE(w_->variant_panel()->run(), nullptr);
  EXPECT_FALSE(w_->variant_panel()->run()->progress().done);
  const std::weak_ptr<const replay::ReplaySession> session = w_->host()->shared_session();
  const auto t0 = std::chrono::steady_clock::now();
  w_.reset();  // neither hangs nor leaves a worker reading the session
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  EXPECT_TRUE(session.expired());
}

TEST_F(VariantWindow, OpeningAnotherLogWhileBIsComputedStartsItOverOnTheNewSession) {
  ASSERT_TRUE(w_->open_variant(QString::fromStdString(variant_file())));
  const std::weak_ptr<const replay::ReplaySession> old = w_->host()->shared_session();
  ASSERT_NE(w_->variant_panel()->run(), nullptr);
  ASSERT_TRUE(w_->open_log(QString::fromStdString(testing::sample_log())));
  EXPECT_TRUE(old.expired());  // B's old worker stopped and let go of the old session
  ASSERT_NE(w_->variant_panel()->run(), nullptr);
  open_and_wait();  // and B over the new one runs to the end
  EXPECT_EQ(w_->timeline()->variant_lanes().at(2).spans.size(), expected_spans().size());
}

}  // namespace
}  // namespace skillscope::ui
