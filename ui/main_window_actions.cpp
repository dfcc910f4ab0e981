// The replay window's actions, menus, toolbar, legend and dialogs.
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QSettings>
#include <QStyle>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

#include "analyzers/replay/frame_view.h"
#include "ui/clip_video.h"
#include "ui/main_window.h"
#include "ui/palette.h"
#include "ui/screenshot.h"

namespace skillscope::ui {
namespace {

QIcon swatch(const QColor& c) {
  QPixmap pm(14, 14);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  p.setBrush(c);
  p.setPen(QPen(QColor(20, 20, 20), 1));
  p.drawRoundedRect(QRectF(1, 1, 12, 12), 3, 3);
  return QIcon(pm);
}

QColor overlay_color(Overlay o) {
  switch (o) {
    case Overlay::kSkill: return QColor(230, 230, 230);
    case Overlay::kThreat: return category_color(replay::Category::kThreat);
    case Overlay::kAlignment: return QColor(90, 220, 120);
    case Overlay::kTarget: return QColor(255, 235, 120);
    case Overlay::kRotate: return skill_color(skills::Skill::kDribbleRotate);
    case Overlay::kPath: return skill_color(skills::Skill::kDribbleMove);
    case Overlay::kCommand: return QColor(230, 230, 255);
    case Overlay::kPasses: return category_color(replay::Category::kPassCompleted);
    case Overlay::kTrail: return QColor(255, 140, 30);
    case Overlay::kVariant: return variant_ghost_color();
  }
  return Qt::gray;
}

}  // namespace

QAction* MainWindow::add_action(const QString& name, const QString& text, const QKeySequence& key,
                                const QString& tip) {
  auto* a = new QAction(text, this);
  a->setObjectName(name);
  if (!key.isEmpty()) a->setShortcut(key);
  a->setToolTip(
      key.isEmpty() ? tip : QString("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
  a->setStatusTip(tip);
  addAction(a);  // shortcuts work whatever has the focus in the window
  actions_.insert(name, a);
  return a;
}

void MainWindow::build_actions() {
  connect(add_action("open", tr("&Open log..."), QKeySequence::Open,
                     tr("Open an SSL log, plain or gzip")),
          &QAction::triggered, this, &MainWindow::open_dialog);
  connect(add_action("screenshot", tr("Save &screenshot..."), QKeySequence(tr("Ctrl+S")),
                     tr("Save the field with its overlays as PNG or SVG")),
          &QAction::triggered, this, &MainWindow::save_screenshot);
  connect(
      add_action("variant_open", tr("Open &variant config..."), QKeySequence(tr("Ctrl+Shift+O")),
                 tr("Compare a second config (B) with this one: lanes, ghost and divergences")),
      &QAction::triggered, this, &MainWindow::open_variant_dialog);
  connect(add_action("variant_close", tr("Close variant"), QKeySequence(),
                     tr("Close the variant view")),
          &QAction::triggered, this, &MainWindow::close_variant);
  connect(add_action("divergence_next", tr("Next divergence"), QKeySequence(tr("Ctrl+D")),
                     tr("The next span where configs A and B chose differently")),
          &QAction::triggered, this, [this] {
            if (!variant_->step(playback_->time(), true))
              statusBar()->showMessage(tr("No later divergence"), 2000);
          });
  connect(add_action("divergence_prev", tr("Previous divergence"), QKeySequence(tr("Ctrl+Shift+D")),
                     tr("The previous span where configs A and B chose differently")),
          &QAction::triggered, this, [this] {
            if (!variant_->step(playback_->time(), false))
              statusBar()->showMessage(tr("No earlier divergence"), 2000);
          });
  connect(add_action("quit", tr("&Quit"), QKeySequence::Quit, tr("Quit skillscope")),
          &QAction::triggered, this, &QWidget::close);
  connect(add_action("play", tr("Play / pause"), QKeySequence(Qt::Key_Space), tr("Play or pause")),
          &QAction::triggered, this, &MainWindow::toggle_play);
  connect(add_action("frame_next", tr("Next frame"), QKeySequence(Qt::Key_Right),
                     tr("One frame forward")),
          &QAction::triggered, this, [this] { step_frame(+1); });
  connect(add_action("frame_prev", tr("Previous frame"), QKeySequence(Qt::Key_Left),
                     tr("One frame back")),
          &QAction::triggered, this, [this] { step_frame(-1); });
  connect(add_action("step_fwd", tr("+0.5 s"), QKeySequence(Qt::SHIFT | Qt::Key_Right),
                     tr("Half a second forward")),
          &QAction::triggered, this, [this] { playback_->step(0.5); });
  connect(add_action("step_back", tr("-0.5 s"), QKeySequence(Qt::SHIFT | Qt::Key_Left),
                     tr("Half a second back")),
          &QAction::triggered, this, [this] { playback_->step(-0.5); });
  connect(add_action("jump_fwd", tr("+5 s"), QKeySequence(Qt::CTRL | Qt::Key_Right),
                     tr("Five seconds forward")),
          &QAction::triggered, this, [this] { playback_->step(5); });
  connect(add_action("jump_back", tr("-5 s"), QKeySequence(Qt::CTRL | Qt::Key_Left),
                     tr("Five seconds back")),
          &QAction::triggered, this, [this] { playback_->step(-5); });
  connect(add_action("start", tr("Go to start"), QKeySequence(Qt::Key_Home), tr("The first frame")),
          &QAction::triggered, this, [this] { show_index(0); });
  connect(
      add_action("end", tr("Go to end"), QKeySequence(Qt::Key_End), tr("The last frame indexed")),
      &QAction::triggered, this, [this] {
        if (live_->active()) return return_to_live();
        if (auto* s = host_->session(); s && s->frame_count() > 0) show_index(s->frame_count() - 1);
      });
  connect(add_action("live_return", tr("Return to live"), QKeySequence(Qt::Key_L),
                     tr("Live: show the newest frame and follow the feed again")),
          &QAction::triggered, this, &MainWindow::return_to_live);
  connect(add_action("live_end", tr("End live run"), QKeySequence(),
                     tr("Live: stop listening and close the recorded log; what was received "
                        "stays to replay")),
          &QAction::triggered, this, [this] {
            if (auto* f = live_->feed()) f->end();
          });
  connect(add_action("layout_reset", tr("Reset layout"), QKeySequence(),
                     tr("The default layout: the field first, the panels tabbed on its right")),
          &QAction::triggered, this, &MainWindow::reset_layout);
  connect(add_action("layout_save", tr("Save layout"), QKeySequence(),
                     tr("Keep where the panels are, to restore it later")),
          &QAction::triggered, this, &MainWindow::save_layout);
  connect(add_action("layout_restore", tr("Restore saved layout"), QKeySequence(),
                     tr("The layout Save layout kept")),
          &QAction::triggered, this, [this] { restore_layout(); });
  connect(add_action("panels_toggle", tr("Hide / show panels"), QKeySequence(Qt::Key_F9),
                     tr("Hide every panel so that the field and timeline fill the window, or "
                        "show them again")),
          &QAction::triggered, this, &MainWindow::toggle_panels);
  connect(add_action("faster", tr("Faster"), QKeySequence(Qt::Key_BracketRight),
                     tr("Double the speed (up to 16x)")),
          &QAction::triggered, playback_, &Playback::faster);
  connect(add_action("slower", tr("Slower"), QKeySequence(Qt::Key_BracketLeft),
                     tr("Halve the speed (down to 1/16x)")),
          &QAction::triggered, playback_, &Playback::slower);
  connect(
      add_action("normal_speed", tr("Normal speed"), QKeySequence(Qt::Key_Equal), tr("Play at 1x")),
      &QAction::triggered, this, [this] { playback_->set_rate(1); });
  connect(add_action("event_next", tr("Next event"), QKeySequence(Qt::Key_N),
                     tr("The next event of the chosen kind")),
          &QAction::triggered, this, [this] { jump_event(true); });
  connect(add_action("event_prev", tr("Previous event"), QKeySequence(Qt::SHIFT | Qt::Key_N),
                     tr("The previous event of the chosen kind")),
          &QAction::triggered, this, [this] { jump_event(false); });
  connect(add_action("goto", tr("Go to time..."), QKeySequence(tr("Ctrl+G")),
                     tr("Jump to a time in seconds")),
          &QAction::triggered, this, &MainWindow::go_to_time);
  connect(add_action("home_view", tr("Fit field"), QKeySequence(Qt::Key_H),
                     tr("Zoom and pan back to the whole field")),
          &QAction::triggered, field_, &FieldView::home);
  connect(add_action("shortcuts", tr("Keyboard shortcuts"), QKeySequence(Qt::Key_F1),
                     tr("List every shortcut")),
          &QAction::triggered, this, &MainWindow::show_shortcuts);
  const std::pair<const char*, QStyle::StandardPixmap> icons[] = {
      {"play", QStyle::SP_MediaPlay},
      {"frame_next", QStyle::SP_MediaSkipForward},
      {"frame_prev", QStyle::SP_MediaSkipBackward},
      {"step_fwd", QStyle::SP_MediaSeekForward},
      {"step_back", QStyle::SP_MediaSeekBackward},
      {"open", QStyle::SP_DialogOpenButton},
      {"event_next", QStyle::SP_ArrowRight},
      {"event_prev", QStyle::SP_ArrowLeft}};
  for (const auto& [name, pixmap] : icons) action(name)->setIcon(style()->standardIcon(pixmap));
  int key = Qt::Key_1;
  for (const auto& info : overlay_infos()) {
    // 1 ... 9, then 0 for the tenth.
    const int shortcut = key > Qt::Key_9 ? Qt::Key_0 : key;
    ++key;
    auto* a = add_action(QString("overlay_%1").arg(info.key), tr(info.label),
                         QKeySequence(shortcut), tr(info.description));
    a->setCheckable(true);
    a->setChecked(field_->overlays().has(info.overlay));
    a->setIcon(swatch(overlay_color(info.overlay)));
    const Overlay o = info.overlay;
    connect(a, &QAction::toggled, this, [this, o](bool on) { set_overlay(o, on); });
  }
}

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(action("open"));
  recent_menu_ = file->addMenu(tr("Open &recent"));
  rebuild_recent();
  file->addAction(action("variant_open"));
  file->addAction(action("variant_close"));
  file->addAction(action("screenshot"));
  file->addAction(action("live_end"));
  file->addSeparator();
  file->addAction(action("quit"));
  QMenu* play = menuBar()->addMenu(tr("&Playback"));
  for (const char* n :
       {"play", "frame_next", "frame_prev", "step_fwd", "step_back", "jump_fwd", "jump_back",
        "start", "end", "faster", "slower", "normal_speed", "event_next", "event_prev", "goto",
        "divergence_next", "divergence_prev", "live_return"}) {
    play->addAction(action(n));
  }
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(action("home_view"));
  view->addAction(action("screenshot"));
  QMenu* overlays = view->addMenu(tr("&Overlays"));
  for (const auto& info : overlay_infos())
    overlays->addAction(action(QString("overlay_%1").arg(info.key)));
  build_panel_actions(view);
  view->addSeparator();
  for (const char* n : {"panels_toggle", "layout_save", "layout_restore", "layout_reset"})
    view->addAction(action(n));
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(action("shortcuts"));
}

void MainWindow::build_panel_actions(QMenu* view) {
  connect(add_action("result_next", tr("Next result"), QKeySequence(tr("Ctrl+N")),
                     tr("The next row of the events panel, or the next clip while a list plays")),
          &QAction::triggered, this, [this] { panels_->step_result(true); });
  connect(add_action(
              "result_prev", tr("Previous result"), QKeySequence(tr("Ctrl+Shift+N")),
              tr("The previous row of the events panel, or the previous clip while a list plays")),
          &QAction::triggered, this, [this] { panels_->step_result(false); });
  connect(add_action("list_stop", tr("Stop list"), QKeySequence(Qt::Key_Escape),
                     tr("Stop playing the list")),
          &QAction::triggered, this, [this] { panels_->stop_list(); });
  connect(add_action("bookmark_add", tr("Add bookmark..."), QKeySequence(tr("Ctrl+B")),
                     tr("Bookmark the current time with a note, a colour and tags")),
          &QAction::triggered, this, [this] { panels_->add_bookmark_dialog(); });
  connect(add_action("bookmark_next", tr("Next bookmark"), QKeySequence(Qt::Key_B),
                     tr("The next bookmark")),
          &QAction::triggered, this, [this] { panels_->step_bookmark(true); });
  connect(add_action("bookmark_prev", tr("Previous bookmark"), QKeySequence(Qt::SHIFT | Qt::Key_B),
                     tr("The previous bookmark")),
          &QAction::triggered, this, [this] { panels_->step_bookmark(false); });
  connect(add_action("table_view_range", tr("Table 1 of the timeline's range"),
                     QKeySequence(tr("Ctrl+T")),
                     tr("Recompute Table 1 for the range selected on the timeline (Shift+drag), "
                        "else the range it shows")),
          &QAction::triggered, this, [this] { panels_->table_for_timeline_view(); });
  connect(add_action("export_clips", tr("Export clips as logs..."), QKeySequence(tr("Ctrl+E")),
                     tr("Write the range selected on the timeline, else the last list played, "
                        "else the timeline's range, as SSL logs with their context")),
          &QAction::triggered, this, [this] { panels_->export_clips_dialog(); });
  connect(add_action(
              "export_frames", tr("Export clips as PNG frames..."), QKeySequence(),
              tr("Render the same clips as a PNG sequence of the field with the overlays shown")),
          &QAction::triggered, this, [this] { panels_->export_frames_dialog(field_->overlays()); });
  {
    const bool ffmpeg = !find_ffmpeg().isEmpty();
    QAction* video = add_action(
        "export_video", tr("Export clips as MP4..."), QKeySequence(),
        ffmpeg ? tr("Encode the same clips, field and overlays, as one MP4 video with ffmpeg")
               : tr("Needs ffmpeg on the PATH (not found when the window opened)"));
    video->setEnabled(ffmpeg);
    connect(video, &QAction::triggered, this,
            [this] { panels_->export_video_dialog(field_->overlays()); });
  }
  QMenu* panels = view->addMenu(tr("&Panels"));
  for (QDockWidget* d : panels_->docks()) panels->addAction(d->toggleViewAction());
  panels->addSeparator();
  for (const char* n :
       {"result_next", "result_prev", "list_stop", "bookmark_add", "bookmark_next", "bookmark_prev",
        "table_view_range", "export_clips", "export_frames", "export_video"}) {
    panels->addAction(action(n));
  }
}

void MainWindow::build_toolbar() {
  QToolBar* bar = addToolBar(tr("Playback"));
  bar->setObjectName("playback_toolbar");
  bar->setMovable(false);
  bar->setToolButtonStyle(
      Qt::ToolButtonIconOnly);  // the time steps have no icon and show their text
  for (const char* n :
       {"jump_back", "step_back", "frame_prev", "play", "frame_next", "step_fwd", "jump_fwd"}) {
    bar->addAction(action(n));
  }
  bar->addSeparator();
  live_->button()->setFocusPolicy(Qt::NoFocus);
  live_->set_toolbar_action(bar->addWidget(live_->button()));
  speed_ = new QComboBox;
  speed_->setFocusPolicy(Qt::NoFocus);
  speed_->setToolTip(tr("Playback speed ([ slower, ] faster, = normal)"));
  for (int k = -4; k <= 4; ++k) {
    const double r = std::ldexp(1.0, k);
    speed_->addItem(k < 0 ? QString("1/%1x").arg(1 << -k) : QString("%1x").arg(1 << k), r);
  }
  speed_->setCurrentIndex(4);
  bar->addWidget(speed_);
  connect(speed_, &QComboBox::activated, this,
          [this](int i) { playback_->set_rate(speed_->itemData(i).toDouble()); });
  connect(playback_, &Playback::rateChanged, this, [this](double r) {
    speed_->setCurrentIndex(speed_->findData(r));
    refresh_view();
  });
  connect(playback_, &Playback::playingChanged, this, [this](bool on) {
    if (live_->following()) return;  // following the feed shows Pause
    action("play")->setText(on ? tr("Pause") : tr("Play"));
    action("play")->setIcon(
        style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  });
  action("play")->setText(tr("Play"));
  bar->addSeparator();
  bar->addAction(action("event_prev"));
  event_kind_ = new QComboBox;
  event_kind_->setFocusPolicy(Qt::NoFocus);
  event_kind_->setToolTip(
      tr("The kind of event that Next event (N) and Previous event (Shift+N) jump to"));
  for (auto k : {replay::EventKind::kKick, replay::EventKind::kPassCompleted,
                 replay::EventKind::kPassIntercepted, replay::EventKind::kPassFailed,
                 replay::EventKind::kGoal, replay::EventKind::kRefereeCommand,
                 replay::EventKind::kSkillChange}) {
    event_kind_->addItem(replay::event_kind_name(k), static_cast<int>(k));
  }
  bar->addWidget(event_kind_);
  bar->addAction(action("event_next"));
  bar->addSeparator();
  clock_ = new QLabel;
  clock_->setToolTip(
      tr("Time since the log's first record, the log's length, the frame and the speed"));
  clock_->setMinimumWidth(300);
  bar->addWidget(clock_);
}

void MainWindow::build_legend() {
  auto* dock = new QDockWidget(tr("Overlays and legend"), this);
  dock->setObjectName("legend_dock");
  auto* box = new QWidget;
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(6, 6, 6, 6);
  for (const auto& info : overlay_infos()) {
    auto* b = new QToolButton;
    b->setDefaultAction(action(QString("overlay_%1").arg(info.key)));
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    b->setAutoRaise(true);
    b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    layout->addWidget(b);
  }
  auto* title = new QLabel(tr("<b>Colours</b>"));
  layout->addSpacing(8);
  layout->addWidget(title);
  const std::pair<replay::Category, const char*> entries[] = {
      {replay::Category::kSkillKick, "K: kick"},
      {replay::Category::kSkillAlign, "A-not-D: align, no dribbler"},
      {replay::Category::kSkillRotate, "D_R: dribbling rotate"},
      {replay::Category::kSkillMove, "D_M: dribbling move (ERRT)"},
      {replay::Category::kThreat, "possession threat P"},
      {replay::Category::kPassCompleted, "pass completed"},
      {replay::Category::kPassIntercepted, "pass intercepted"},
      {replay::Category::kPassOut, "ball out"},
      {replay::Category::kGoal, "goal"},
      {replay::Category::kBallUnseen, "ball not seen"},
      {replay::Category::kCameraGap, "camera gap"},
      {replay::Category::kDivergence, "variant view: A and B differ"},
  };
  for (const auto& [cat, text] : entries) {
    auto* l = new QLabel;
    l->setText(QString("<span style='color:%1'>&#9632;</span> %2")
                   .arg(category_color(cat).name(), tr(text)));
    layout->addWidget(l);
  }
  auto* ghost = new QLabel(tr("<span style='color:%1'>- - &#9675;</span> variant B's target, "
                              "pass line and path (dashed)")
                               .arg(variant_ghost_color().name()));
  layout->addWidget(ghost);
  layout->addStretch(1);
  dock->setWidget(box);
  addDockWidget(Qt::RightDockWidgetArea, dock);
}

void MainWindow::open_dialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open SSL log"), QString(), tr("SSL logs (*.log *.log.gz *.gz);;All files (*)"));
  if (!path.isEmpty()) open_log(path);
}

void MainWindow::open_variant_dialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open variant config (B)"), QString(),
                                                    tr("Config files (*.pbtxt);;All files (*)"));
  if (!path.isEmpty()) open_variant(path);
}

