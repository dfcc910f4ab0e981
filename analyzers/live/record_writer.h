// The recorded log of a live run, written on its own thread so that compression and the
// periodic flush stay off the path from packet to decision. Owned by the live session.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.h"
#include "core/common/time.h"
#include "core/log/log_writer.h"

namespace skillscope::live {

class RecordWriter {
 public:
  // Creates the log (gzip when the path ends in .gz) and starts the writing thread.
  static Result<std::unique_ptr<RecordWriter>> create(const std::string& path);
  ~RecordWriter();  // closes, as close() does
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;

  // Queues one record; an error is a write that failed earlier (the recording stops there).
  Status write(Timestamp time, std::int32_t type, std::span<const std::uint8_t> payload);
  // Asks for a flush after what is queued, without waiting for it; an error is a write
  // that failed earlier.
  Status request_flush();
  // Writes and flushes everything queued, then returns: the file on disk holds it all.
  Status flush();
  // Writes what is queued, closes the file and ends the thread. Further writes fail.
  Status close();

 private:
  struct Item {
    Timestamp time;
    std::int32_t type = 0;
    std::vector<std::uint8_t> payload;
    bool flush = false;  // a flush request rather than a record
  };
  explicit RecordWriter(log::LogWriter writer);
  void run();

  log::LogWriter writer_;
  std::mutex mu_;
  std::condition_variable work_, done_;
  std::deque<Item> queue_;
  std::uint64_t queued_ = 0, finished_ = 0;  // items handed over, items the thread has done
  std::optional<Error> error_;
  bool stop_ = false;
  bool closed_ = false;
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace skillscope::live
