// The analysis panels with real widgets, on a window that replays the sample log with
// its events read from a database `analyze` wrote: what a filter, a click, a Table 1 cell,
// a playlist, bookmarks and the layout do as a user drives them.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QImage>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>
#include <QTimer>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analyzers/store/database.h"
#include "tests/analyzers/replay/panel_fixture.h"
#include "tests/analyzers/replay/replay_test_support.h"
#include "tests/support/temp_dir.h"
#include "tests/ui/window_wait.h"
#include "ui/clip_frames.h"
#include "ui/clip_video.h"
#include "ui/main_window.h"

namespace skillscope::ui {
namespace {

using testing::sample_log;
using testing::stored_sample;

GuiOptions options(const std::string& bookmarks_dir = "") {
  GuiOptions o;
  o.replay = testing::default_options();
  o.replay.decisions = false;
  o.replay.database = stored_sample().db_path;
  o.dialogs = false;
  o.bookmarks_dir = QString::fromStdString(bookmarks_dir);
  return o;
}

std::unique_ptr<MainWindow> open_window(const std::string& log, const std::string& bookmarks_dir) {
  auto w = std::make_unique<MainWindow>(options(bookmarks_dir));
  w->resize(1500, 950);
  w->show();
  EXPECT_TRUE(w->open_log(QString::fromStdString(log)));
  EXPECT_TRUE(testing::wait_until_settled(*w));
  w->panels()->refresh(true);
  return w;
}

int stored_count(const std::string& sql) {
  auto db = analyzers::store::Database::open_read_only(stored_sample().db_path);
  EXPECT_TRUE(db.ok());
  auto st = db->prepare(sql);
  EXPECT_TRUE(st.ok()) << sql;
  st->bind(1, stored_sample().run_id);
  EXPECT_TRUE(st->step().value());
  return static_cast<int>(st->int64(0));
}

class PanelsWindow : public ::testing::Test {
 protected:
  void SetUp() override { window_ = open_window(sample_log(), dir_.path()); }
  EventsPanel& events() { return *window_->panels()->events(); }
  Table1Panel& table1() { return *window_->panels()->table1(); }
  double now() const { return window_->playback()->time(); }
  skillscope::testing::TempDir dir_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(PanelsWindow, EventsComeFromTheDatabaseAndEachFilterGivesTheRowsItHolds) {
  EXPECT_NE(window_->host()->session()->events_source().find("sample.db"), std::string::npos);
  ASSERT_TRUE(events().set_query("kind = pass and outcome = intercepted"));
  EXPECT_EQ(
      events().shown_count(),
      stored_count("SELECT COUNT(*) FROM passes WHERE run_id = ?1 AND outcome = 'intercepted'"));
  ASSERT_TRUE(events().set_query(""));
  events().kind_box()->setCurrentText("episode");
  events().team_box()->setCurrentText("blue");
  EXPECT_EQ(events().shown_count(),
            stored_count("SELECT COUNT(*) FROM episodes WHERE run_id = ?1 AND team = 'blue'"));
  ASSERT_TRUE(events().set_query("threat_at_start"));
  EXPECT_EQ(events().shown_count(), stored_count("SELECT COUNT(*) FROM episodes WHERE run_id = ?1 "
                                                 "AND team = 'blue' AND threat_at_start = 1"));
}

TEST_F(PanelsWindow, ABadQueryShowsItsErrorAndKeepsTheLastGoodFilter) {
  ASSERT_TRUE(events().set_query("kind = steal"));
  const int steals = events().shown_count();
  EXPECT_FALSE(events().set_query("kind = steal and speed > 2"));
  EXPECT_NE(events().query_error().indexOf("speed"), -1);
  EXPECT_EQ(events().shown_count(), steals);
}

TEST_F(PanelsWindow, ClickingARowSeeksToItsTime) {
  ASSERT_TRUE(events().set_query("kind = kick"));
  ASSERT_GE(events().shown_count(), 3);
  for (int row : {2, 0, events().shown_count() - 1}) {
    auto* table = events().table();
    table->scrollTo(events().model()->index(row, 0));
    const QRect rect = table->visualRect(events().model()->index(row, 1));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, rect.center());
    EXPECT_DOUBLE_EQ(now(), events().model()->row_at(row)->t) << "row " << row;
    EXPECT_EQ(window_->current_index(), window_->host()->session()->index_at(now()));
  }
}

TEST_F(PanelsWindow, SortingByAColumnKeepsTheFilteredRows) {
  ASSERT_TRUE(events().set_query("kind = pass"));
  const int n = events().shown_count();
  events().table()->sortByColumn(3, Qt::DescendingOrder);
  EXPECT_EQ(events().shown_count(), n);
  for (int r = 1; r < n; ++r)
    EXPECT_GE(events().model()->row_at(r - 1)->robot, events().model()->row_at(r)->robot);
}

TEST_F(PanelsWindow, ClickingATableOneCellListsItsEpisodesAndSeeksToTheFirst) {
  auto* table = table1().table();
  bool clicked = false;
  for (int row = 0; row < 8 && !clicked; ++row) {
    const int col = Table1Panel::column_of(analyzers::Table1Column::kUsesTotal);
    const int count = table->item(row, col)->text().toInt();
    if (count == 0) continue;
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {},
                      table->visualItemRect(table->item(row, col)).center());
    const auto times = table1().listed_times();
    ASSERT_EQ(static_cast<int>(times.size()), count);
    EXPECT_DOUBLE_EQ(now(), times.front());
    EXPECT_EQ(table1().episodes()->count(), count);
    // An episode of the list seeks to its start.
    auto* list = table1().episodes();
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                      list->visualItemRect(list->item(count - 1)).center());
    EXPECT_DOUBLE_EQ(now(), times.back());
    clicked = true;
  }
  EXPECT_TRUE(clicked);
}

