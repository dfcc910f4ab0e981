#include "ui/analysis_panels.h"

#include <QColorDialog>
#include <QDialog>
#include <QApplication>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QStatusBar>

#include "analyzers/replay/clip_export.h"
#include "analyzers/replay/event_rows.h"
#include "ui/clip_frames.h"
#include "ui/clip_video.h"

namespace skillscope::ui {
namespace {
// While the workers publish events, rebuild the rows at most this often.
constexpr qint64 kRefreshMs = 2000;
}  // namespace

AnalysisPanels::AnalysisPanels(QMainWindow* window, SessionHost* host, Playback* playback,
                               TimelineView* timeline, SeekFn seek, const QString& bookmarks_dir,
                               double m_exit)
    : QObject(window),
      window_(window),
      host_(host),
      playback_(playback),
      timeline_(timeline),
      seek_(std::move(seek)) {
  events_ = new EventsPanel;
  table1_ = new Table1Panel;
  bookmarks_ = new BookmarksPanel(bookmarks_dir);
  plots_ = new PlotsPanel(m_exit);
  add_dock(PanelDock::kEvents, tr("Events"), "events_dock", events_, Qt::BottomDockWidgetArea);
  add_dock(PanelDock::kTable1, tr("Table 1"), "table1_dock", table1_, Qt::RightDockWidgetArea);
  add_dock(PanelDock::kBookmarks, tr("Bookmarks"), "bookmarks_dock", bookmarks_,
           Qt::RightDockWidgetArea);
  add_dock(PanelDock::kPlots, tr("Plots"), "plots_dock", plots_, Qt::BottomDockWidgetArea);
  window->tabifyDockWidget(dock(PanelDock::kEvents), dock(PanelDock::kPlots));
  dock(PanelDock::kEvents)->raise();
  connect(plots_, &PlotsPanel::seekRequested, this, &AnalysisPanels::seek_from_panel);

  connect(events_, &EventsPanel::seekRequested, this, &AnalysisPanels::seek_from_panel);
  connect(table1_, &Table1Panel::seekRequested, this, &AnalysisPanels::seek_from_panel);
  connect(bookmarks_, &BookmarksPanel::seekRequested, this, &AnalysisPanels::seek_from_panel);
  connect(events_, &EventsPanel::playlistRequested, this, &AnalysisPanels::play_list);
  connect(table1_, &Table1Panel::playlistRequested, this, &AnalysisPanels::play_list);
  connect(bookmarks_, &BookmarksPanel::addRequested, this, &AnalysisPanels::add_bookmark_dialog);
  connect(playback_, &Playback::timeChanged, this, &AnalysisPanels::on_time);
  connect(host_, &SessionHost::lanesChanged, this, [this] { refresh(); });
  connect(host_, &SessionHost::finished, this, [this] { refresh(true); });

  // Clip exports run beside the window: progress on the status line, a button to cancel.
  export_job_ = new ClipExportJob(this);
  cancel_export_ = new QPushButton(tr("Cancel export"));
  cancel_export_->setObjectName("cancel_export");
  cancel_export_->setToolTip(tr("Stop the clip export that is running"));
  cancel_export_->setVisible(false);
  window_->statusBar()->addPermanentWidget(cancel_export_);
  connect(cancel_export_, &QPushButton::clicked, export_job_, &ClipExportJob::cancel);
  connect(export_job_, &ClipExportJob::progressed, this, [this] {
    window_->statusBar()->showMessage(tr("Exporting clips: %1").arg(export_job_->progress_text()));
  });
  connect(export_job_, &ClipExportJob::finished, this, [this](bool ok, const QString& message) {
    cancel_export_->setVisible(false);
    window_->statusBar()->showMessage(ok ? message : tr("Clips not exported: %1").arg(message),
                                      8000);
  });
}

void AnalysisPanels::add_dock(PanelDock which, const QString& title, const QString& name,
                              QWidget* w, Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, window_);
  d->setObjectName(name);
  if (which == PanelDock::kEvents) {
    // Its filter rows are wider than the panels' column beside the field: in a narrow
    // column they scroll sideways rather than push the field aside.
    auto* scroll = new QScrollArea;
    scroll->setObjectName("events_scroll");
    scroll->setWidget(w);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    d->setWidget(scroll);
  } else {
    d->setWidget(w);
  }
  window_->addDockWidget(area, d);
  docks_[static_cast<std::size_t>(which)] = d;
}

