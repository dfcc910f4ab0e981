#include "ui/live_control.h"

#include <QFileInfo>

namespace skillscope::ui {

LiveControl::LiveControl(QAction* back_to_live, QObject* parent)
    : QObject(parent), back_(back_to_live) {
  button_ = new QToolButton;
  button_->setObjectName("live_button");
  button_->setDefaultAction(back_);
  button_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  button_->setAutoRaise(false);
  button_->setMinimumWidth(190);
  timer_.setInterval(250);
  connect(&timer_, &QTimer::timeout, this, &LiveControl::ticked);
}

void LiveControl::set_toolbar_action(QAction* a) {
  shown_ = a;
  shown_->setVisible(active());
}

void LiveControl::start(std::shared_ptr<live::LiveFeed> feed) {
  feed_ = std::move(feed);
  if (shown_) shown_->setVisible(true);
  timer_.start();
  set_following(true);
  refresh(0);
}

void LiveControl::clear() {
  feed_.reset();
  timer_.stop();
  set_following(false);
  if (shown_) shown_->setVisible(false);
}

void LiveControl::set_following(bool on) {
  on = on && active();
  if (on == following_) return;
  following_ = on;
  Q_EMIT followingChanged(on);
}

void LiveControl::refresh(double behind_s) {
  if (!feed_) return;
  const auto st = feed_->state();
  QString text, style;
  if (st.ended) {
    text = st.error ? tr("Live run failed") : tr("Live run ended");
    style = "background:#555; color:white;";
  } else if (st.silent_s >= kSilenceWarnS) {
    text = tr("No packets for %1 s").arg(st.silent_s, 0, 'f', 0);
    style = "background:#d08000; color:black; font-weight:bold;";
  } else if (following_) {
    text = tr("\u25cf LIVE");
    style = "background:#c01818; color:white; font-weight:bold;";
  } else {
    text = tr("Return to live (%1 s behind)").arg(std::max(0.0, behind_s), 0, 'f', 1);
    style = "background:#404040; color:#ffb0b0;";
  }
  back_->setText(text);
  button_->setStyleSheet("QToolButton { padding: 2px 8px; border-radius: 3px; " + style + " }");
}

QString silence_text(const live::LiveFeedState& state, double warn_after_s) {
  if (state.ended || state.silent_s < warn_after_s) return {};
  return QObject::tr(
             "no packets for %1 s on %2 (is the sender running, and the interface the "
             "one it sends on?)")
      .arg(state.silent_s, 0, 'f', 1)
      .arg(QString::fromStdString(state.listening));
}

QString LiveControl::status_text() const {
  if (!feed_) return {};
  const auto st = feed_->state();
  QString text = tr("%1: %2").arg(st.ended ? tr("Live run ended") : tr("Live"),
                                  QString::fromStdString(live::format_run_line(st.status)));
  text += st.record_path.empty()
              ? tr(", not recorded")
              : tr(", recorded to %1")
                    .arg(QFileInfo(QString::fromStdString(st.record_path)).fileName());
  if (const QString s = silence_text(st, kSilenceWarnS); !s.isEmpty()) text += "  |  " + s;
  if (st.error)
    text += tr("  |  recording failed, the run ended: %1")
                .arg(QString::fromStdString(st.error->to_string()));
  if (st.stored > 0) text += tr(", stored %1 time(s)").arg(st.stored);
  if (st.store_error)
    text += tr("  |  not stored: %1").arg(QString::fromStdString(st.store_error->to_string()));
  if (st.dropped_frames > 0 || st.overflowed > 0)
    text += tr("  |  fell behind: %1 frame(s), %2 packet(s) dropped")
                .arg(st.dropped_frames)
                .arg(st.overflowed);
  if (st.last_problem)
    text += tr("  |  %1 problem(s), last: %2")
                .arg(st.problems)
                .arg(QString::fromStdString(st.last_problem->to_string()));
  return text;
}

}  // namespace skillscope::ui