TEST_F(PanelsWindow, TheRangeRestrictedTableCountsTheStoredEpisodesStartingInTheRange) {
  const double end = window_->playback()->end();
  table1().set_range(Table1Panel::RangeChoice::kBetween, end / 4, end / 2);
  const std::int64_t o = stored_sample().origin.ns();
  int sum = 0;
  for (int row = 0; row < 8; ++row) sum += table1().table()->item(row, 3)->text().toInt();
  EXPECT_EQ(sum,
            stored_count("SELECT COUNT(*) FROM episodes WHERE run_id = ?1 AND set_piece = 0 AND "
                         "observed_skill <> 'none' AND start_t_ns BETWEEN " +
                         std::to_string(o + std::llround(end / 4 * 1e9)) + " AND " +
                         std::to_string(o + std::llround(end / 2 * 1e9))));
  table1().set_range(Table1Panel::RangeChoice::kWhole);
  int whole = 0;
  for (int row = 0; row < 8; ++row) whole += table1().table()->item(row, 3)->text().toInt();
  EXPECT_EQ(whole,
            stored_count("SELECT COUNT(*) FROM episodes WHERE run_id = ?1 AND set_piece = 0 AND "
                         "observed_skill <> 'none'"));
  EXPECT_GE(whole, sum);
}

TEST_F(PanelsWindow, ThePlaylistVisitsEachClipInOrderThenStops) {
  ASSERT_TRUE(events().set_query("kind = pass"));
  ASSERT_GE(events().shown_count(), 3);
  events().lead_in()->setValue(3);
  events().lead_out()->setValue(1);
  const auto spans = events().shown_spans();
  window_->panels()->play_list(spans, 3, 1);
  const auto* list = window_->panels()->playlist();
  ASSERT_TRUE(list);
  const auto clips = list->clips();
  ASSERT_EQ(clips.size(), spans.size());
  EXPECT_TRUE(window_->playback()->playing());
  for (std::size_t k = 0; k < clips.size(); ++k) {
    EXPECT_DOUBLE_EQ(now(), clips[k].t0) << "clip " << k;
    EXPECT_NEAR(clips[k].t0, std::max(0.0, spans[k].first - 3), 1e-9);
    window_->playback()->seek(clips[k].t1 + 1e-3);  // the clock reaches the clip's end
  }
  EXPECT_FALSE(window_->panels()->playing_list());
  EXPECT_FALSE(window_->playback()->playing());
  // Export writes the list played, clip for clip.
  const auto exported = window_->panels()->export_clips();
  ASSERT_EQ(exported.size(), clips.size());
  for (std::size_t k = 0; k < clips.size(); ++k) EXPECT_DOUBLE_EQ(exported[k].t0, clips[k].t0);
}

