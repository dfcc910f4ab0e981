// The one clock every view follows: play advances it by wall-clock time times the rate
// (1/16x to 16x); seeks and steps set it. Emits timeChanged on every change.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace skillscope::ui {

class Playback : public QObject {
  Q_OBJECT

 public:
  explicit Playback(QObject* parent = nullptr);
  double time() const { return t_; }
  bool playing() const { return timer_.isActive(); }
  double rate() const { return rate_; }
  void set_end(double end) { end_ = end; }
  double end() const { return end_; }
  static constexpr double kMinRate = 1.0 / 16, kMaxRate = 16;

 public Q_SLOTS:
  void play();
  void pause();
  void toggle();
  void seek(double t);
  void step(double seconds) { seek(t_ + seconds); }
  void set_rate(double rate);
  void faster() { set_rate(rate_ * 2); }
  void slower() { set_rate(rate_ / 2); }

 Q_SIGNALS:
  void timeChanged(double t);
  void playingChanged(bool playing);
  void rateChanged(double rate);
  // Playing reached the end (and paused there): where a live window takes up the feed again.
  void reachedEnd();

 private:
  void tick();
  QTimer timer_;
  QElapsedTimer wall_;
  double t_ = 0, end_ = 0, rate_ = 1;
};

}  // namespace skillscope::ui
