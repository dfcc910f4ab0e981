// Writing a time window of a log as a valid sub-log of its own.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/common/result.h"
#include "core/log/byte_source.h"

namespace skillscope::log {

struct CutOptions {
  double from_s = 0;                       // seconds after the log's first record
  std::optional<double> to_s;              // inclusive; open-ended when absent
  std::optional<Compression> compression;  // default: as the input
  // Start the sub-log with the latest geometry packet and referee message from before
  // the window (timestamped at the window's start), so that it stands on its own.
  bool carry_context = true;
};

struct CutReport {
  std::uint64_t records_written = 0;
  std::uint64_t context_records = 0;
  std::optional<Error> input_problem;
};

Result<CutReport> cut_log(const std::string& in, const std::string& out, const CutOptions& opt);

}  // namespace skillscope::log
