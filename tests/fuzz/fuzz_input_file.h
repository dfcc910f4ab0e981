// Fuzz inputs as files: the engine reads logs, configs and databases by path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace skillscope::fuzz {

// A path in the temporary folder that is private to this process (created on first use,
// removed at exit) and holds `data` after the call; `name` tells inputs of one run apart.
std::string write_input(std::string_view name, const std::uint8_t* data, std::size_t size);
std::string write_input(std::string_view name, std::string_view bytes);

// gzip of `data` as one member (zlib, level 1).
std::string gzip(std::string_view data);

}  // namespace skillscope::fuzz
