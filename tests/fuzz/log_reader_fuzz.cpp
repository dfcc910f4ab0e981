// Fuzz target: the log reader over any bytes, as a plain file, as one gzip member and
// split into two gzip members; every record's payload is decoded.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/log/log_reader.h"
#include "core/log/log_summary.h"
#include "core/log/message_decoder.h"
#include "tests/fuzz/fuzz_input_file.h"

namespace {

void read_every_record(const std::string& path) {
  auto reader = skillscope::log::LogReader::open(path);
  if (!reader) {
    if (reader.error().message.empty()) std::abort();  // every error says what went wrong
    return;
  }
  skillscope::log::MessageDecoder decoder;
  std::uint64_t last_offset = 0;
  std::uint32_t last_segment = 0;
  while (auto rec = reader->next()) {
    if (rec->offset < last_offset || rec->segment < last_segment) std::abort();  // forward only
    last_offset = rec->offset;
    last_segment = rec->segment;
    (void)decoder.decode(*rec, path);
  }
  if (reader->problem() && !reader->problem()->offset && reader->problem()->message.empty())
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  read_every_record(skillscope::fuzz::write_input("plain.log", bytes));
  read_every_record(skillscope::fuzz::write_input("one.log.gz", skillscope::fuzz::gzip(bytes)));
  const std::size_t half = size / 2;
  read_every_record(skillscope::fuzz::write_input(
      "two.log.gz",
      skillscope::fuzz::gzip(bytes.substr(0, half)) + skillscope::fuzz::gzip(bytes.substr(half))));
  // The summary (`info`) over the raw bytes, which may themselves be gzip.
  (void)skillscope::log::summarize_log(skillscope::fuzz::write_input("summary.log", bytes));
  return 0;
}