TEST_F(PanelsWindow, NextResultStepsThroughTheFilteredRowsAndClipsWhileAListPlays) {
  ASSERT_TRUE(events().set_query("kind = steal or kind = goal or kind = referee"));
  const auto spans = events().shown_spans();
  ASSERT_GE(spans.size(), 2u);
  window_->seek(0);
  window_->action("result_next")->trigger();
  EXPECT_DOUBLE_EQ(now(), spans[0].first);
  window_->action("result_next")->trigger();
  EXPECT_DOUBLE_EQ(now(), spans[1].first);
  window_->action("result_prev")->trigger();
  EXPECT_DOUBLE_EQ(now(), spans[0].first);
  window_->panels()->play_list(spans, 2, 1);
  window_->action("result_next")->trigger();
  EXPECT_DOUBLE_EQ(now(), window_->panels()->playlist()->clips()[1].t0);
  window_->action("list_stop")->trigger();
  EXPECT_FALSE(window_->panels()->playlist());
}

TEST_F(PanelsWindow, ThePlotsCursorFollowsTheReplayAndAClickOnAPlotSeeksThere) {
  auto* dock = window_->findChild<QDockWidget*>("plots_dock");
  ASSERT_TRUE(dock);
  dock->show();
  dock->raise();
  QApplication::processEvents();
  auto* plots = window_->panels()->plots();
  window_->seek(30.0);
  EXPECT_DOUBLE_EQ(plots->cursor(), now());
  window_->playback()->step(2.5);
  EXPECT_DOUBLE_EQ(plots->cursor(), now());
  for (int plot = 0; plot < plots->plot_count(); ++plot) {
    auto* view = plots->views()[static_cast<std::size_t>(plot)];
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, plots->point_of(plot, 25.0));
    // One pixel of a plot of the whole minute.
    EXPECT_NEAR(now(), 25.0, 60.0 / view->width() * 2) << "plot " << plot;
    window_->seek(0);
  }
  ASSERT_GT(plots->series(1, 0)->count(), 0);  // the ball's speed
}

TEST_F(PanelsWindow, ThePlotsFollowTheTimelinesZoom) {
  auto* plots = window_->panels()->plots();
  window_->timeline()->set_visible_range(20, 30);
  window_->seek(25);
  const auto* speed = plots->series(1, 0);
  ASSERT_GT(speed->count(), 0);
  for (const QPointF& p : speed->points()) {
    EXPECT_GE(p.x(), 20 - 0.1);
    EXPECT_LE(p.x(), 30);
  }
}

TEST_F(PanelsWindow, ClipsExportAsAPngSequenceOfEveryStepOfEachClip) {
  const std::vector<replay::Clip> clips = {{10.0, 11.0, 10.5}, {30.0, 30.4, 30.0}};
  FrameSequence seq;
  seq.fps = 10;
  seq.size = QSize(320, 200);
  QString error;
  const QString out = QString::fromStdString(dir_.file("frames"));
  EXPECT_EQ(export_frame_sequence(*window_->host()->session(), clips, seq, out, &error), 11 + 5)
      << error.toStdString();
  EXPECT_TRUE(QFile::exists(out + "/clip_01_00000.png"));
  EXPECT_TRUE(QFile::exists(out + "/clip_01_00010.png"));
  EXPECT_TRUE(QFile::exists(out + "/clip_02_00004.png"));
  EXPECT_EQ(QImage(out + "/clip_02_00004.png").size(), QSize(320, 200));
  seq.fps = 0;
  EXPECT_EQ(export_frame_sequence(*window_->host()->session(), clips, seq, out, &error), -1);
  EXPECT_NE(error.indexOf("frames per second"), -1);
}

// PATH set to `dir` (and /bin, /usr/bin for a script's tools, unless `alone`) while alive.
class PathOnly {
 public:
  explicit PathOnly(const QString& dir, bool alone = false) : saved_(qgetenv("PATH")) {
    qputenv("PATH", (alone ? dir : dir + ":/bin:/usr/bin").toLocal8Bit());
  }
  ~PathOnly() { qputenv("PATH", saved_); }

 private:
  QByteArray saved_;
};

