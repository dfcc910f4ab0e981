// The replay window as a user drives it: open, seek, step, shortcuts, overlays, lanes.
#include "ui/main_window.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QTest>
#include <chrono>

#include "analyzers/replay/frame_view.h"
#include "core/log/log_reader.h"
#include "tests/analyzers/replay/replay_test_support.h"
#include "tests/support/log_builder.h"
#include "tests/support/temp_dir.h"
#include "tests/ui/window_wait.h"

namespace skillscope::ui {
namespace {

using testing::sample_log;

GuiOptions options() {
  GuiOptions o;
  o.replay = testing::default_options();
  o.dialogs = false;
  return o;
}

// A window with the sample log open and every worker finished.
class OpenWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>(options());
    window_->resize(1400, 900);
    window_->show();
    ASSERT_TRUE(window_->open_log(QString::fromStdString(sample_log())));
    ASSERT_TRUE(testing::wait_until_settled(*window_));
  }
  replay::ReplaySession& session() { return *window_->host()->session(); }
  std::unique_ptr<MainWindow> window_;
};

TEST_F(OpenWindow, SeekShowsTheEnginesFrameAtThatTime) {
  for (double t : {12.3, 45.0, 3.25, 59.0, 0.0}) {
    window_->seek(t);
    const auto expected = session().index_at(t);
    ASSERT_TRUE(window_->current_index());
    EXPECT_EQ(*window_->current_index(), *expected) << "t = " << t;
    world::WorldFrame f;
    ASSERT_TRUE(session().frame(*expected, f));
    ASSERT_TRUE(window_->field_view()->view());
    EXPECT_TRUE(testing::same_frame(window_->field_view()->view()->frame, f));
  }
}

TEST_F(OpenWindow, FrameStepsLandOnConsecutiveFrames) {
  window_->seek(20.0);
  const std::size_t i = *window_->current_index();
  window_->step_frame(+1);
  EXPECT_EQ(*window_->current_index(), i + 1);
  window_->step_frame(+1);
  window_->step_frame(-1);
  EXPECT_EQ(*window_->current_index(), i + 1);
  EXPECT_DOUBLE_EQ(window_->playback()->time(), session().t_rel(i + 1));
}

TEST_F(OpenWindow, KeyboardShortcutsStepSeekPlayAndChangeSpeed) {
  QApplication::setActiveWindow(window_.get());
  ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
  window_->seek(10.0);
  const std::size_t i = *window_->current_index();
  QTest::keyClick(window_.get(), Qt::Key_Right);
  EXPECT_EQ(*window_->current_index(), i + 1);
  QTest::keyClick(window_.get(), Qt::Key_Left);
  EXPECT_EQ(*window_->current_index(), i);
  const double t = window_->playback()->time();
  QTest::keyClick(window_.get(), Qt::Key_Right, Qt::ShiftModifier);
  EXPECT_NEAR(window_->playback()->time(), t + 0.5, 1e-9);
  QTest::keyClick(window_.get(), Qt::Key_Right, Qt::ControlModifier);
  EXPECT_NEAR(window_->playback()->time(), t + 5.5, 1e-9);
  QTest::keyClick(window_.get(), Qt::Key_BracketRight);
  EXPECT_DOUBLE_EQ(window_->playback()->rate(), 2.0);
  QTest::keyClick(window_.get(), Qt::Key_BracketLeft);
  QTest::keyClick(window_.get(), Qt::Key_BracketLeft);
  EXPECT_DOUBLE_EQ(window_->playback()->rate(), 0.5);
  QTest::keyClick(window_.get(), Qt::Key_Space);
  EXPECT_TRUE(window_->playback()->playing());
  // Playing moves the clock by wall time: wait until it has, however busy the machine.
  EXPECT_TRUE(QTest::qWaitFor([&] { return window_->playback()->time() > t + 5.5; }, 10000));
  QTest::keyClick(window_.get(), Qt::Key_Space);
  EXPECT_FALSE(window_->playback()->playing());
  EXPECT_GT(window_->playback()->time(), t + 5.5);  // it moved while playing
  QTest::keyClick(window_.get(), Qt::Key_Home);
  EXPECT_EQ(*window_->current_index(), 0u);
}

