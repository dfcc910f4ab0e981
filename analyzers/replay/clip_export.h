// Clips of a log written as SSL logs of their own, by the `cut` engine (log::cut_log) with
// its context (the latest geometry and referee message before each clip).
#pragma once

#include <string>
#include <vector>

#include "analyzers/replay/playlist.h"
#include "core/common/result.h"
#include "core/log/log_cut.h"

namespace skillscope::replay {

// `out` itself for one clip; otherwise `out` with _01, _02 ... before its extensions
// ("clips.log.gz" -> "clips_01.log.gz").
std::vector<std::string> clip_paths(const std::string& out, std::size_t clips);

// Writes every clip; stops at the first that fails, naming it.
Result<std::vector<log::CutReport>> export_clips(const std::string& log,
                                                 const std::vector<Clip>& clips,
                                                 const std::string& out);

}  // namespace skillscope::replay
