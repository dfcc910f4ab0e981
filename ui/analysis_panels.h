// The analysis panels of the replay window as dock widgets (events, Table 1, bookmarks),
// the playlist that plays filtered events as clips, and their wiring to the one clock.
#pragma once

#include <QDockWidget>
#include <QElapsedTimer>
#include <QMainWindow>
#include <QPushButton>
#include <array>
#include <functional>
#include <memory>
#include <optional>

#include "analyzers/replay/playlist.h"
#include "ui/bookmarks_panel.h"
#include "ui/clip_video.h"
#include "ui/events_panel.h"
#include "ui/overlays.h"
#include "ui/playback.h"
#include "ui/plots_panel.h"
#include "ui/session_host.h"
#include "ui/table1_panel.h"
#include "ui/timeline_view.h"

namespace skillscope::ui {

// The panels' docks, by what they hold.
enum class PanelDock { kEvents, kTable1, kBookmarks, kPlots };
inline constexpr int kPanelDockCount = 4;

class AnalysisPanels : public QObject {
  Q_OBJECT

 public:
  using SeekFn = std::function<void(double)>;
  AnalysisPanels(QMainWindow* window, SessionHost* host, Playback* playback, TimelineView* timeline,
                 SeekFn seek, const QString& bookmarks_dir, double m_exit);
  // `bookmarks` false (a live run, whose log is still being written): no bookmarks.
  void log_opened(const QString& path, bool bookmarks = true);
  // Rebuilds the rows and the table from the session's latest events (rate-limited while
  // the workers run unless `force`).
  void refresh(bool force = false);

  void play_list(const std::vector<std::pair<double, double>>& spans, double lead_in,
                 double lead_out);
  void stop_list();
  bool playing_list() const { return playlist_ && playlist_->current().has_value(); }
  const replay::PlaylistCursor* playlist() const { return playlist_ ? &*playlist_ : nullptr; }
  // The next / previous clip while a list plays, else the next / previous filtered row.
  void step_result(bool forward);
  void step_bookmark(bool forward);
  void add_bookmark_dialog();
  // The range selected on the timeline (Shift+drag), else the range it shows.
  std::pair<double, double> timeline_range() const;
  // The clips to export: the range selected on the timeline, else the last list played,
  // else the range the timeline shows.
  std::vector<replay::Clip> export_clips() const;
  void export_clips_dialog();
  // The same clips as a PNG sequence of the field with the overlays shown, or as an MP4
  // through ffmpeg: the dialogs ask where, then start the export job (export_job()), which
  // renders and encodes beside the GUI thread and reports on the status line. False when
  // the job cannot start (the status line says why).
  void export_frames_dialog(OverlaySet overlays);
  void export_video_dialog(OverlaySet overlays);
  bool export_frames(const QString& dir, OverlaySet overlays, FrameSequence seq = {});
  bool export_video(const QString& out, OverlaySet overlays, FrameSequence seq = {});
  ClipExportJob* export_job() const { return export_job_; }
  // Table 1 over the range selected on the timeline, else the range it shows.
  void table_for_timeline_view();

  EventsPanel* events() const { return events_; }
  Table1Panel* table1() const { return table1_; }
  BookmarksPanel* bookmarks() const { return bookmarks_; }
  PlotsPanel* plots() const { return plots_; }
  // Resamples the plots over the timeline's visible range.
  void refresh_plots();
  QDockWidget* dock(PanelDock d) const { return docks_[static_cast<std::size_t>(d)]; }
  // Every dock, in PanelDock's order (View > Panels lists them so).
  QList<QDockWidget*> docks() const { return {docks_.begin(), docks_.end()}; }

 private:
  void on_time(double t);
  void seek_from_panel(double t);
  void add_dock(PanelDock d, const QString& title, const QString& name, QWidget* w,
                Qt::DockWidgetArea area);
  QMainWindow* window_;
  SessionHost* host_;
  Playback* playback_;
  TimelineView* timeline_;
  SeekFn seek_;
  EventsPanel* events_ = nullptr;
  Table1Panel* table1_ = nullptr;
  BookmarksPanel* bookmarks_ = nullptr;
  PlotsPanel* plots_ = nullptr;
  std::pair<double, double> plotted_range_{-1, -1};
  std::array<QDockWidget*, kPanelDockCount> docks_{};
  ClipExportJob* export_job_ = nullptr;
  QPushButton* cancel_export_ = nullptr;
  std::optional<replay::PlaylistCursor> playlist_;
  std::vector<replay::Clip> last_clips_;
  std::shared_ptr<const analyzers::LogAnalysis> shown_;
  QElapsedTimer since_refresh_;
  bool jumping_ = false;
};

}  // namespace skillscope::ui
