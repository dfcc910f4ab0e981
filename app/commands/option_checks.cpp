#include "app/commands/option_checks.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace skillscope::app {
namespace {

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Empty when `input` is a finite number in [lo, hi], else the reason.
std::string check_number(const std::string& input, double lo, double hi,
                         const std::string& range_text) {
  double v = 0;
  if (!CLI::detail::lexical_cast(input, v)) return "\"" + input + "\" is not a number";
  if (!std::isfinite(v)) return "\"" + input + "\" is not a finite number";
  if (v < lo || v > hi) return input + " is not " + range_text;
  return {};
}

}  // namespace

CLI::Validator non_negative_finite() {
  return CLI::Validator(
      [](std::string& input) { return check_number(input, 0.0, HUGE_VAL, "a number >= 0"); },
      "NUMBER >= 0", "NONNEGATIVE_FINITE");
}

CLI::Validator finite_range(double lo, double hi) {
  const std::string text = "in [" + g(lo) + ", " + g(hi) + "]";
  return CLI::Validator(
      [lo, hi, text](std::string& input) { return check_number(input, lo, hi, text); },
      "NUMBER " + text, "FINITE_RANGE");
}

void reject_non_finite_numbers(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& input) { return check_number(input, -HUGE_VAL, HUGE_VAL, "finite"); }, "",
      "FINITE");
  for (CLI::Option* opt : app.get_options()) {
    if (opt->get_type_name() == "FLOAT") opt->check(finite);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    reject_non_finite_numbers(*sub);
}

}  // namespace skillscope::app
