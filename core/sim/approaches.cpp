#include "core/sim/approaches.h"

#include <array>
#include <memory>
#include <string>

#include "core/sim/kick_policy.h"

namespace skillscope::sim {
namespace {
struct Entry {
  Approach approach;
  std::string_view name;
};
constexpr std::array<Entry, 5> kEntries = {{{Approach::kAlignNonDribbling, "and"},
                                            {Approach::kDribblingRotate, "dr"},
                                            {Approach::kDribblingMove, "dm"},
                                            {Approach::kSda, "sda"},
                                            {Approach::kKick, "kick"}}};
}  // namespace

std::string_view approach_name(Approach a) {
  for (const Entry& e : kEntries) {
    if (e.approach == a) return e.name;
  }
  return "unknown";
}

std::optional<Approach> approach_from_name(std::string_view name) {
  for (const Entry& e : kEntries) {
    if (e.name == name) return e.approach;
  }
  return std::nullopt;
}

Result<PolicyFactory> policy_for(Approach a) {
  if (a == Approach::kKick) {
    return PolicyFactory([](const ExperimentParams& p) -> std::unique_ptr<Actor> {
      return std::make_unique<KickPolicy>(p.sim);
    });
  }
  return Error{"--approach", std::nullopt,
               "approach '" + std::string(approach_name(a)) +
                   "' is not available until the skills engine is merged; use 'kick'"};
}

}  // namespace skillscope::sim
