#include "core/world/vision_fusion.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "core/world/detection_checks.h"

namespace skillscope::world {

VisionFusion::VisionFusion(FusionConfig config,
                           std::function<void(const CameraFrame&, std::string)> warn)
    : cfg_(config), warn_(std::move(warn)), robots_(cfg_), balls_(cfg_) {}

CameraFrame& VisionFusion::staging() {
  if (cycle_.size() <= cycle_size_) cycle_.resize(cycle_size_ + 1);
  return cycle_[cycle_size_];
}

std::optional<FusedStep> VisionFusion::add(const CameraFrame& frame) {
  staging() = frame;
  FusedStep step;
  if (add_staged(step)) return step;
  return std::nullopt;
}

bool VisionFusion::add_staged(FusedStep& out) {
  // The frame sits in the slot after the open cycle; swapping slots never copies it.
  std::size_t slot = cycle_size_;
  const CameraFrame* frame = &cycle_[slot];
  ++counters_.camera_frames;
  const DetectionCheck check = check_detections(
      cycle_[slot], [&](const std::string& message) { warn_(cycle_[slot], message); });
  counters_.bad_detections += check.dropped;
  counters_.duplicate_ids += check.duplicate_ids;
  if (check.frame_dropped) {
    ++counters_.bad_frames;
    return false;
  }
  const double t = frame->t_capture;
  char buf[160];
  const double newest = last_fused_t_.value_or(-1e300);
  if (last_fused_t_ && t < newest - cfg_.time_reset_backwards_s) {
    std::snprintf(buf, sizeof buf, "camera %u: t_capture went back by %.3f s; tracks reset",
                  frame->camera_id, newest - t);
    warn_(*frame, buf);
    ++counters_.resets;
    robots_.clear();
    balls_.clear();
    std::swap(cycle_[0], cycle_[slot]);
    slot = cycle_size_ = 0;
    frame = &cycle_[0];
    last_by_camera_.clear();
    last_fused_t_.reset();
  }
  auto cam = std::find_if(last_by_camera_.begin(), last_by_camera_.end(),
                          [&](const auto& entry) { return entry.first == frame->camera_id; });
  if (cam != last_by_camera_.end() && cam->second.frame_number == frame->frame_number &&
      cam->second.t_capture == t) {
    ++counters_.duplicates;
    std::snprintf(buf, sizeof buf, "camera %u: duplicate frame %u dropped", frame->camera_id,
                  frame->frame_number);
    warn_(*frame, buf);
    return false;
  }
  if ((last_fused_t_ && t < newest) ||
      (cam != last_by_camera_.end() && t < cam->second.t_capture)) {
    ++counters_.late;
    std::snprintf(buf, sizeof buf, "camera %u: frame %u arrived after newer frames; dropped",
                  frame->camera_id, frame->frame_number);
    warn_(*frame, buf);
    return false;
  }
  if (cam == last_by_camera_.end()) {
    last_by_camera_.push_back({frame->camera_id, {frame->frame_number, t}});
  } else {
    cam->second = {frame->frame_number, t};
  }

  bool closed = false;
  if (cycle_size_ > 0) {
    double first = cycle_[0].t_capture;
    bool repeat = false;
    for (std::size_t i = 0; i < cycle_size_; ++i) {
      first = std::min(first, cycle_[i].t_capture);
      repeat = repeat || cycle_[i].camera_id == frame->camera_id;
    }
    if (repeat || t - first > cfg_.cycle_max_span_s) {
      fuse(out);  // empties the cycle
      closed = true;
      std::swap(cycle_[0], cycle_[slot]);
    }
  }
  ++cycle_size_;
  return closed;
}

bool VisionFusion::flush(FusedStep& out) {
  if (cycle_size_ == 0) return false;
  fuse(out);
  return true;
}

void VisionFusion::fuse(FusedStep& step) {
  order_.resize(cycle_size_);
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  // Apply in capture order; camera id, then arrival, break ties so results never depend on
  // network reordering inside a cycle.
  const auto before = [&](std::size_t a, std::size_t b) {
    if (cycle_[a].t_capture != cycle_[b].t_capture)
      return cycle_[a].t_capture < cycle_[b].t_capture;
    return cycle_[a].camera_id < cycle_[b].camera_id;
  };
  for (std::size_t i = 1; i < order_.size(); ++i) {  // stable insertion sort: a few cameras
    for (std::size_t j = i; j > 0 && before(order_[j], order_[j - 1]); --j)
      std::swap(order_[j], order_[j - 1]);
  }
  step.t_capture = cycle_[order_.front()].t_capture;
  const double cycle_start = step.t_capture;
  // After a gap in the vision, tracks that died meanwhile must not catch new detections.
  if (last_fused_t_ && cycle_start - *last_fused_t_ > cfg_.vision_gap_s) {
    robots_.prune(cycle_start);
    balls_.prune(cycle_start);
  }
  step.time = cycle_[0].received;
  for (std::size_t i : order_) {
    const CameraFrame& f = cycle_[i];
    robots_.update(f);
    balls_.update(f);
    step.t_capture = std::max(step.t_capture, f.t_capture);
    step.time = std::max(step.time, f.received);
  }
  robots_.prune(step.t_capture);
  robots_.states(step.t_capture, cycle_start, step.robots);
  step.ball = balls_.step(step.t_capture, cycle_start, step.robots);
  step.ball_track = step.ball ? balls_.chosen() : std::nullopt;
  last_fused_t_ = step.t_capture;
  cycle_size_ = 0;
}

}  // namespace skillscope::world
