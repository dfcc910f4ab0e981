#include "core/net/udp_receiver.h"

#include <asio/io_context.hpp>
#include <asio/ip/multicast.hpp>
#include <asio/ip/udp.hpp>
#include <asio/signal_set.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <deque>

namespace skillscope::net {
namespace {

constexpr std::size_t kMaxDatagram = 65536;

Timestamp now_utc() {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::system_clock::now().time_since_epoch());
  return Timestamp::from_ns(ns.count());
}

}  // namespace

struct UdpReceiver::Impl {
  struct Socket {
    explicit Socket(asio::io_context& io) : socket(io), buffer(kMaxDatagram) {}
    asio::ip::udp::socket socket;
    asio::ip::udp::endpoint from;
    std::vector<std::uint8_t> buffer;
  };

  asio::io_context io;
  std::vector<std::unique_ptr<Socket>> sockets;
  std::deque<Datagram> ready;
  std::optional<asio::signal_set> signals;
  std::atomic<bool> stopped{false};
  std::atomic<bool> interrupted{false};
  std::uint64_t truncated = 0;

  void start_receive(std::size_t i) {
    auto& s = *sockets[i];
    s.socket.async_receive_from(
        asio::buffer(s.buffer), s.from, [this, i](const std::error_code& ec, std::size_t n) {
          if (ec == asio::error::operation_aborted) return;
          if (!ec) {
            const auto& buf = sockets[i]->buffer;
            ready.push_back(Datagram{i, now_utc(), {buf.begin(), buf.begin() + n}});
          } else if (ec == asio::error::message_size) {
            ++truncated;
          }
          start_receive(i);
        });
  }
};

UdpReceiver::UdpReceiver(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
UdpReceiver::UdpReceiver(UdpReceiver&&) noexcept = default;
UdpReceiver& UdpReceiver::operator=(UdpReceiver&&) noexcept = default;
UdpReceiver::~UdpReceiver() = default;

Result<UdpReceiver> UdpReceiver::open(const std::vector<Endpoint>& endpoints,
                                      const std::string& interface_name) {
  std::optional<asio::ip::address_v4> iface;
  if (!interface_name.empty()) {
    auto ip = interface_ipv4(interface_name);
    if (!ip) return ip.error();
    iface = asio::ip::make_address_v4(*ip);
  }
  auto impl = std::make_unique<Impl>();
  for (const auto& e : endpoints) {
    auto fail = [&](const std::string& what, const std::error_code& ec) {
      const ErrorCode code = ec == asio::error::address_in_use ? ErrorCode::kBusy : ErrorCode::kIo;
      std::string why = ec == asio::error::address_in_use
                            ? "address in use (another program receives on this port)"
                            : ec.message();
      return Error::of(code, e.to_string(), std::nullopt, what + ": " + why);
    };
    std::error_code ec;
    const auto address = asio::ip::make_address_v4(e.address, ec);
    if (ec)
      return Error::of(ErrorCode::kInvalidArgument, e.to_string(), std::nullopt,
                       "not an IPv4 address");
    auto s = std::make_unique<Impl::Socket>(impl->io);
    s->socket.open(asio::ip::udp::v4(), ec);
    if (ec) return fail("cannot open a socket", ec);
    const bool group = address.is_multicast();
    // Several listeners share a league group's port; a unicast port is ours alone.
    if (group) s->socket.set_option(asio::socket_base::reuse_address(true), ec);
    if (ec) return fail("cannot share the port", ec);
    // A burst (a log played fast, a slow frame) waits in the kernel rather than being
    // dropped; the system caps the size (net.core.rmem_max), which is no error.
    std::error_code ignored;
    s->socket.set_option(asio::socket_base::receive_buffer_size(4 << 20), ignored);
    s->socket.bind(asio::ip::udp::endpoint(address, e.port), ec);
    if (ec) return fail("cannot bind", ec);
    if (group) {
      const auto join = iface ? asio::ip::multicast::join_group(address, *iface)
                              : asio::ip::multicast::join_group(address);
      s->socket.set_option(join, ec);
      if (ec)
        return fail("cannot join the multicast group" +
                        (interface_name.empty() ? std::string() : " on " + interface_name),
                    ec);
    }
    impl->sockets.push_back(std::move(s));
  }
  for (std::size_t i = 0; i < impl->sockets.size(); ++i) impl->start_receive(i);
  return UdpReceiver(std::move(impl));
}

std::optional<Datagram> UdpReceiver::receive(Duration timeout) {
  auto& m = *impl_;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::nanoseconds(timeout.ns());
  while (m.ready.empty() && !m.stopped.load()) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) break;
    if (m.io.stopped()) m.io.restart();
    m.io.run_one_for(left);
  }
  if (m.stopped.load() || m.ready.empty()) return std::nullopt;
  Datagram d = std::move(m.ready.front());
  m.ready.pop_front();
  return d;
}

void UdpReceiver::stop() {
  impl_->stopped.store(true);
  impl_->io.stop();
}

bool UdpReceiver::stopped() const { return impl_->stopped.load(); }

void UdpReceiver::stop_on_interrupt() {
  auto& m = *impl_;
  if (m.signals) return;
  m.signals.emplace(m.io, SIGINT, SIGTERM);
  m.signals->async_wait([&m](const std::error_code& ec, int) {
    if (ec) return;
    m.interrupted.store(true);
    m.stopped.store(true);
  });
}

bool UdpReceiver::interrupted() const { return impl_->interrupted.load(); }

std::uint16_t UdpReceiver::local_port(std::size_t stream) const {
  std::error_code ec;
  const auto e = impl_->sockets.at(stream)->socket.local_endpoint(ec);
  return ec ? 0 : e.port();
}

std::uint64_t UdpReceiver::truncated() const { return impl_->truncated; }

}  // namespace skillscope::net
