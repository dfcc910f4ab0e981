// The replay window: referee strip, field, timeline and legend over one clock (Playback).
// Menus, the toolbar and every shortcut are built in main_window_actions.cpp.
#pragma once

#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QMap>
#include <QProgressBar>
#include <functional>
#include <optional>

#include "analyzers/log_analysis.h"
#include "analyzers/replay/lanes.h"
#include "analyzers/replay/replay_session.h"
#include "ui/analysis_panels.h"
#include "core/net/endpoint.h"
#include "ui/field_view.h"
#include "ui/live_control.h"
#include "ui/overlays.h"
#include "ui/playback.h"
#include "ui/referee_bar.h"
#include "ui/session_host.h"
#include "ui/timeline_view.h"
#include "ui/variant_panel.h"

namespace skillscope::ui {

struct GuiOptions {
  replay::ReplayOptions replay;
  OverlaySet overlays = OverlaySet::all();
  // False (tests, --screenshot): problems go to the status line only, never a dialog.
  bool dialogs = true;
  // Where bookmark sidecars are kept; empty: the application data folder's "bookmarks".
  QString bookmarks_dir;
};

// What --live listens to: the vision, referee and tracker feeds, where, and the log the
// packets are recorded to as they arrive (empty: none).
struct LiveRequest {
  std::vector<net::Endpoint> endpoints;
  QString interface_name;
  QString record;
  // Stores the run at each half-time and at the end (--db); empty: not stored.
  std::function<Status(const analyzers::LogAnalysis&)> store;
};

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(GuiOptions options, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a log; false (with a dialog when allowed) when it cannot be opened.
  bool open_log(const QString& path);
  // Listens to the feeds and shows the game as it arrives, following it; false (with a
  // dialog when allowed) when they cannot be listened to (an address in use, no such
  // interface) or the record file cannot be created.
  bool open_live(const LiveRequest& request);
  LiveControl* live() const { return live_; }
  // Shows the newest frame and follows the feed from now on (a no-op unless live).
  void return_to_live();
  // The window's layout: the default (the field first), or the one View > Save layout kept.
  void reset_layout();
  void save_layout();
  bool restore_layout();
  // Shows the frame at t seconds since the log's first record.
  void seek(double t);
  // Shows frame i (frame steps land exactly on frames).
  void show_index(std::size_t i);
  std::optional<std::size_t> current_index() const { return index_; }
  // Moves to the next or previous event of the kind chosen in the toolbar.
  void jump_event(bool forward);
  void set_event_kind(replay::EventKind kind);
  void step_frame(int delta);
  // Opens config B for the variant view over the open log (and every log opened after);
  // false, with the loader's message, when it cannot be read.
  bool open_variant(const QString& path);
  void close_variant();
  VariantPanel* variant_panel() const { return variant_; }

  FieldView* field_view() const { return field_; }
  TimelineView* timeline() const { return timeline_; }
  Playback* playback() const { return playback_; }
  SessionHost* host() const { return host_; }
  AnalysisPanels* panels() const { return panels_; }
  QString status_text() const { return status_->text(); }
  // The action of that objectName (tests press them).
  QAction* action(const QString& name) const { return actions_.value(name, nullptr); }

 protected:
  void dragEnterEvent(QDragEnterEvent*) override;
  void dropEvent(QDropEvent*) override;
  void closeEvent(QCloseEvent*) override;

 private:
  void build_actions();
  void build_menus();
  void build_toolbar();
  void build_legend();
  void build_panel_actions(QMenu* view);
  QAction* add_action(const QString& name, const QString& text, const QKeySequence& key,
                      const QString& tip);
  void on_time(double t);
  void on_progress();
  void refresh_view();
  void refresh_clock();
  void refresh_status();
  void show_problem(const QString& title, const QString& text);
  void go_to_time();
  void save_screenshot();
  void show_shortcuts();
  void open_dialog();
  void add_recent(const QString& path);
  void rebuild_recent();
  void set_overlay(Overlay o, bool on);
  void start_variant();
  void open_variant_dialog();
  void on_variant_changed();
  void follow_live();
  void toggle_play();
  void toggle_panels();

  GuiOptions options_;
  SessionHost* host_ = nullptr;
  AnalysisPanels* panels_ = nullptr;
  VariantPanel* variant_ = nullptr;
  std::optional<replay::VariantOptions> variant_options_;  // B, while a variant is open
  Playback* playback_ = nullptr;
  RefereeBar* referee_ = nullptr;
  FieldView* field_ = nullptr;
  TimelineView* timeline_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* clock_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QComboBox* speed_ = nullptr;
  QComboBox* event_kind_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QMap<QString, QAction*> actions_;
  std::optional<std::size_t> index_;
  std::uint64_t shown_frame_ = 0;  // the frame index the clock names
  std::optional<double> pending_seek_;
  bool showing_ = false;  // guards seek -> timeChanged -> seek
  LiveControl* live_ = nullptr;
  bool following_update_ = false;      // show_index is following the feed, not the user's
  QList<QDockWidget*> hidden_panels_;  // by View > Hide panels, to show again
};

}  // namespace skillscope::ui
