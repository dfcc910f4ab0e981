// The splitmix64 finaliser: the one mixer that turns (seed, stream identifiers) into the
// seed of a generator, for the skills' draws (RRT) and the simulator's noise alike.
#pragma once

#include <cstdint>

namespace skillscope {

// One splitmix64 step: x + golden gamma, then the two xor-shift-multiply rounds.
std::uint64_t splitmix64(std::uint64_t x);

}  // namespace skillscope