// A stand-in ffmpeg: records its arguments and how many frames its input glob matches,
// runs `meanwhile` (a shell line: a pause, progress lines), then writes the output file (its
// last argument) or fails as told.
QString fake_ffmpeg(const std::string& dir, bool fail, const std::string& meanwhile = "") {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/ffmpeg";
  std::ofstream f(path);
  f << "#!/bin/sh\n"
    << "echo \"$@\" > " << dir << "/args.txt\n"
    << "for a; do out=\"$a\"; done\n"
    << "while [ \"$1\" != \"-i\" ]; do shift; done; ls $2 | wc -l > " << dir << "/count.txt\n"
    << meanwhile << "\n"
    << (fail ? "echo 'Unknown encoder libx264' >&2; exit 1\n" : "echo video > \"$out\"\n");
  f.close();
  std::filesystem::permissions(path, std::filesystem::perms::owner_all);
  return QString::fromStdString(dir);
}

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST_F(PanelsWindow, ClipsEncodeAsOneVideoOfEveryStepInOrderWithFfmpeg) {
  const std::vector<replay::Clip> clips = {{10.0, 11.0, 10.5}, {30.0, 30.4, 30.0}};
  FrameSequence seq;
  seq.fps = 10;
  seq.size = QSize(320, 200);
  const std::string bin = dir_.file("bin");
  const PathOnly path(fake_ffmpeg(bin, false));
  ASSERT_EQ(find_ffmpeg(), QString::fromStdString(bin + "/ffmpeg"));
  QString error;
  const QString out = QString::fromStdString(dir_.file("clips.mp4"));
  EXPECT_EQ(export_clip_video(*window_->host()->session(), clips, seq, out, &error), 11 + 5)
      << error.toStdString();
  EXPECT_EQ(read_text(bin + "/count.txt"), "16\n");  // the glob reads every frame written
  const std::string args = read_text(bin + "/args.txt");
  EXPECT_NE(args.find("-framerate 10 "), std::string::npos) << args;
  EXPECT_NE(args.find("-pattern_type glob"), std::string::npos) << args;
  EXPECT_NE(args.find("-c:v libx264 -pix_fmt yuv420p " + out.toStdString()), std::string::npos)
      << args;
  EXPECT_TRUE(QFile::exists(out));
}

TEST_F(PanelsWindow, AVideoThatFfmpegCannotWriteGivesItsMessage) {
  const std::vector<replay::Clip> clips = {{10.0, 10.4, 10.0}};
  FrameSequence seq;
  seq.fps = 10;
  seq.size = QSize(160, 100);
  const PathOnly path(fake_ffmpeg(dir_.file("bin"), true));
  QString error;
  const QString out = QString::fromStdString(dir_.file("clips.mp4"));
  EXPECT_EQ(export_clip_video(*window_->host()->session(), clips, seq, out, &error), -1);
  EXPECT_NE(error.indexOf("Unknown encoder libx264"), -1) << error.toStdString();
  EXPECT_NE(error.indexOf("exit 1"), -1) << error.toStdString();
}

TEST_F(PanelsWindow, WithoutFfmpegOnThePathNoVideoIsWrittenAndTheReasonIsSaid) {
  const std::string empty = dir_.file("empty");
  std::filesystem::create_directories(empty);
  const PathOnly path(QString::fromStdString(empty), true);
  ASSERT_TRUE(find_ffmpeg().isEmpty());
  QString error;
  const QString out = QString::fromStdString(dir_.file("clips.mp4"));
  EXPECT_EQ(export_clip_video(*window_->host()->session(), {{10.0, 10.4, 10.0}}, {}, out, &error),
            -1);
  EXPECT_NE(error.indexOf("ffmpeg is not on the PATH"), -1) << error.toStdString();
  EXPECT_FALSE(QFile::exists(out));
}

// With a real ffmpeg installed (not in CI's packages), the file is an MP4: an ftyp box.
TEST_F(PanelsWindow, ARealFfmpegWritesAnMp4) {
  if (find_ffmpeg().isEmpty()) GTEST_SKIP() << "no ffmpeg on the PATH";
  FrameSequence seq;
  seq.fps = 10;
  seq.size = QSize(321, 201);  // odd sides: padded to even for yuv420p
  QString error;
  const QString out = QString::fromStdString(dir_.file("real.mp4"));
  EXPECT_EQ(export_clip_video(*window_->host()->session(), {{10.0, 10.9, 10.0}}, seq, out, &error),
            10)
      << error.toStdString();
  EXPECT_EQ(read_text(out.toStdString()).substr(4, 4), "ftyp");
}