TEST_F(OpenWindow, NextAndPreviousEventJumpToKicks) {
  const auto lanes = window_->host()->lanes();
  ASSERT_TRUE(lanes);
  const auto& kicks = lanes->lane(replay::LaneKind::kKicks).marks;
  ASSERT_GE(kicks.size(), 2u);
  window_->set_event_kind(replay::EventKind::kKick);
  window_->seek(0);
  window_->jump_event(true);
  EXPECT_NEAR(window_->playback()->time(), kicks[0].t, 1e-9);
  window_->jump_event(true);
  EXPECT_NEAR(window_->playback()->time(), kicks[1].t, 1e-9);
  window_->jump_event(false);
  EXPECT_NEAR(window_->playback()->time(), kicks[0].t, 1e-9);
}

TEST_F(OpenWindow, ClickingTheTimelineSeeksThereAndAMarkSnapsToItsTime) {
  TimelineView* tl = window_->timeline();
  const int y = tl->lane_y(replay::LaneKind::kPossession);
  QTest::mouseClick(tl, Qt::LeftButton, {}, QPoint(static_cast<int>(tl->x_of(30.0)), y));
  const double per_px = tl->t_of(tl->x_of(30.0) + 1) - 30.0;
  EXPECT_NEAR(window_->playback()->time(), 30.0, 2 * per_px);
  EXPECT_EQ(*window_->current_index(), *session().index_at(window_->playback()->time()));
  const auto& kick = window_->host()->lanes()->lane(replay::LaneKind::kKicks).marks.at(1);
  QTest::mouseClick(tl, Qt::LeftButton, {},
                    QPoint(static_cast<int>(std::lround(tl->x_of(kick.t))),
                           tl->lane_y(replay::LaneKind::kKicks)));
  EXPECT_DOUBLE_EQ(window_->playback()->time(), kick.t);
  EXPECT_TRUE(
      tl->detail_at(QPointF(tl->x_of(kick.t), tl->lane_y(replay::LaneKind::kKicks))).has_value());
}

TEST_F(OpenWindow, EachOverlayToggleChangesTheFieldWhereItApplies) {
  // A D_R or D_M frame has something to show for every decision overlay.
  std::optional<std::size_t> chosen;
  for (std::size_t i = 0; i < session().frame_count() && !chosen; ++i) {
    world::WorldFrame f;
    session().frame(i, f);
    const auto d = session().decision(f.index);
    if (d && d->decision.skill == skills::Skill::kDribbleRotate && !d->command.path.empty())
      chosen = i;
  }
  ASSERT_TRUE(chosen) << "no D_R frame in the sample log";
  window_->show_index(*chosen);
  FieldView* fv = window_->field_view();
  const QImage all = fv->grab().toImage();
  for (const auto& info : overlay_infos()) {
    if (info.overlay == Overlay::kPasses && fv->view()->passes.empty()) continue;
    if (info.overlay == Overlay::kTrail)
      continue;  // a dribbled ball's trail hides under the robot: below
    if (info.overlay == Overlay::kVariant) continue;  // no variant open: variant_view_test
    QAction* a = window_->action(QString("overlay_%1").arg(info.key));
    ASSERT_TRUE(a);
    a->setChecked(false);
    EXPECT_NE(fv->grab().toImage(), all) << info.key << " changed nothing";
    EXPECT_FALSE(fv->overlays().has(info.overlay));
    a->setChecked(true);
    EXPECT_EQ(fv->grab().toImage(), all) << info.key;
  }
}