void AnalysisPanels::log_opened(const QString& path, bool bookmarks) {
  stop_list();
  shown_.reset();
  if (!bookmarks)
    bookmarks_->open_log({});  // none: a sidecar is named by the finished log's content
  else if (!bookmarks_->open_log(path))
    window_->statusBar()->showMessage(tr("Bookmarks: %1").arg(bookmarks_->error()), 5000);
  refresh(true);
}

void AnalysisPanels::refresh(bool force) {
  auto* s = host_->session();
  const auto lanes = host_->lanes();
  if (!s || !lanes) return;
  auto analysis = s->analysis();
  if (!force &&
      (analysis == shown_ || (since_refresh_.isValid() && since_refresh_.elapsed() < kRefreshMs)))
    return;
  const auto origin = s->origin();
  if (!origin) return;
  since_refresh_.start();
  shown_ = analysis;
  events_->set_rows(replay::build_event_rows(analysis->result, analysis->threats, *lanes, *origin));
  refresh_plots();
  table1_->set_input(std::shared_ptr<const analyzers::AnalysisResult>(analysis, &analysis->result),
                     lanes, *origin, analysis->log.yellow_team, analysis->log.blue_team);
}

void AnalysisPanels::play_list(const std::vector<std::pair<double, double>>& spans, double lead_in,
                               double lead_out) {
  playlist_.emplace(replay::make_clips(spans, lead_in, lead_out, playback_->end()));
  last_clips_ = playlist_->clips();
  const auto start = playlist_->start();
  if (!start) {
    playlist_.reset();
    return;
  }
  jumping_ = true;
  seek_(*start);
  jumping_ = false;
  playback_->play();
  window_->statusBar()->showMessage(
      tr("Playing %1 clips (Esc stops)").arg(playlist_->clips().size()), 3000);
}

void AnalysisPanels::stop_list() {
  if (!playlist_) return;
  playlist_.reset();
  playback_->pause();
}

void AnalysisPanels::refresh_plots() {
  auto* s = host_->session();
  const auto lanes = host_->lanes();
  if (!s || !lanes) return;
  const auto range = timeline_->visible_range();
  plotted_range_ = range;
  // About one sample per pixel column of the plots.
  const auto samples = static_cast<std::size_t>(std::max(200, plots_->width()));
  plots_->set_series(replay::sample_series(*s, *lanes, range.first, range.second, samples));
  plots_->set_cursor(playback_->time());
}

void AnalysisPanels::on_time(double t) {
  plots_->set_cursor(t);
  if (timeline_->visible_range() != plotted_range_) refresh_plots();
  if (!playlist_ || jumping_) return;
  const auto step = playlist_->advance(t);
  if (step.finished) {
    stop_list();
    return;
  }
  if (step.seek) {
    jumping_ = true;
    seek_(*step.seek);
    jumping_ = false;
  }
}

void AnalysisPanels::seek_from_panel(double t) {
  stop_list();
  seek_(t);
}

void AnalysisPanels::step_result(bool forward) {
  if (playing_list()) {
    if (auto t = forward ? playlist_->next() : playlist_->previous()) {
      jumping_ = true;
      seek_(*t);
      jumping_ = false;
    }
    return;
  }
  events_->step_result(playback_->time(), forward);
}

void AnalysisPanels::step_bookmark(bool forward) {
  if (auto t = bookmarks_->step(playback_->time(), forward)) seek_from_panel(*t);
}

