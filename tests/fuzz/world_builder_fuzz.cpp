// Fuzz target: the world stream (fusion, referee, tracker frames) fed any log; the first
// input byte picks fused or tracked mode and a time window.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/world/world_stream.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t mode = data[0];
  const std::string path = skillscope::fuzz::write_input("world.log", data + 1, size - 1);
  skillscope::world::WorldOptions o;
  o.source = (mode & 1) ? skillscope::world::WorldSource::kTracked
                        : skillscope::world::WorldSource::kFused;
  if (mode & 2) o.from_s = 0.5;
  if (mode & 4) o.to_s = 2.0;
  std::uint64_t problems = 0;
  o.on_problem = [&problems](const skillscope::Error&) { ++problems; };
  auto stream = skillscope::world::WorldStream::open(path, o);
  if (!stream) return 0;
  std::uint64_t last_index = 0;
  bool first = true;
  stream->for_each([&](const skillscope::world::WorldFrame& f) {
    if (!first && f.index <= last_index) std::abort();  // frames come in order
    first = false;
    last_index = f.index;
  });
  // Problems are summarised: never more than a bounded number per log of any size.
  if (problems > 200) std::abort();
  return 0;
}
