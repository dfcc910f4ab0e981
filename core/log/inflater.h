// One gzip inflate backend (ISA-L or zlib) behind a small interface; handles multi-member files.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace skillscope::log {

struct InflateStep {
  std::size_t consumed = 0;  // input bytes used
  std::size_t produced = 0;  // output bytes written
  bool member_end = false;   // a gzip member (with its trailer) ended inside this step
  bool failed = false;
  std::string what;  // reason when failed
};

class Inflater {
 public:
  virtual ~Inflater() = default;
  // Inflates from `in` into `out`; stops at the end of a member so the caller can decide
  // whether another member follows (call reset() then).
  virtual InflateStep step(const std::uint8_t* in, std::size_t in_len, std::uint8_t* out,
                           std::size_t out_cap) = 0;
  virtual void reset() = 0;
};

enum class InflateBackend { kBest, kZlib };

// kBest is ISA-L when the build has it, zlib otherwise.
std::unique_ptr<Inflater> make_inflater(InflateBackend backend = InflateBackend::kBest);
bool isal_available();

}  // namespace skillscope::log