void AnalysisPanels::add_bookmark_dialog() {
  const double t = playback_->time();
  QDialog dialog(window_);
  dialog.setWindowTitle(tr("Bookmark at %1 s").arg(t, 0, 'f', 2));
  auto* note = new QLineEdit;
  auto* tags = new QLineEdit;
  tags->setPlaceholderText(tr("comma separated"));
  QColor colour("#ffb000");
  auto* pick = new QPushButton(tr("Colour..."));
  QObject::connect(pick, &QPushButton::clicked, &dialog, [&] {
    const QColor c = QColorDialog::getColor(colour, &dialog);
    if (c.isValid()) colour = c;
  });
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  auto* form = new QFormLayout(&dialog);
  form->addRow(tr("Note"), note);
  form->addRow(tr("Tags"), tags);
  form->addRow(tr("Colour"), pick);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  if (!bookmarks_->add(t, note->text(), colour.name(), tags->text().split(','))) {
    window_->statusBar()->showMessage(tr("Bookmark not saved: %1").arg(bookmarks_->error()), 5000);
  }
}

std::pair<double, double> AnalysisPanels::timeline_range() const {
  if (const auto sel = timeline_->selection()) return *sel;
  const auto [a, b] = timeline_->visible_range();
  const double end = host_->lanes() ? host_->lanes()->end_s : playback_->end();
  return {a, b > a ? b : end};
}

std::vector<replay::Clip> AnalysisPanels::export_clips() const {
  if (!timeline_->selection() && !last_clips_.empty()) return last_clips_;
  const auto [a, b] = timeline_range();
  return {replay::Clip{a, b, a}};
}

void AnalysisPanels::export_clips_dialog() {
  auto* s = host_->session();
  if (!s) return;
  const auto clips = export_clips();
  const QString out =
      QFileDialog::getSaveFileName(window_, tr("Export %n clip(s) as SSL logs", "", clips.size()),
                                   "clip.log.gz", tr("SSL logs (*.log.gz *.log)"));
  if (out.isEmpty()) return;
  auto r = replay::export_clips(s->path(), clips, out.toStdString());
  window_->statusBar()->showMessage(
      r ? tr("Wrote %n clip(s)", "", clips.size())
        : tr("Clips not written: %1").arg(QString::fromStdString(r.error().to_string())),
      5000);
}

void AnalysisPanels::export_frames_dialog(OverlaySet overlays) {
  if (!host_->session()) return;
  const QString dir = QFileDialog::getExistingDirectory(window_, tr("Folder for the PNG frames"));
  if (dir.isEmpty()) return;
  export_frames(dir, overlays);
}

void AnalysisPanels::export_video_dialog(OverlaySet overlays) {
  if (!host_->session()) return;
  const QString out = QFileDialog::getSaveFileName(window_, tr("Save the clips as MP4"),
                                                   "clips.mp4", tr("MP4 video (*.mp4)"));
  if (out.isEmpty()) return;
  export_video(out, overlays);
}

bool AnalysisPanels::export_frames(const QString& dir, OverlaySet overlays, FrameSequence seq) {
  seq.overlays = overlays;
  QString error;
  if (!host_->session() ||
      !export_job_->start_frames(host_->shared_session(), export_clips(), seq, dir, &error)) {
    window_->statusBar()->showMessage(tr("Frames not written: %1").arg(error), 8000);
    return false;
  }
  cancel_export_->setVisible(true);
  return true;
}

bool AnalysisPanels::export_video(const QString& out, OverlaySet overlays, FrameSequence seq) {
  seq.overlays = overlays;
  QString error;
  if (!host_->session() ||
      !export_job_->start_video(host_->shared_session(), export_clips(), seq, out, &error)) {
    window_->statusBar()->showMessage(tr("Video not written: %1").arg(error), 8000);
    return false;
  }
  cancel_export_->setVisible(true);
  return true;
}

void AnalysisPanels::table_for_timeline_view() {
  const auto [a, b] = timeline_range();
  table1_->set_range(Table1Panel::RangeChoice::kBetween, a, b);
}

}  // namespace skillscope::ui
