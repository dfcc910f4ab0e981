// A fast content hash of a file's bytes (XXH3-64, hex), naming a log whatever its path.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/common/result.h"

namespace skillscope::analyzers::store {

Result<std::string> content_hash(const std::string& path);

// The same, calling `go_on` with the bytes hashed so far after every megabyte (from the
// calling thread); when it returns false the hash stops with an error saying so.
Result<std::string> content_hash(const std::string& path,
                                 const std::function<bool(std::uint64_t bytes)>& go_on);

}  // namespace skillscope::analyzers::store
