#include "core/log/byte_source.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/log/inflater.h"
#include "core/log/posix_file.h"

namespace skillscope::log {
namespace {

class PlainSource final : public ByteSource {
 public:
  PlainSource(std::string path, std::unique_ptr<PosixFile> file, std::vector<std::uint8_t> prefix)
      : path_(std::move(path)), file_(std::move(file)), prefix_(std::move(prefix)) {}

  std::size_t read(std::uint8_t* dst, std::size_t n) override {
    std::size_t got = 0;
    if (prefix_pos_ < prefix_.size()) {
      const std::size_t k = std::min(n, prefix_.size() - prefix_pos_);
      std::memcpy(dst, prefix_.data() + prefix_pos_, k);
      prefix_pos_ += k;
      got = k;
    }
    if (got < n && !error_) {
      const long r = file_->read_full(dst + got, n - got);
      if (r < 0) {
        error_ = Error{path_, consumed_ + got, std::string("read failed: ") + std::strerror(errno)};
      } else {
        got += static_cast<std::size_t>(r);
      }
    }
    consumed_ += got;
    return got;
  }
  const std::optional<Error>& error() const override { return error_; }
  Compression compression() const override { return Compression::kNone; }
  bool seek(std::uint64_t offset) override {
    prefix_pos_ = prefix_.size();
    if (!file_->seek(offset)) return false;
    consumed_ = offset;
    error_.reset();
    return true;
  }
  std::uint64_t file_bytes_consumed() const override { return consumed_; }

 private:
  std::string path_;
  std::unique_ptr<PosixFile> file_;
  std::vector<std::uint8_t> prefix_;
  std::size_t prefix_pos_ = 0;
  std::uint64_t consumed_ = 0;
  std::optional<Error> error_;
};

// Inflates on a worker thread into a bounded queue of blocks, so that parsing on the
// caller's thread overlaps inflating on the second core. Memory: at most
// kQueueBlocks * kBlockSize of inflated data plus one input chunk.
class GzipSource final : public ByteSource {
 public:
  static constexpr std::size_t kInChunk = 1 << 18;
  static constexpr std::size_t kBlockSize = 1 << 20;
  static constexpr std::size_t kQueueBlocks = 6;

  GzipSource(std::string path, std::unique_ptr<PosixFile> file, std::vector<std::uint8_t> prefix)
      : path_(std::move(path)), file_(std::move(file)), prefix_(std::move(prefix)) {
    worker_ = std::thread([this] { run(); });
  }
  ~GzipSource() override {
    {
      std::lock_guard lock(mu_);
      stop_ = true;
    }
    cv_.notify_all();
    worker_.join();
  }
  GzipSource(const GzipSource&) = delete;
  GzipSource& operator=(const GzipSource&) = delete;

  std::size_t read(std::uint8_t* dst, std::size_t n) override {
    std::size_t got = 0;
    while (got < n) {
      if (cur_pos_ == cur_.size) {
        if (!next_block()) break;
        continue;
      }
      const std::size_t k = std::min(n - got, cur_.size - cur_pos_);
      std::memcpy(dst + got, cur_.data.get() + cur_pos_, k);
      cur_pos_ += k;
      got += k;
    }
    return got;
  }
  const std::optional<Error>& error() const override { return error_; }
  Compression compression() const override { return Compression::kGzip; }
  bool seek(std::uint64_t) override { return false; }
  std::uint64_t file_bytes_consumed() const override {
    std::lock_guard lock(mu_);
    return compressed_consumed_;
  }

 private:
  // kBlockSize bytes, `size` of them inflated data; not zeroed when made (inflating
  // overwrites them), which a resized vector would do on every step.
  struct Block {
    std::unique_ptr<std::uint8_t[]> data;
    std::size_t size = 0;
  };
  static Block new_block() {
    return {std::make_unique_for_overwrite<std::uint8_t[]>(kBlockSize), 0};
  }

  // Swaps the drained current block for the next inflated one; false at the end.
  bool next_block() {
    std::unique_lock lock(mu_);
    if (cur_.data) free_.push_back(std::move(cur_));
    cur_ = {};
    cur_pos_ = 0;
    cv_.notify_all();
    cv_.wait(lock, [&] { return !full_.empty() || done_; });
    if (full_.empty()) {
      error_ = worker_error_;
      return false;
    }
    cur_ = std::move(full_.front());
    full_.pop_front();
    cv_.notify_all();
    return true;
  }

  // Hands a full block to the reader; false when the reader has gone.
  bool push(Block& block) {
    std::unique_lock lock(mu_);
    cv_.wait(lock, [&] { return full_.size() < kQueueBlocks || stop_; });
    if (stop_) return false;
    full_.push_back(std::move(block));
    if (!free_.empty()) {
      block = std::move(free_.back());
      free_.pop_back();
      block.size = 0;
    } else {
      block = new_block();
    }
    cv_.notify_all();
    return true;
  }

  void finish(std::optional<Error> err) {
    std::lock_guard lock(mu_);
    worker_error_ = std::move(err);
    done_ = true;
    cv_.notify_all();
  }

