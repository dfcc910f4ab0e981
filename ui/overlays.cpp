#include "ui/overlays.h"

namespace skillscope::ui {

const std::vector<OverlayInfo>& overlay_infos() {
  static const std::vector<OverlayInfo> kInfos = {
      {Overlay::kSkill, "skill", "SDA skill",
       "The skill Algorithm 1 picks for each carrier, and its branch"},
      {Overlay::kThreat, "threat", "Threat P",
       "d_rho and d_T of eq. (2) and the M_exit circle; red under threat"},
      {Overlay::kAlignment, "alignment", "Alignment A",
       "The cone of eq. (1): heading within acos(a) of pt"},
      {Overlay::kTarget, "target", "Target and E(pt)",
       "The target pt, the pass line and E(pt) with its factors"},
      {Overlay::kRotate, "rotate", "D_R circle", "D_R's circle round the ball and phi of eq. (5)"},
      {Overlay::kPath, "path", "Skill path", "D_M's ERRT path and waypoints, D_R's arc"},
      {Overlay::kCommand, "command", "Command", "The skill's target pose and kick vector"},
      {Overlay::kPasses, "passes", "Recent passes",
       "Passes of the last seconds, coloured by outcome"},
      {Overlay::kTrail, "trail", "Ball trail", "The ball's last second, fading"},
      {Overlay::kVariant, "variant", "Variant B ghost",
       "With a variant open: config B's skill, target, pass line and path, dashed"},
  };
  return kInfos;
}

OverlaySet OverlaySet::all() {
  OverlaySet s;
  for (const auto& i : overlay_infos()) s.set(i.overlay, true);
  return s;
}

std::optional<OverlaySet> OverlaySet::parse(std::string_view text, std::string* bad) {
  if (text == "all") return all();
  if (text == "none" || text.empty()) return none();
  OverlaySet s;
  while (!text.empty()) {
    const auto comma = text.find(',');
    const std::string_view key = text.substr(0, comma);
    bool found = false;
    for (const auto& i : overlay_infos()) {
      if (key == i.key) {
        s.set(i.overlay, true);
        found = true;
      }
    }
    if (!found) {
      if (bad) *bad = std::string(key);
      return std::nullopt;
    }
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  return s;
}

void OverlaySet::set(Overlay o, bool on) {
  const std::uint32_t bit = 1u << static_cast<int>(o);
  bits_ = on ? (bits_ | bit) : (bits_ & ~bit);
}

std::string OverlaySet::to_string() const {
  std::string out;
  for (const auto& i : overlay_infos()) {
    if (!has(i.overlay)) continue;
    if (!out.empty()) out += ",";
    out += i.key;
  }
  return out.empty() ? "none" : out;
}

}  // namespace skillscope::ui
