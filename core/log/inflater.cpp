#include "core/log/inflater.h"

#include <zlib.h>

#include <algorithm>
#include <climits>

#ifdef SKILLSCOPE_HAVE_ISAL
#include <isa-l/igzip_lib.h>
#endif

namespace skillscope::log {
namespace {

constexpr std::size_t kMaxChunk = UINT_MAX / 2;

class ZlibInflater final : public Inflater {
 public:
  ZlibInflater() { inflateInit2(&zs_, 16 + MAX_WBITS); }
  ~ZlibInflater() override { inflateEnd(&zs_); }
  ZlibInflater(const ZlibInflater&) = delete;
  ZlibInflater& operator=(const ZlibInflater&) = delete;

  InflateStep step(const std::uint8_t* in, std::size_t in_len, std::uint8_t* out,
                   std::size_t out_cap) override {
    zs_.next_in = const_cast<Bytef*>(in);
    zs_.avail_in = static_cast<uInt>(std::min(in_len, kMaxChunk));
    zs_.next_out = out;
    zs_.avail_out = static_cast<uInt>(std::min(out_cap, kMaxChunk));
    const uInt in0 = zs_.avail_in, out0 = zs_.avail_out;
    const int rc = inflate(&zs_, Z_NO_FLUSH);
    InflateStep s;
    s.consumed = in0 - zs_.avail_in;
    s.produced = out0 - zs_.avail_out;
    if (rc == Z_STREAM_END) {
      s.member_end = true;
    } else if (rc != Z_OK && rc != Z_BUF_ERROR) {
      s.failed = true;
      s.what = zs_.msg ? zs_.msg : ("zlib error " + std::to_string(rc));
    }
    return s;
  }
  void reset() override { inflateReset(&zs_); }

 private:
  z_stream zs_{};
};

#ifdef SKILLSCOPE_HAVE_ISAL
const char* isal_reason(int rc) {
  switch (rc) {
    case ISAL_INVALID_BLOCK: return "invalid deflate block";
    case ISAL_INVALID_SYMBOL: return "invalid deflate symbol";
    case ISAL_INVALID_LOOKBACK: return "invalid lookback distance";
    case ISAL_INVALID_WRAPPER: return "invalid gzip header";
    case ISAL_UNSUPPORTED_METHOD: return "unsupported compression method";
    case ISAL_INCORRECT_CHECKSUM: return "incorrect checksum";
    default: return "inflate error";
  }
}

class IsalInflater final : public Inflater {
 public:
  IsalInflater() { reset(); }

  InflateStep step(const std::uint8_t* in, std::size_t in_len, std::uint8_t* out,
                   std::size_t out_cap) override {
    st_.next_in = const_cast<std::uint8_t*>(in);
    st_.avail_in = static_cast<std::uint32_t>(std::min(in_len, kMaxChunk));
    st_.next_out = out;
    st_.avail_out = static_cast<std::uint32_t>(std::min(out_cap, kMaxChunk));
    const std::uint32_t in0 = st_.avail_in, out0 = st_.avail_out;
    const int rc = isal_inflate(&st_);
    InflateStep s;
    s.consumed = in0 - st_.avail_in;
    s.produced = out0 - st_.avail_out;
    if (rc < 0) {
      s.failed = true;
      s.what = isal_reason(rc);
    } else if (st_.block_state == ISAL_BLOCK_FINISH) {
      s.member_end = true;
    }
    return s;
  }
  void reset() override {
    isal_inflate_init(&st_);
    st_.crc_flag = ISAL_GZIP;
  }

 private:
  inflate_state st_{};
};
#endif

}  // namespace

std::unique_ptr<Inflater> make_inflater(InflateBackend backend) {
#ifdef SKILLSCOPE_HAVE_ISAL
  if (backend != InflateBackend::kZlib) return std::make_unique<IsalInflater>();
#endif
  (void)backend;
  return std::make_unique<ZlibInflater>();
}

bool isal_available() {
#ifdef SKILLSCOPE_HAVE_ISAL
  return true;
#else
  return false;
#endif
}

}  // namespace skillscope::log