void MainWindow::rebuild_recent() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value("recent").toStringList();
  for (const QString& path : recent) {
    recent_menu_->addAction(path, this, [this, path] { open_log(path); });
  }
  recent_menu_->setEnabled(!recent.isEmpty());
}

void MainWindow::go_to_time() {
  bool ok = false;
  const double t =
      QInputDialog::getDouble(this, tr("Go to time"), tr("Seconds since the log's first record:"),
                              playback_->time(), 0, std::max(0.0, playback_->end()), 3, &ok);
  if (ok) seek(t);
}

void MainWindow::save_screenshot() {
  const auto* view = field_->view();
  if (!view) return;
  const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), "field.png",
                                                    tr("PNG image (*.png);;SVG drawing (*.svg)"));
  if (path.isEmpty()) return;
  QString error;
  if (!save_frame(path, *view, options_.replay.skills, field_->overlays(), field_->size(),
                  &error)) {
    show_problem(tr("Screenshot not saved"), error);
  } else {
    statusBar()->showMessage(tr("Saved %1").arg(path), 3000);
  }
}

void MainWindow::show_shortcuts() {
  QString text = "<table>";
  for (QAction* a : actions_) {
    if (a->shortcut().isEmpty()) continue;
    text += QString("<tr><td><b>%1</b></td><td>&nbsp;&nbsp;%2</td></tr>")
                .arg(a->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped(),
                     a->statusTip().toHtmlEscaped());
  }
  text +=
      "</table><p>Timeline: click or drag to seek, Shift+drag to select a range (Shift+click "
      "clears it), wheel to zoom, Shift+wheel to pan.<br>"
      "Field: wheel to zoom, drag to pan, double click to fit.</p>";
  QMessageBox::information(this, tr("Keyboard shortcuts"), text);
}

}  // namespace skillscope::ui
