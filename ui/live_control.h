// The window's live mode: the feed it shows, whether the view follows it (LIVE) or the
// user paused or went back (the feed goes on being received and recorded meanwhile), and
// the toolbar control that says which and returns to live.
#pragma once

#include <QAction>
#include <QObject>
#include <QString>
#include <QTimer>
#include <QToolButton>
#include <memory>

#include "analyzers/live/live_feed.h"

namespace skillscope::ui {

class LiveControl : public QObject {
  Q_OBJECT

 public:
  // No packet for this long: the window says so.
  static constexpr double kSilenceWarnS = 2.0;

  // `back_to_live`: the window's "return to live" action, which the control's button shows.
  LiveControl(QAction* back_to_live, QObject* parent = nullptr);
  // The window now shows this feed, following it.
  void start(std::shared_ptr<live::LiveFeed> feed);
  // The window shows a log again (the feed is released: its run ends).
  void clear();
  bool active() const { return feed_ != nullptr; }
  live::LiveFeed* feed() const { return feed_.get(); }
  bool following() const { return active() && following_; }
  void set_following(bool on);
  // The toolbar's control (hidden unless live), and the toolbar's action that shows it.
  QToolButton* button() const { return button_; }
  void set_toolbar_action(QAction* a);
  // Redraws the control: live, paused `behind_s` behind the feed, silent, or ended.
  void refresh(double behind_s);
  // The status line's live part: what the feed has received, recording, silence, problems.
  QString status_text() const;

 Q_SIGNALS:
  void followingChanged(bool following);
  // Four times a second while live, packets or not (the silence shows without frames).
  void ticked();

 private:
  std::shared_ptr<live::LiveFeed> feed_;
  bool following_ = false;
  QAction* back_ = nullptr;
  QToolButton* button_ = nullptr;
  QAction* shown_ = nullptr;
  QTimer timer_;
};

// "no packets for 3.2 s on vision 224.5.23.2:10006, ... (is the sender running, and the
// interface the one it sends on?)"; empty while packets come.
QString silence_text(const live::LiveFeedState& state, double warn_after_s);

}  // namespace skillscope::ui