TEST_F(PanelsWindow, AVideoExportRunsBesideTheGuiThreadWithProgressOnTheStatusLine) {
  window_->timeline()->set_selection(std::pair{10.0, 11.0});
  FrameSequence seq;
  seq.fps = 10;
  seq.size = QSize(320, 200);
  const std::string bin = dir_.file("bin");
  // Encoding takes a while and says how far it is, as ffmpeg's -progress does.
  const PathOnly path(fake_ffmpeg(bin, false, "echo frame=5; sleep 0.3; echo frame=11"));
  const QString out = QString::fromStdString(dir_.file("async.mp4"));
  auto* job = window_->panels()->export_job();
  QSignalSpy done(job, &ClipExportJob::finished);
  QSignalSpy moved(job, &ClipExportJob::progressed);
  int ticks = 0;  // the event loop turns while the job works
  QTimer tick;
  QObject::connect(&tick, &QTimer::timeout, [&] { ++ticks; });
  tick.start(10);
  bool saw_encoding = false, saw_status = false;
  QObject::connect(job, &ClipExportJob::progressed, [&] {
    saw_encoding = saw_encoding || job->stage() == ClipExportJob::Stage::kEncoding;
    saw_status = saw_status || window_->statusBar()->currentMessage().contains("Exporting clips");
  });
  ASSERT_TRUE(window_->panels()->export_video(out, OverlaySet::all(), seq))
      << window_->statusBar()->currentMessage().toStdString();
  EXPECT_TRUE(job->running());  // started, not done: export_video returned at once
  ASSERT_TRUE(done.wait(60000));
  EXPECT_TRUE(done.at(0).at(0).toBool()) << done.at(0).at(1).toString().toStdString();
  EXPECT_GT(moved.count(), 1);
  EXPECT_TRUE(saw_encoding);
  EXPECT_TRUE(saw_status);
  EXPECT_GT(ticks, 5);
  EXPECT_EQ(read_text(bin + "/count.txt"), "11\n");
  EXPECT_TRUE(QFile::exists(out));
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("Wrote 11 frames"))
      << window_->statusBar()->currentMessage().toStdString();
}

TEST_F(PanelsWindow, CancellingAVideoExportStopsFfmpegAndWritesNothing) {
  window_->timeline()->set_selection(std::pair{10.0, 10.4});
  FrameSequence seq;
  seq.fps = 10;
  seq.size = QSize(160, 100);
  const std::string bin = dir_.file("bin");
  const PathOnly path(fake_ffmpeg(bin, false, "exec sleep 60"));
  const QString out = QString::fromStdString(dir_.file("never.mp4"));
  auto* job = window_->panels()->export_job();
  QSignalSpy done(job, &ClipExportJob::finished);
  ASSERT_TRUE(window_->panels()->export_video(out, OverlaySet::all(), seq));
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return job->stage() == ClipExportJob::Stage::kEncoding; }, 30000));
  auto* cancel = window_->findChild<QPushButton*>("cancel_export");
  ASSERT_NE(cancel, nullptr);
  EXPECT_TRUE(cancel->isVisible());
  const auto t0 = std::chrono::steady_clock::now();
  QTest::mouseClick(cancel, Qt::LeftButton);
  ASSERT_TRUE(done.wait(10000));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  EXPECT_FALSE(done.at(0).at(0).toBool());
  EXPECT_EQ(done.at(0).at(1).toString(), "cancelled");
  EXPECT_FALSE(QFile::exists(out));
  EXPECT_FALSE(cancel->isVisible());
  EXPECT_FALSE(job->running());
}

TEST_F(PanelsWindow, AFailedVideoExportShowsFfmpegsMessageOnTheStatusLine) {
  window_->timeline()->set_selection(std::pair{10.0, 10.4});
  FrameSequence seq;
  seq.fps = 10;
  seq.size = QSize(160, 100);
  const PathOnly path(fake_ffmpeg(dir_.file("bin"), true));
  auto* job = window_->panels()->export_job();
  QSignalSpy done(job, &ClipExportJob::finished);
  ASSERT_TRUE(window_->panels()->export_video(QString::fromStdString(dir_.file("x.mp4")),
                                              OverlaySet::all(), seq));
  ASSERT_TRUE(done.wait(60000));
  const QString status = window_->statusBar()->currentMessage();
  EXPECT_TRUE(status.contains("Unknown encoder libx264")) << status.toStdString();
  EXPECT_TRUE(status.contains("exit 1")) << status.toStdString();
}