TEST_F(OpenWindow, TheTrailOverlayDrawsARollingBallsPath) {
  std::optional<std::size_t> chosen;
  replay::FrameView v;
  for (std::size_t i = 0; i < session().frame_count() && !chosen; i += 5) {
    replay::frame_view(session(), i, v);
    if (v.trail.size() > 10 && (v.trail.front().pos - v.trail.back().pos).norm() > 1.0) chosen = i;
  }
  ASSERT_TRUE(chosen) << "no rolling ball in the sample log";
  window_->show_index(*chosen);
  const QImage with = window_->field_view()->grab().toImage();
  window_->action("overlay_trail")->setChecked(false);
  EXPECT_NE(window_->field_view()->grab().toImage(), with);
  window_->action("overlay_trail")->setChecked(true);
}

TEST(MainWindow, ASeekPastWhatIsIndexedLandsOnceTheIndexerGetsThere) {
  MainWindow w(options());
  ASSERT_TRUE(w.open_log(QString::fromStdString(sample_log())));
  w.seek(55.0);  // what --at does, right after opening
  ASSERT_TRUE(testing::wait_until_settled(w));
  EXPECT_DOUBLE_EQ(w.playback()->time(), 55.0);
  EXPECT_EQ(*w.current_index(), *w.host()->session()->index_at(55.0));
}

TEST(MainWindow, OpeningALogReturnsAtOnceAndShowsTheFirstFrameWhenItComes) {
  MainWindow w(options());
  w.show();
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(w.open_log(QString::fromStdString(sample_log())));
  // The GUI thread waited for no frame: indexing the whole log takes far longer.
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));
  EXPECT_FALSE(w.host()->session()->progress().all_done());
  // What the status line says until the first frame: the file and how much is read.
  EXPECT_TRUE(w.status_text().startsWith("Opening match_seed1.log.gz, reading"))
      << w.status_text().toStdString();
  EXPECT_FALSE(w.status_text().contains("analysing")) << w.status_text().toStdString();
  // The host's poll shows frame 0 as soon as it exists, while the workers go on.
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.current_index().has_value(); }, 30000));
  EXPECT_EQ(*w.current_index(), 0u);
  ASSERT_TRUE(w.field_view()->view());
  ASSERT_TRUE(testing::wait_until_settled(w));
  EXPECT_TRUE(w.status_text().contains("frames")) << w.status_text().toStdString();
}

TEST(MainWindow, MissingFileIsRefusedWithItsName) {
  MainWindow w(options());
  EXPECT_FALSE(w.open_log("/nonexistent/match.log.gz"));
  EXPECT_TRUE(w.status_text().contains("/nonexistent/match.log.gz"));
  EXPECT_TRUE(w.status_text().contains("does not exist"));
}

TEST(MainWindow, ForeignFileIsRefusedAsNotALog) {
  testing::TempDir dir;
  testing::write_file(dir.file("photo.jpg"), std::string(200, 'x'));
  MainWindow w(options());
  EXPECT_FALSE(w.open_log(QString::fromStdString(dir.file("photo.jpg"))));
  EXPECT_TRUE(w.status_text().contains("not a readable SSL log"));
}

TEST(MainWindow, DamagedLogOpensUpToItsFaultWithTheProblemShown) {
  testing::TempDir dir;
  auto reader = log::LogReader::open(sample_log());
  ASSERT_TRUE(reader.ok());
  testing::LogBuilder b;
  for (int i = 0; i < 2000; ++i) {
    auto r = reader->next();
    ASSERT_TRUE(r);
    b.record(r->timestamp.ns(), r->type,
             std::string_view(reinterpret_cast<const char*>(r->payload.data()), r->payload.size()));
  }
  b.record_header(1, 2, 4000).raw("cut off");
  const std::string path = b.write(dir.file("cut.log"));
  MainWindow w(options());
  ASSERT_TRUE(w.open_log(QString::fromStdString(path)));
  ASSERT_TRUE(testing::wait_until_settled(w));
  EXPECT_FALSE(w.host()->session()->complete());
  EXPECT_TRUE(w.status_text().contains("log damaged, shown up to its fault"))
      << w.status_text().toStdString();
  EXPECT_GT(w.host()->session()->frame_count(), 50u);
  ASSERT_TRUE(w.field_view()->view());
}

}  // namespace
}  // namespace skillscope::ui
