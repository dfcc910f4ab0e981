#include "core/log/inflater.h"

#include <gtest/gtest.h>

#include "tests/support/log_builder.h"

namespace skillscope::log {
namespace {

std::string inflate_all(Inflater& inf, const std::string& gz, std::size_t chunk) {
  std::string out;
  std::vector<std::uint8_t> buf(4096);
  std::size_t pos = 0;
  for (int guard = 0; guard < 1000000; ++guard) {
    const std::size_t n = std::min(chunk, gz.size() - pos);
    const auto s =
        inf.step(reinterpret_cast<const std::uint8_t*>(gz.data()) + pos, n, buf.data(), buf.size());
    EXPECT_FALSE(s.failed) << s.what;
    out.append(reinterpret_cast<const char*>(buf.data()), s.produced);
    pos += s.consumed;
    if (s.member_end || s.failed) break;
  }
  return out;
}

std::string sample() {
  std::string s;
  for (int i = 0; i < 50000; ++i) s += "record " + std::to_string(i * 31) + ";";
  return s;
}

TEST(Inflater, ZlibBackendInflatesInSmallInputChunks) {
  auto inf = make_inflater(InflateBackend::kZlib);
  const std::string data = sample();
  EXPECT_EQ(inflate_all(*inf, testing::gzip_bytes(data), 777), data);
}

TEST(Inflater, BestBackendAgreesWithZlib) {
  auto best = make_inflater(InflateBackend::kBest);
  const std::string data = sample();
  EXPECT_EQ(inflate_all(*best, testing::gzip_bytes(data, 9), 1 << 16), data);
#ifdef SKILLSCOPE_HAVE_ISAL
  EXPECT_TRUE(isal_available());
#endif
}

TEST(Inflater, ResetStartsTheNextMember) {
  for (auto backend : {InflateBackend::kZlib, InflateBackend::kBest}) {
    auto inf = make_inflater(backend);
    EXPECT_EQ(inflate_all(*inf, testing::gzip_bytes("first"), 100), "first");
    inf->reset();
    EXPECT_EQ(inflate_all(*inf, testing::gzip_bytes("second"), 100), "second");
  }
}

TEST(Inflater, CorruptHeaderFails) {
  for (auto backend : {InflateBackend::kZlib, InflateBackend::kBest}) {
    auto inf = make_inflater(backend);
    std::string gz = testing::gzip_bytes("hello");
    gz[2] = 9;  // compression method other than deflate
    std::vector<std::uint8_t> buf(64);
    const auto s = inf->step(reinterpret_cast<const std::uint8_t*>(gz.data()), gz.size(),
                             buf.data(), buf.size());
    EXPECT_TRUE(s.failed);
    EXPECT_FALSE(s.what.empty());
  }
}

}  // namespace
}  // namespace skillscope::log
