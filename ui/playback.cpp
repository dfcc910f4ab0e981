#include "ui/playback.h"

#include <algorithm>

namespace skillscope::ui {

Playback::Playback(QObject* parent) : QObject(parent) {
  timer_.setTimerType(Qt::PreciseTimer);
  timer_.setInterval(16);
  connect(&timer_, &QTimer::timeout, this, &Playback::tick);
}

void Playback::play() {
  if (playing()) return;
  if (t_ >= end_) seek(0);
  wall_.start();
  timer_.start();
  Q_EMIT playingChanged(true);
}

void Playback::pause() {
  if (!playing()) return;
  timer_.stop();
  Q_EMIT playingChanged(false);
}

void Playback::toggle() { playing() ? pause() : play(); }

void Playback::seek(double t) {
  t_ = std::clamp(t, 0.0, std::max(0.0, end_));
  Q_EMIT timeChanged(t_);
}

void Playback::set_rate(double rate) {
  rate_ = std::clamp(rate, kMinRate, kMaxRate);
  Q_EMIT rateChanged(rate_);
}

void Playback::tick() {
  const double dt = static_cast<double>(wall_.nsecsElapsed()) * 1e-9;
  wall_.restart();
  const double next = t_ + dt * rate_;
  if (next >= end_) {
    seek(end_);
    pause();
    Q_EMIT reachedEnd();
    return;
  }
  seek(next);
}

}  // namespace skillscope::ui
