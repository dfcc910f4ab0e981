#include "analyzers/threat_tracker.h"

#include "core/skills/alignment.h"
#include "core/skills/sda.h"
#include "core/skills/target.h"

namespace skillscope::analyzers {

void ThreatTracker::update(const world::WorldFrame& f) {
  const auto carriers = carriers_.update(f);
  for (auto team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    auto& open = open_[static_cast<int>(team)];
    // The team's carrier: the robot the SDA runs for (skills/ball_carrier.h).
    const auto& c = carriers[static_cast<std::size_t>(team)];
    const world::RobotState* carrier = c ? c->robot : nullptr;
    std::optional<skills::PossessionThreat> p;
    if (carrier) p = skills::possession_threat(f, *carrier, f.ball->pos, cfg_);
    const bool threat = p && p->threat;
    const RobotId who = carrier ? RobotId{team, carrier->id} : RobotId{};
    if (open && (!threat || !(open->ep.carrier == who))) {
      done_.push_back(open->ep);
      open.reset();
    }
    if (threat) {
      if (!open) open = Open{ThreatEpisode{who, f.time, f.time, p->d_t.value_or(0)}};
      open->ep.end = f.time;
      open->ep.min_d_t = std::min(open->ep.min_d_t, p->d_t.value_or(open->ep.min_d_t));
    }
    if (record_ && carrier) {
      if (auto t = skills::PlannerTargets().target(f, *carrier, cfg_)) {
        if (auto d = skills::decide(f, *carrier, *t, cfg_)) {
          rows_.push_back({f.time, who, skills::skill_name(d->skill), d->evaluation.e,
                           d->alignment.aligned, d->threat.threat, d->threat.d_rho,
                           d->threat.d_t.value_or(-1), t->point});
        }
      }
    }
  }
}

void ThreatTracker::finish() {
  for (auto& open : open_) {
    if (open) done_.push_back(open->ep);
    open.reset();
  }
}

}  // namespace skillscope::analyzers
