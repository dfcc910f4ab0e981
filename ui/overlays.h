// The field view's overlays: which exist, their names on the command line and in the
// legend, and a set of them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skillscope::ui {

enum class Overlay : std::uint8_t {
  kSkill,      // the SDA's skill and Algorithm 1 branch over the carrier
  kThreat,     // P: d_rho and d_T segments, the M_exit circle (eq. (2))
  kAlignment,  // the cone of eq. (1)
  kTarget,     // pt, the pass line and E(pt) with its three factors
  kRotate,     // D_R's circle and phi of eq. (5)
  kPath,       // the skill's path: D_M's ERRT waypoints, D_R's arc
  kCommand,    // target pose and kick vector
  kPasses,     // recent passes, coloured by outcome
  kTrail,      // the ball's fading trail
  kVariant,    // the variant view's ghost: config B's target, pass line and path
};
inline constexpr int kOverlayCount = 10;

struct OverlayInfo {
  Overlay overlay;
  const char* key;    // for --overlays
  const char* label;  // for menus and the legend
  const char* description;
};
const std::vector<OverlayInfo>& overlay_infos();

class OverlaySet {
 public:
  static OverlaySet all();
  static OverlaySet none() { return OverlaySet{}; }
  // "all", "none" or a comma-separated list of keys; nullopt names an unknown key in `bad`.
  static std::optional<OverlaySet> parse(std::string_view text, std::string* bad = nullptr);
  bool has(Overlay o) const { return (bits_ >> static_cast<int>(o)) & 1u; }
  void set(Overlay o, bool on);
  std::string to_string() const;
  bool operator==(const OverlaySet&) const = default;

 private:
  std::uint32_t bits_ = 0;
};

}  // namespace skillscope::ui
