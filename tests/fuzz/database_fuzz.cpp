// Fuzz target: the database opener on arbitrary files, read-only (stats, events) and for
// writing (analyze); whatever the file, an error or a usable database, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "analyzers/store/database.h"
#include "analyzers/store/stats_query.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using skillscope::analyzers::store::Database;
  {
    const std::string path = skillscope::fuzz::write_input("read.db", data, size);
    if (auto db = Database::open_read_only(path))
      (void)skillscope::analyzers::store::query_stats(*db, {});
  }
  {
    const std::string path = skillscope::fuzz::write_input("write.db", data, size);
    std::remove((path + "-wal").c_str());
    std::remove((path + "-shm").c_str());
    if (auto db = Database::open(path)) (void)skillscope::analyzers::store::query_stats(*db, {});
  }
  return 0;
}
