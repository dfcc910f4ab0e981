// CLI11 validators for numeric options: finite numbers only, ranges printed readably.
#pragma once

#include <CLI/CLI.hpp>

namespace skillscope::app {

// A finite number >= 0 ("--from nan" and "--to inf" are usage errors).
CLI::Validator non_negative_finite();
// A finite number in [lo, hi], both bounds printed with %g (never 309 digits).
CLI::Validator finite_range(double lo, double hi);

// Adds a finiteness check to every floating-point option of `app` and its subcommands,
// so that no numeric option, present or future, takes NaN or an infinity. Call after
// every command is added.
void reject_non_finite_numbers(CLI::App& app);

}  // namespace skillscope::app
