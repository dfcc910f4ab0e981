// A fast content hash of a file's bytes (XXH3-64, hex), naming a log whatever its path.
#pragma once

#include <string>

#include "core/common/result.h"

namespace skillscope::analyzers::store {

Result<std::string> content_hash(const std::string& path);

}  // namespace skillscope::analyzers::store
