// The synthetic match logs the benchmarks read, generated once and kept between runs.
#pragma once

#include <filesystem>
#include <iostream>
#include <string>

#include "core/log/log_index.h"
#include "core/log/log_writer.h"
#include "tests/support/synthetic_match.h"

namespace skillscope::bench {

// `dir`/synthetic-<minutes>min.log.gz, written when missing; empty on failure.
inline std::string synthetic_log(const std::string& dir, double minutes) {
  std::filesystem::create_directories(dir);
  const std::string path =
      dir + "/synthetic-" + std::to_string(static_cast<int>(minutes)) + "min.log.gz";
  if (std::filesystem::exists(path)) return path;
  std::cout << "generating " << path << " ...\n";
  auto w = log::LogWriter::create(path, log::Compression::kGzip);
  testing::SyntheticMatchOptions o;
  o.duration_s = minutes * 60;
  if (!w || !testing::write_synthetic_match(*w, o) || !w->close()) return {};
  return path;
}

// An uncompressed, indexed copy of `gz` beside it (written when missing).
inline std::string plain_copy(const std::string& gz) {
  const std::string path = gz.substr(0, gz.size() - 3);
  if (!std::filesystem::exists(path) && !log::write_indexed_copy(gz, path)) return {};
  return path;
}

}  // namespace skillscope::bench
