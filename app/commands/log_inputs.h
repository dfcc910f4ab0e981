// The logs a command is given: files, and the *.log, *.log.gz and *.gz files of folders.
#pragma once

#include <string>
#include <vector>

namespace skillscope::app {

// Files named and the logs in named folders, sorted and unique; names that exist as
// neither go to `missing`.
std::vector<std::string> expand_log_inputs(const std::vector<std::string>& inputs,
                                           std::vector<std::string>& missing);

}  // namespace skillscope::app