TEST_F(PanelsWindow, PngFramesAreWrittenBesideTheGuiThreadToo) {
  window_->timeline()->set_selection(std::pair{30.0, 30.4});
  FrameSequence seq;
  seq.fps = 10;
  seq.size = QSize(160, 100);
  const QString out = QString::fromStdString(dir_.file("pngs"));
  QSignalSpy done(window_->panels()->export_job(), &ClipExportJob::finished);
  ASSERT_TRUE(window_->panels()->export_frames(out, OverlaySet::all(), seq));
  ASSERT_TRUE(done.wait(60000));
  EXPECT_TRUE(done.at(0).at(0).toBool()) << done.at(0).at(1).toString().toStdString();
  EXPECT_TRUE(QFile::exists(out + "/clip_01_00004.png"));
}

TEST(PanelsBookmarks, SurviveARestartAndARenamedLog) {
  skillscope::testing::TempDir dir;
  const std::string first = dir.file("match.log.gz"), renamed = dir.file("renamed.log.gz");
  std::filesystem::copy_file(sample_log(), first);
  {
    auto w = open_window(first, dir.file("marks"));
    auto* b = w->panels()->bookmarks();
    ASSERT_TRUE(b->add(20.5, "press on blue 1", "#ff0000", {"threat", "DR"}))
        << b->error().toStdString();
    ASSERT_TRUE(b->add(7.25, "kick-off"));
    EXPECT_TRUE(QFile::exists(b->sidecar()));
  }
  std::filesystem::rename(first, renamed);
  auto w = open_window(renamed, dir.file("marks"));
  auto* b = w->panels()->bookmarks();
  ASSERT_EQ(b->file().bookmarks.size(), 2u) << b->error().toStdString();
  EXPECT_EQ(b->file().bookmarks[0].note, "kick-off");
  EXPECT_EQ(b->file().bookmarks[1].tags, (std::vector<std::string>{"threat", "DR"}));
  EXPECT_EQ(b->list()->count(), 2);
  w->seek(0);
  w->action("bookmark_next")->trigger();
  EXPECT_DOUBLE_EQ(w->playback()->time(), 7.25);
  w->action("bookmark_next")->trigger();
  EXPECT_DOUBLE_EQ(w->playback()->time(), 20.5);
  w->action("bookmark_prev")->trigger();
  EXPECT_DOUBLE_EQ(w->playback()->time(), 7.25);
  EXPECT_TRUE(b->export_to(QString::fromStdString(dir.file("marks.csv"))));
  QFile csv(QString::fromStdString(dir.file("marks.csv")));
  ASSERT_TRUE(csv.open(QIODevice::ReadOnly));
  EXPECT_EQ(csv.readAll().count('\n'), 3);
}

TEST(PanelsLayout, EachDockIsFoundByThePanelItHoldsAndViewPanelsListsThemInThatOrder) {
  skillscope::testing::TempDir dir;
  MainWindow w(options(dir.path()));
  const AnalysisPanels* p = w.panels();
  const std::pair<PanelDock, std::pair<const char*, QWidget*>> docks[] = {
      {PanelDock::kEvents, {"events_dock", p->events()}},
      {PanelDock::kTable1, {"table1_dock", p->table1()}},
      {PanelDock::kBookmarks, {"bookmarks_dock", p->bookmarks()}},
      {PanelDock::kPlots, {"plots_dock", p->plots()}}};
  ASSERT_EQ(p->docks().size(), kPanelDockCount);
  for (const auto& [which, want] : docks) {
    QDockWidget* d = p->dock(which);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->objectName(), want.first);
    // The events panel sits in a scroll area (its filter rows are wider than the column).
    QWidget* held = d->widget();
    if (auto* scroll = qobject_cast<QScrollArea*>(held)) held = scroll->widget();
    EXPECT_EQ(held, want.second);
    EXPECT_EQ(p->docks()[static_cast<int>(which)], d);
  }
}

TEST(PanelsLayout, DocksHiddenInOneRunStayHiddenInTheNext) {
  skillscope::testing::TempDir dir;
  {
    MainWindow w(options(dir.path()));
    w.show();
    auto* events = w.findChild<QDockWidget*>("events_dock");
    ASSERT_TRUE(events);
    EXPECT_TRUE(events->isVisible());
    events->hide();
    w.close();
  }
  MainWindow w(options(dir.path()));
  w.show();
  EXPECT_FALSE(w.findChild<QDockWidget*>("events_dock")->isVisible());
  w.findChild<QDockWidget*>("events_dock")->show();
  w.close();  // leave the layout as the other tests expect it
}

}  // namespace
}  // namespace skillscope::ui
