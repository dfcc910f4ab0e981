#include "analyzers/live/record_writer.h"

namespace skillscope::live {

Result<std::unique_ptr<RecordWriter>> RecordWriter::create(const std::string& path) {
  const bool gz = path.size() >= 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
  auto w = log::LogWriter::create(path, gz ? log::Compression::kGzip : log::Compression::kNone);
  if (!w) return w.error();
  return std::unique_ptr<RecordWriter>(new RecordWriter(std::move(w).value()));
}

RecordWriter::RecordWriter(log::LogWriter writer)
    : writer_(std::move(writer)), thread_([this] { run(); }) {}

RecordWriter::~RecordWriter() { (void)close(); }

void RecordWriter::run() {
  std::unique_lock lock(mu_);
  for (;;) {
    work_.wait(lock, [&] { return stop_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopped, and everything written
    Item item = std::move(queue_.front());
    queue_.pop_front();
    const bool failed = error_.has_value();
    lock.unlock();
    Status s = Status::Ok();
    if (!failed)
      s = item.flush ? writer_.flush() : writer_.write(item.time, item.type, item.payload);
    lock.lock();
    if (!s && !error_) error_ = s.error();
    ++finished_;
    done_.notify_all();
  }
}

Status RecordWriter::write(Timestamp time, std::int32_t type,
                           std::span<const std::uint8_t> payload) {
  std::lock_guard lock(mu_);
  if (error_) return *error_;
  if (closed_) return Error{writer_.path(), std::nullopt, "write after close"};
  queue_.push_back({time, type, {payload.begin(), payload.end()}, false});
  ++queued_;
  work_.notify_one();
  return Status::Ok();
}

Status RecordWriter::request_flush() {
  std::lock_guard lock(mu_);
  if (error_) return *error_;
  if (closed_) return Status::Ok();
  queue_.push_back({Timestamp(), 0, {}, true});
  ++queued_;
  work_.notify_one();
  return Status::Ok();
}

Status RecordWriter::flush() {
  std::unique_lock lock(mu_);
  if (closed_) return error_ ? Status(*error_) : Status::Ok();
  queue_.push_back({Timestamp(), 0, {}, true});
  const std::uint64_t mine = ++queued_;
  work_.notify_one();
  done_.wait(lock, [&] { return finished_ >= mine; });
  if (error_) return *error_;
  return Status::Ok();
}

Status RecordWriter::close() {
  {
    std::lock_guard lock(mu_);
    if (closed_) return error_ ? Status(*error_) : Status::Ok();
    closed_ = true;
    stop_ = true;
  }
  work_.notify_one();
  thread_.join();
  auto c = writer_.close();
  std::lock_guard lock(mu_);
  if (!c && !error_) error_ = c.error();
  return error_ ? Status(*error_) : Status::Ok();
}

}  // namespace skillscope::live
