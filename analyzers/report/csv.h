// CSV cells (RFC 4180): quoted when they hold a comma, a quote or a newline.
#pragma once

#include <string>

namespace skillscope::analyzers::report {

inline std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace skillscope::analyzers::report
