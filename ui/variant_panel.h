// The variant view's panel: a second configuration (B) against the session's (A). It owns
// the engine's VariantRun, polls it ten times a second (the GUI thread never waits on its
// worker), and lists the divergent spans with each side's skill, E, A and P; clicking a
// row seeks to the span. The window draws the lanes and the ghost from it.
#pragma once

#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QWidget>
#include <functional>
#include <memory>

#include "analyzers/replay/variant_run.h"

namespace skillscope::ui {

class VariantPanel : public QWidget {
  Q_OBJECT

 public:
  using SeekFn = std::function<void(double)>;
  using CursorFn = std::function<double()>;
  enum Column { kStart, kEnd, kCarrier, kSkillA, kSkillB, kEA, kEB, kAA, kAB, kPA, kPB, kColumns };

  VariantPanel(SeekFn seek, CursorFn cursor, QWidget* parent = nullptr);
  ~VariantPanel() override;
  // Starts B over `session` (which the run then shares); replaces a variant that was open.
  void open(std::shared_ptr<const replay::ReplaySession> session, replay::VariantOptions options);
  void close();
  replay::VariantRun* run() const { return run_.get(); }
  std::shared_ptr<const replay::VariantResult> result() const { return shown_; }
  // "B: ..." for the status line; empty when no variant is open.
  QString status() const;
  // Seeks to the next / previous divergence after / before t; false when there is none.
  bool step(double t, bool forward);
  QTableWidget* table() const { return table_; }
  // Polls the run now (tests; the timer does it ten times a second).
  void poll();

 Q_SIGNALS:
  void changed();  // a new result: lanes and table
  void progressed();

 private:
  void fill_table();
  SeekFn seek_;
  std::unique_ptr<replay::VariantRun> run_;
  std::shared_ptr<const replay::VariantResult> shown_;
  replay::VariantProgress progress_;
  QLabel* header_ = nullptr;
  QTableWidget* table_ = nullptr;
  QPushButton* prev_ = nullptr;
  QPushButton* next_ = nullptr;
  CursorFn cursor_;
  QTimer timer_;
};

}  // namespace skillscope::ui