  void run() {
    auto inflater = make_inflater();
    std::vector<std::uint8_t> in(kInChunk);
    std::size_t in_len = 0, in_pos = 0, prefix_pos = 0;
    std::uint64_t file_pos = 0;  // compressed bytes handed to the inflater so far
    std::uint64_t inflated = 0;  // decompressed bytes produced
    bool file_eof = false;
    bool in_member = true;  // the first member starts at byte 0
    Block block = new_block();

    // Moves unread input to the front and tops the chunk up; returns bytes added or -1.
    auto refill = [&]() -> long {
      std::memmove(in.data(), in.data() + in_pos, in_len - in_pos);
      in_len -= in_pos;
      in_pos = 0;
      const std::size_t before = in_len;
      while (prefix_pos < prefix_.size() && in_len < in.size())
        in[in_len++] = prefix_[prefix_pos++];
      if (in_len < in.size() && !file_eof) {
        const long r = file_->read_full(in.data() + in_len, in.size() - in_len);
        if (r < 0) return -1;
        if (static_cast<std::size_t>(r) < in.size() - in_len) file_eof = true;
        in_len += static_cast<std::size_t>(r);
      }
      return static_cast<long>(in_len - before);
    };
    auto fail = [&](std::string what, Severity sev = Severity::kError) {
      flush_block(block);
      Error e{path_, file_pos, std::move(what)};
      e.severity = sev;
      e.code = ErrorCode::kDamaged;
      finish(std::move(e));
    };
    const auto after = [&] { return " after " + std::to_string(inflated) + " decompressed bytes"; };

    for (;;) {
      {
        std::lock_guard lock(mu_);
        if (stop_) return;
        compressed_consumed_ = file_pos;
      }
      // Keep at least a gzip header's worth of input unless the file has ended.
      if (in_len - in_pos < 2 && !file_eof) {
        if (refill() < 0) return fail(std::string("read failed: ") + std::strerror(errno));
      }
      if (in_pos == in_len) {
        if (in_member) return fail("gzip stream is truncated: it ends inside a member" + after());
        flush_block(block);
        return finish(std::nullopt);
      }
      if (!in_member) {
        // Another member must start with the gzip magic; anything else is trailing garbage.
        if (in_len - in_pos < 2 || in[in_pos] != 0x1f || in[in_pos + 1] != 0x8b) {
          return fail("data after the end of the gzip stream is not a gzip member; ignored",
                      Severity::kWarning);
        }
        inflater->reset();
        in_member = true;
      }
      const InflateStep s = inflater->step(in.data() + in_pos, in_len - in_pos,
                                           block.data.get() + block.size, kBlockSize - block.size);
      block.size += s.produced;
      in_pos += s.consumed;
      file_pos += s.consumed;
      inflated += s.produced;
      if (s.failed) return fail("gzip stream is corrupt (" + s.what + ")" + after());
      if (s.member_end) in_member = false;
      if (block.size == kBlockSize && !push(block)) return;
      if (s.consumed == 0 && s.produced == 0 && !s.member_end) {
        // No progress with input left: the inflater wants more than the chunk holds.
        const long added = refill();
        if (added < 0) return fail(std::string("read failed: ") + std::strerror(errno));
        if (added == 0) return fail("gzip stream is truncated" + after());
      }
    }
  }

  void flush_block(Block& block) {
    if (block.size > 0) push(block);
  }

  std::string path_;
  std::unique_ptr<PosixFile> file_;
  std::vector<std::uint8_t> prefix_;

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Block> full_;
  std::vector<Block> free_;
  bool stop_ = false;
  bool done_ = false;
  std::optional<Error> worker_error_;
  std::uint64_t compressed_consumed_ = 0;

  Block cur_;
  std::size_t cur_pos_ = 0;
  std::optional<Error> error_;
  std::thread worker_;
};

}  // namespace

Result<std::unique_ptr<ByteSource>> open_byte_source(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return Error::of(errno == ENOENT ? ErrorCode::kNotFound : ErrorCode::kIo, path, std::nullopt,
                     std::string("cannot open: ") + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode))
    return Error::of(ErrorCode::kNotFound, path, std::nullopt, "is a directory, not a log file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    return Error::of(ErrorCode::kIo, path, std::nullopt,
                     std::string("cannot open: ") + std::strerror(errno));
  auto file = std::make_unique<PosixFile>(fd);
#ifdef POSIX_FADV_SEQUENTIAL
  ::posix_fadvise(fd, 0, 0, POSIX_FADV_SEQUENTIAL);
#endif
  std::vector<std::uint8_t> prefix(2);
  const long r = file->read_full(prefix.data(), prefix.size());
  if (r < 0) return Error{path, 0, std::string("read failed: ") + std::strerror(errno)};
  prefix.resize(static_cast<std::size_t>(r));
  if (prefix.size() == 2 && prefix[0] == 0x1f && prefix[1] == 0x8b) {
    return std::unique_ptr<ByteSource>(
        std::make_unique<GzipSource>(path, std::move(file), std::move(prefix)));
  }
  return std::unique_ptr<ByteSource>(
      std::make_unique<PlainSource>(path, std::move(file), std::move(prefix)));
}

bool gzip_uses_isal() { return isal_available(); }

}  // namespace skillscope::log
