#include "ui/main_window.h"

#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDockWidget>
#include <QDropEvent>
#include <QFileInfo>
#include <QLayout>
#include <QMessageBox>
#include <QMimeData>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStyle>
#include <QStandardPaths>
#include <QStatusBar>
#include <QVBoxLayout>
#include <cmath>

#include "analyzers/replay/frame_view.h"
#include "analyzers/replay/replay_options.h"
#include "ui/window_layout.h"

namespace skillscope::ui {
namespace {

QString clock_text(double t) {
  // Whole milliseconds first, so that 1199.9999 s reads 20:00.000, not 19:60.000.
  const long long ms = std::llround(std::max(0.0, t) * 1000);
  const long long m = ms / 60000;
  return QString("%1:%2").arg(m).arg(static_cast<double>(ms - 60000 * m) / 1000, 6, 'f', 3,
                                     QChar('0'));
}

}  // namespace

MainWindow::MainWindow(GuiOptions options, QWidget* parent)
    : QMainWindow(parent), options_(std::move(options)) {
  setWindowTitle("skillscope");
  setAcceptDrops(true);
  host_ = new SessionHost(this);
  playback_ = new Playback(this);
  referee_ = new RefereeBar;
  field_ = new FieldView;
  field_->set_overlays(options_.overlays);
  field_->set_config(options_.replay.skills);
  timeline_ = new TimelineView;
  auto* splitter = new QSplitter(Qt::Vertical);
  splitter->addWidget(field_);
  splitter->addWidget(timeline_);
  splitter->setStretchFactor(0, 5);
  splitter->setStretchFactor(1, 1);
  auto* central = new QWidget;
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(referee_);
  layout->addWidget(splitter, 1);
  setCentralWidget(central);

  status_ = new QLabel(tr("No log open"));
  status_->setToolTip(tr("What was read, and any problem met in the log"));
  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(220);
  progress_->setToolTip(tr("Indexing the log and running the analyzers and the SDA"));
  progress_->setVisible(false);
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(progress_);

  const QString bookmarks_dir =
      options_.bookmarks_dir.isEmpty()
          ? QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/bookmarks"
          : options_.bookmarks_dir;
  panels_ = new AnalysisPanels(
      this, host_, playback_, timeline_, [this](double t) { seek(t); }, bookmarks_dir,
      options_.replay.skills.m_exit);
  variant_ = new VariantPanel([this](double t) { seek(t); }, [this] { return playback_->time(); });
  auto* variant_dock = new QDockWidget(tr("Variant"), this);
  variant_dock->setObjectName("variant_dock");
  variant_dock->setWidget(variant_);
  addDockWidget(Qt::BottomDockWidgetArea, variant_dock);
  build_actions();
  live_ = new LiveControl(action("live_return"), this);
  build_menus();
  build_toolbar();
  build_legend();

  connect(playback_, &Playback::timeChanged, this, &MainWindow::on_time);
  connect(timeline_, &TimelineView::seekRequested, this, &MainWindow::seek);
  connect(host_, &SessionHost::progressed, this, &MainWindow::on_progress);
  connect(host_, &SessionHost::finished, this, &MainWindow::on_progress);
  connect(host_, &SessionHost::lanesChanged, this,
          [this] { timeline_->set_lanes(host_->lanes()); });
  connect(variant_, &VariantPanel::changed, this, &MainWindow::on_variant_changed);
  connect(variant_, &VariantPanel::progressed, this, &MainWindow::refresh_status);
  // Live: playing behind the feed takes it up again on reaching its end.
  connect(playback_, &Playback::reachedEnd, this, [this] {
    if (live_->active()) return_to_live();
  });
  connect(live_, &LiveControl::ticked, this, [this] {
    live_->refresh(playback_->end() - playback_->time());
    refresh_status();
  });
  connect(live_, &LiveControl::followingChanged, this, [this](bool on) {
    action("play")->setText(on ? tr("Pause") : tr("Play"));
    action("play")->setIcon(
        style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    live_->refresh(playback_->end() - playback_->time());
  });
  QSettings settings;
  // First run: most of the screen (at least 1280x860 where it fits); then as last left.
  QSize size(1280, 860);
  if (const QScreen* sc = screen()) {
    const QSize avail = sc->availableGeometry().size();
    size = size.expandedTo(avail * 0.92).boundedTo(avail);
  }
  resize(size);
  // The field first; then the layout as last left (a layout of an earlier version is not
  // restored: the default replaced it).
  apply_default_layout(*this);
  ui::restore_layout(*this, kLastLayoutKey);
  // The minimum size taken while the panels were being added one under the other (taller
  // than most screens) gives way to the layout's own, and the window takes its size again.
  if (QLayout* l = QWidget::layout()) l->activate();
  resize(size);
  restoreGeometry(settings.value("window/geometry").toByteArray());
}

void MainWindow::reset_layout() {
  hidden_panels_.clear();
  apply_default_layout(*this);
}

void MainWindow::save_layout() {
  ui::save_layout(*this, kSavedLayoutKey);
  statusBar()->showMessage(tr("Layout saved"), 2000);
}

bool MainWindow::restore_layout() {
  if (!ui::restore_layout(*this, kSavedLayoutKey)) {
    statusBar()->showMessage(tr("No saved layout (View > Save layout keeps one)"), 3000);
    return false;
  }
  hidden_panels_.clear();
  return true;
}

void MainWindow::toggle_panels() {
  if (!hidden_panels_.isEmpty()) {
    for (QDockWidget* d : hidden_panels_) d->show();
    hidden_panels_.clear();
    return;
  }
  for (QDockWidget* d : findChildren<QDockWidget*>()) {
    if (d->isVisible()) {
      hidden_panels_.push_back(d);
      d->hide();
    }
  }
}

MainWindow::~MainWindow() {
  // B's worker shares the session, so either order is safe; stopping it here first means
  // no worker of this window runs on after it, and its panel signals nothing more.
  variant_->blockSignals(true);
  variant_->close();
}

bool MainWindow::open_log(const QString& path) {
  const QFileInfo info(path);
  if (!info.exists()) {
    show_problem(tr("Cannot open log"), tr("%1 does not exist.").arg(path));
    return false;
  }
  if (info.isDir()) {
    show_problem(tr("Cannot open log"), tr("%1 is a folder, not a log file.").arg(path));
    return false;
  }
  playback_->pause();
  // B decides on the open log's frames: it starts over on the new one.
  variant_->close();
  if (auto error = host_->open(path, options_.replay)) {
    show_problem(tr("Cannot open log"), tr("%1 is not a readable SSL log:\n%2").arg(path, *error));
    start_variant();
    return false;
  }
  if (live_->active()) field_->set_placeholder({});
  live_->clear();  // a live run shown until now ends (its recorded log is closed)
  index_.reset();
  pending_seek_.reset();
  setWindowTitle(QString("skillscope - %1").arg(info.fileName()));
  add_recent(info.absoluteFilePath());
  panels_->log_opened(info.absoluteFilePath());
  progress_->setVisible(true);
  progress_->setValue(0);
  // Nothing waits here: the first frame is shown when the host's poll sees it (the
  // indexer starts at once; a database lookup hashes the log beside it).
  start_variant();
  on_progress();
  return true;
}

bool MainWindow::open_live(const LiveRequest& request) {
  live::LiveFeedOptions o;
  o.endpoints = request.endpoints;
  o.interface_name = request.interface_name.toStdString();
  o.live.analysis.config = options_.replay.analyzers;
  o.live.analysis.world = options_.replay.world;
  // The replay session's decider runs the SDA on every frame: the feed's session needs
  // only its world builder and recorder (and its status).
  // A run to store keeps the SDA, so that its decisions are stored as analyze stores them.
  if (!request.store) o.live.analysis.skills.reset();
  o.live.record_path = request.record.toStdString();
  o.store = request.store;
  auto feed = live::LiveFeed::open(std::move(o));
  if (!feed) {
    show_problem(tr("Cannot listen to the feeds"),
                 QString::fromStdString(feed.error().to_string()));
    return false;
  }
  playback_->pause();
  variant_->close();
  const QString name = request.record.isEmpty() ? QString::fromStdString((*feed)->state().listening)
                                                : request.record;
  host_->open_feed(name, *feed, options_.replay);
  field_->set_placeholder(
      tr("Waiting for packets on %1").arg(QString::fromStdString((*feed)->state().listening)));
  live_->start(std::move(feed).value());
  index_.reset();
  pending_seek_.reset();
  setWindowTitle(
      request.record.isEmpty()
          ? tr("skillscope - live")
          : tr("skillscope - live, recording %1").arg(QFileInfo(request.record).fileName()));
  panels_->log_opened(name, false);
  progress_->setVisible(false);
  start_variant();
  on_progress();
  return true;
}

void MainWindow::return_to_live() {
  if (!live_->active()) return;
  playback_->pause();
  live_->set_following(true);
  follow_live();
}

void MainWindow::follow_live() {
  auto* s = host_->session();
  if (!s || s->frame_count() == 0) return;
  following_update_ = true;
  show_index(s->frame_count() - 1);
  following_update_ = false;
}

void MainWindow::toggle_play() {
  if (live_->following()) {
    // Pause: the view stays on this frame; the feed goes on being received and recorded.
    live_->set_following(false);
    return;
  }
  // At the feed's newest frame, playing is following it.
  if (live_->active() && !playback_->playing() && playback_->time() >= playback_->end()) {
    return_to_live();
    return;
  }
  playback_->toggle();
}

bool MainWindow::open_variant(const QString& path) {
  // The project's one config loader: an error names the file, line and field.
  auto v = replay::variant_options_from_config(path.toStdString());
  if (!v) {
    show_problem(tr("Cannot open variant"), QString::fromStdString(v.error().to_string()));
    return false;
  }
  v->name = path.toStdString();
  v->baseline_hash = options_.replay.config_hash;
  v->database = options_.replay.database;
  v->merge_gap_s = options_.replay.analyzers.compare_span_merge_gap;
  v->jobs = options_.replay.decision_jobs;
  v->worker_nice = options_.replay.worker_nice;
  variant_options_ = std::move(*v);
  start_variant();
  if (auto* d = findChild<QDockWidget*>("variant_dock")) {
    d->show();
    d->raise();
  }
  return true;
}

void MainWindow::close_variant() {
  variant_options_.reset();
  variant_->close();
}

void MainWindow::start_variant() {
  if (!variant_options_ || !host_->session()) return;
  variant_->open(host_->shared_session(), *variant_options_);
}

void MainWindow::on_variant_changed() {
  if (auto r = variant_->result()) {
    timeline_->set_variant_lanes({r->a, r->b, r->divergence});
  } else {
    timeline_->set_variant_lanes({});
  }
  refresh_view();
  refresh_status();
}

void MainWindow::seek(double t) {
  // A time the indexer has not reached yet (--at while opening): go there once it has.
  auto* s = host_->session();
  if (s && !host_->progress().frames_done && t > playback_->end()) {
    pending_seek_ = t;
    return;
  }
  pending_seek_.reset();
  playback_->seek(t);
}

void MainWindow::show_index(std::size_t i) {
  auto* s = host_->session();
  if (!s || i >= s->frame_count()) return;
  if (!following_update_) live_->set_following(false);
  index_ = i;
  showing_ = true;
  playback_->seek(s->t_rel(i));
  showing_ = false;
  refresh_view();
}

void MainWindow::step_frame(int delta) {
  auto* s = host_->session();
  if (!s || s->frame_count() == 0) return;
  playback_->pause();
  const long long cur = index_ ? static_cast<long long>(*index_) : 0;
  const long long n = static_cast<long long>(s->frame_count());
  show_index(static_cast<std::size_t>(std::clamp(cur + delta, 0LL, n - 1)));
}

void MainWindow::on_time(double t) {
  if (showing_) return;
  live_->set_following(false);  // the user went to another time
  auto* s = host_->session();
  if (!s) return;
  const auto i = s->index_at(t);
  if (!i) return;
  index_ = *i;
  refresh_view();
}

void MainWindow::refresh_view() {
  auto* s = host_->session();
  if (!s || !index_) return;
  replay::FrameView view;
  if (!replay::frame_view(*s, *index_, view)) return;
  if (const auto* run = variant_->run()) view.variant_decision = run->decision(view.frame.index);
  referee_->set_state(view.frame.referee, view.t);
  shown_frame_ = view.frame.index;
  refresh_clock();
  timeline_->set_cursor(playback_->time());
  field_->set_view(std::move(view));
}

void MainWindow::refresh_clock() {
  clock_->setText(QString("%1 / %2   frame %3   %4x")
                      .arg(clock_text(playback_->time()), clock_text(playback_->end()))
                      .arg(shown_frame_)
                      .arg(playback_->rate() < 1
                               ? QString("1/%1").arg(std::lround(1 / playback_->rate()))
                               : QString::number(playback_->rate())));
}

void MainWindow::on_progress() {
  auto* s = host_->session();
  if (!s) return;
  const auto& p = host_->progress();
  if (s->frame_count() > 0) playback_->set_end(s->t_rel(s->frame_count() - 1));
  refresh_clock();  // the end grows while indexing
  if (live_->following())
    follow_live();
  else if (!index_ && s->frame_count() > 0)
    show_index(0);
  if (live_->active()) {
    live_->refresh(playback_->end() - playback_->time());
    progress_->setVisible(false);
    refresh_status();
    if (p.all_done()) refresh_view();
    return;
  }
  if (pending_seek_ && (p.frames_done || playback_->end() >= *pending_seek_)) seek(*pending_seek_);
  progress_->setValue(
      static_cast<int>(1000 * (p.frames_done ? (p.all_done() ? 1.0 : 0.95) : p.fraction * 0.95)));
  progress_->setVisible(!p.all_done());
  refresh_status();
  if (p.all_done()) refresh_view();
}

void MainWindow::refresh_status() {
  auto* s = host_->session();
  if (!s) return;
  const auto& p = host_->progress();
  if (live_->active()) {
    QString text = live_->status_text();
    text += tr(", %1 decisions").arg(s->decision_count());
    if (const QString v = variant_->status(); !v.isEmpty()) text += ", " + v;
    status_->setText(text);
    return;
  }
  QString text = p.frames == 0 && !p.frames_done
                     ? tr("Opening %1").arg(QFileInfo(QString::fromStdString(s->path())).fileName())
                     : tr("%1 frames").arg(p.frames);
  if (!p.frames_done)
    text += tr(", reading %1%").arg(static_cast<int>(p.fraction * 100));
  else if (!p.all_done())
    text += tr(", analysing (%1 decisions)").arg(s->decision_count());
  else
    text += tr(", %1 decisions").arg(s->decision_count());
  if (p.looking_up)
    text += tr(", looking for its events in the database (hashing the log, %1%)")
                .arg(static_cast<int>(p.lookup_fraction * 100));
  text += tr(", events from %1").arg(QString::fromStdString(s->events_source()));
  if (const QString v = variant_->status(); !v.isEmpty()) text += ", " + v;
  if (const auto* run = variant_->run(); run && !run->problems().empty())
    text += tr("  |  variant: %1").arg(QString::fromStdString(run->problems().back().to_string()));
  const auto problems = s->problems();
  if (!s->complete() && !problems.empty()) {
    text += tr("  |  log damaged, shown up to its fault: %1")
                .arg(QString::fromStdString(problems.back().to_string()));
  } else if (!problems.empty()) {
    text += tr("  |  %1 problem(s), last: %2")
                .arg(problems.size())
                .arg(QString::fromStdString(problems.back().to_string()));
  }
  status_->setText(text);
}

void MainWindow::show_problem(const QString& title, const QString& text) {
  status_->setText(title + ": " + text);
  if (options_.dialogs) QMessageBox::warning(this, title, text);
}

void MainWindow::set_event_kind(replay::EventKind kind) {
  event_kind_->setCurrentIndex(event_kind_->findData(static_cast<int>(kind)));
}

void MainWindow::jump_event(bool forward) {
  const auto lanes = host_->lanes();
  if (!lanes) return;
  const auto kind = static_cast<replay::EventKind>(event_kind_->currentData().toInt());
  if (auto t = replay::next_event(*lanes, kind, playback_->time(), forward)) {
    seek(*t);
  } else {
    statusBar()->showMessage(
        tr("No %1 %2").arg(forward ? tr("later") : tr("earlier"), replay::event_kind_name(kind)),
        2000);
  }
}

void MainWindow::set_overlay(Overlay o, bool on) {
  OverlaySet set = field_->overlays();
  set.set(o, on);
  field_->set_overlays(set);
  QSettings().setValue("view/overlays", QString::fromStdString(set.to_string()));
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile()) open_log(urls.front().toLocalFile());
}

void MainWindow::closeEvent(QCloseEvent* e) {
  QSettings().setValue("window/geometry", saveGeometry());
  ui::save_layout(*this, kLastLayoutKey);
  QMainWindow::closeEvent(e);
}

void MainWindow::add_recent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recent").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > 10) recent.removeLast();
  settings.setValue("recent", recent);
  rebuild_recent();
}

}  // namespace skillscope::ui
