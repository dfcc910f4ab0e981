// Virtual SSL-Vision cameras: four (one per quadrant, division B's setup) or eight (a
// 4 x 2 grid, division A's), each seeing its cell of the field with overlap, at its own
// rate and phase, with Gaussian noise and missed detections. Internal to core/sim:
// the recorder is the translation layer from the simulator's true state to the wire.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/sim/random.h"
#include "core/world/world_frame.h"
#include "ssl_vision_wrapper.pb.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

struct CameraParams {
  // Defaults: config::CameraConfig (proto/skillscope_sim.proto), their single source.
  static const config::CameraConfig& proto_defaults() {
    return config::CameraConfig::default_instance();
  }
  // 4: one camera per quadrant; 8: a grid of 4 along x by 2 along y (the league's
  // division A setup since 2018). Each reaches `overlap` past the lines between cells.
  // Set per run (`sim match --cameras`), not in the config: it is the venue's layout.
  int count = 4;
  double overlap = proto_defaults().overlap();  // m
  // Cameras 4-7 of an eight-camera rig run at the rates of cameras 0-3, half a period
  // after them.
  std::array<double, 4> rates = {proto_defaults().rate_0(), proto_defaults().rate_1(),
                                 proto_defaults().rate_2(), proto_defaults().rate_3()};  // Hz
  std::array<double, 4> phases = {proto_defaults().phase_0(), proto_defaults().phase_1(),
                                  // s, first capture
                                  proto_defaults().phase_2(), proto_defaults().phase_3()};
  double latency = proto_defaults().latency();              // s, capture to t_sent (processing)
  double network_delay = proto_defaults().network_delay();  // s, t_sent to the receiver's timestamp
  double sigma_position = proto_defaults().sigma_position();            // m, per coordinate
  double sigma_orientation = proto_defaults().sigma_orientation_rad();  // rad (1 deg)
  double miss_probability = proto_defaults().miss_probability();        // per object and frame
  double height = proto_defaults().height();  // m, camera above the field (calibration, pixels)
  double focal_length = proto_defaults().focal_length();  // px
};

// One camera's frame: its capture time (s since the run started) and the packet.
struct CameraFrame {
  double t_capture = 0;
  SSL_DetectionFrame frame;
};

class CameraRig {
 public:
  CameraRig(const world::FieldGeometry& field, const CameraParams& p, std::uint64_t seed,
            std::uint64_t episode);

  // Frames captured in (previous call, truth.t_capture], in capture order; positions are
  // extrapolated back from the truth to each capture time. `epoch` is added to every
  // time on the wire (seconds since the Unix epoch of run time 0).
  std::vector<CameraFrame> capture(const world::WorldFrame& truth, double epoch);
  // Field size and camera calibrations (and the ball model) for a geometry packet.
  SSL_GeometryData geometry(double acc_slide, double acc_roll, double k_switch) const;
  const CameraParams& params() const { return p_; }

 private:
  struct Camera {
    std::uint32_t id = 0;
    Eigen::Vector2d min, max, centre;
    double height = 0;  // m above the field: at least CameraParams::height, and high
                        // enough that the cell fits the 780 x 580 px image
    double period = 0, next = 0;
    std::uint32_t frame_number = 0;
    Random rng{0};
  };
  SSL_DetectionFrame build(Camera& c, const world::WorldFrame& truth, double t, double epoch);

  world::FieldGeometry field_;
  CameraParams p_;
  std::vector<Camera> cameras_;
};

}  // namespace skillscope::sim
