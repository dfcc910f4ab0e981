// A sample log analysed as `analyze` does, stored in a database and read back as the GUI
// reads it with --db, with its lanes: what the analysis panels' tests compare against.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "analyzers/replay/lanes.h"
#include "analyzers/replay/range_stats.h"
#include "analyzers/store/database.h"
#include "analyzers/store/run_reader.h"
#include "tests/support/temp_dir.h"

namespace skillscope::testing {

struct StoredSample {
  skillscope::testing::TempDir dir;
  std::string db_path;
  std::int64_t run_id = 0;
  analyzers::store::StoredRun run;
  replay::Lanes lanes;
  Timestamp origin;
  std::string yellow, blue;
  replay::RangeStatsInput input() const {
    return replay::RangeStatsInput{&run.result, &lanes, origin, yellow, blue};
  }
};

// Analysed once per test executable (the sample log, default config).
const StoredSample& stored_sample();

}  // namespace skillscope::testing
