// The receiver and sender over loopback only: unicast to 127.0.0.1, multicast on `lo`
// where the kernel allows it.
#include <gtest/gtest.h>

#include <thread>

#include "core/net/udp_receiver.h"
#include "core/net/udp_sender.h"

namespace skillscope::net {
namespace {

std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

std::string text_of(const Datagram& d) { return std::string(d.bytes.begin(), d.bytes.end()); }

TEST(Endpoint, ParsesAddressAndPort) {
  auto e = parse_endpoint("224.5.23.2:10006");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->address, "224.5.23.2");
  EXPECT_EQ(e->port, 10006);
  EXPECT_TRUE(is_multicast(*e));
  EXPECT_FALSE(is_multicast(parse_endpoint("127.0.0.1:1").value()));
}

TEST(Endpoint, MalformedTextIsAUsageErrorSayingWhatIsExpected) {
  for (const char* bad :
       {"224.5.23.2", "224.5.23.2:", "224.5.23.2:70000", "host:1", "1.2.3:4", "127.0.0.1:12x"}) {
    auto e = parse_endpoint(bad);
    ASSERT_FALSE(e) << bad;
    EXPECT_EQ(e.error().code, ErrorCode::kInvalidArgument);
    EXPECT_NE(e.error().to_string().find("expected IPv4ADDRESS:PORT"), std::string::npos);
  }
}

TEST(UdpReceiver, DatagramsArriveOnTheirStreamInOrderStampedOnArrival) {
  auto rx = UdpReceiver::open({{"127.0.0.1", 0}, {"127.0.0.1", 0}});
  ASSERT_TRUE(rx) << rx.error().to_string();
  auto tx = UdpSender::open({{"127.0.0.1", rx->local_port(0)}, {"127.0.0.1", rx->local_port(1)}});
  ASSERT_TRUE(tx);
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(tx->send(i % 2, bytes_of("p" + std::to_string(i))));
  std::optional<Timestamp> last;
  std::vector<int> per_stream(2, 0);
  for (int i = 0; i < 50; ++i) {
    auto d = rx->receive(Duration::seconds(2));
    ASSERT_TRUE(d) << i;
    // Order holds within a stream (one socket each); across streams the two interleave.
    const int expected = per_stream[d->stream]++ * 2 + static_cast<int>(d->stream);
    EXPECT_EQ(text_of(*d), "p" + std::to_string(expected));
    if (last) {
      EXPECT_GE(d->received, *last);
    }
    last = d->received;
  }
}

TEST(UdpReceiver, ReceiveWithNothingSentTimesOut) {
  auto rx = UdpReceiver::open({{"127.0.0.1", 0}});
  ASSERT_TRUE(rx);
  EXPECT_FALSE(rx->receive(Duration::milliseconds(30)));
  EXPECT_FALSE(rx->stopped());
}

TEST(UdpReceiver, StopFromAnotherThreadEndsAReceiveInProgress) {
  auto rx = UdpReceiver::open({{"127.0.0.1", 0}});
  ASSERT_TRUE(rx);
  std::thread stopper([&] { rx->stop(); });
  EXPECT_FALSE(rx->receive(Duration::seconds(30)));
  stopper.join();
  EXPECT_TRUE(rx->stopped());
  EXPECT_FALSE(rx->interrupted());
}

TEST(UdpReceiver, UnicastAddressInUseIsAClearErrorNamingIt) {
  auto first = UdpReceiver::open({{"127.0.0.1", 0}});
  ASSERT_TRUE(first);
  const auto port = first->local_port(0);
  auto second = UdpReceiver::open({{"127.0.0.1", port}});
  ASSERT_FALSE(second);
  const auto text = second.error().to_string();
  EXPECT_NE(text.find("127.0.0.1:" + std::to_string(port)), std::string::npos) << text;
  EXPECT_NE(text.find("address in use"), std::string::npos) << text;
  EXPECT_EQ(second.error().code, ErrorCode::kBusy);
}

TEST(UdpReceiver, InterfaceThatDoesNotExistIsAClearErrorListingThoseThatDo) {
  auto rx = UdpReceiver::open({{"224.5.23.2", 0}}, "no-such-if0");
  ASSERT_FALSE(rx);
  const auto text = rx.error().to_string();
  EXPECT_NE(text.find("interface no-such-if0"), std::string::npos) << text;
  EXPECT_NE(text.find("no such network interface (there are: "), std::string::npos) << text;
  EXPECT_NE(text.find("lo"), std::string::npos) << text;
  EXPECT_EQ(rx.error().code, ErrorCode::kNotFound);
}

TEST(UdpSender, InterfaceThatDoesNotExistIsAClearError) {
  auto tx = UdpSender::open({{"224.5.23.2", 10006}}, "no-such-if0");
  ASSERT_FALSE(tx);
  EXPECT_NE(tx.error().to_string().find("no such network interface"), std::string::npos);
}

// Multicast over the loopback interface only; skipped where the kernel does not route it.
TEST(UdpReceiver, MulticastGroupJoinedOnLoopbackReceivesWhatIsSentThere) {
  auto rx = UdpReceiver::open({{"224.5.23.2", 0}}, "lo");
  if (!rx) GTEST_SKIP() << "no multicast on lo here: " << rx.error().to_string();
  auto tx = UdpSender::open({{"224.5.23.2", rx->local_port(0)}}, "lo");
  ASSERT_TRUE(tx);
  if (!tx->send(0, bytes_of("m"))) GTEST_SKIP() << "cannot send multicast on lo here";
  auto d = rx->receive(Duration::milliseconds(500));
  if (!d) GTEST_SKIP() << "multicast on lo is not looped back here";
  EXPECT_EQ(text_of(*d), "m");
}

}  // namespace
}  // namespace skillscope::net
