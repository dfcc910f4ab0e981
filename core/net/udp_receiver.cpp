#include "core/net/udp_receiver.h"

#include <asio/io_context.hpp>
#include <asio/ip/multicast.hpp>
#include <asio/ip/udp.hpp>
#include <asio/executor_work_guard.hpp>
#include <asio/post.hpp>
#include <asio/signal_set.hpp>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <csignal>
#include <deque>

namespace skillscope::net {
namespace {

constexpr std::size_t kMaxDatagram = 65536;
// Datagrams waiting for their consumer at most (about a minute of a league's feeds); past
// it, new ones are counted as overflowed and dropped.
constexpr std::size_t kMaxQueued = 1 << 20;

Timestamp now_utc() {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::system_clock::now().time_since_epoch());
  return Timestamp::from_ns(ns.count());
}

}  // namespace

// The sockets are served by one thread of the receiver's own, so that a datagram is taken
// from the kernel and stamped as it arrives, however long its consumer takes with the one
// before: a burst waits in `ready` rather than overflowing the socket's buffer.
struct UdpReceiver::Impl {
  struct Socket {
    explicit Socket(asio::io_context& io) : socket(io), buffer(kMaxDatagram) {}
    asio::ip::udp::socket socket;
    asio::ip::udp::endpoint from;
    std::vector<std::uint8_t> buffer;
  };

  ~Impl() {
    io.stop();
    if (thread.joinable()) thread.join();
  }

  asio::io_context io;
  asio::executor_work_guard<asio::io_context::executor_type> work{io.get_executor()};
  std::vector<std::unique_ptr<Socket>> sockets;
  std::optional<asio::signal_set> signals;  // created and used on the io thread
  std::mutex mu;
  std::condition_variable cv;
  std::deque<Datagram> ready;  // guarded by mu
  std::atomic<bool> stopped{false};
  std::atomic<bool> interrupted{false};
  std::atomic<std::uint64_t> truncated{0}, overflowed{0};
  std::thread thread;  // runs io; started once the sockets are bound

  void halt() {
    {
      std::lock_guard lock(mu);
      stopped.store(true);
    }
    cv.notify_all();
  }

  void start_receive(std::size_t i) {
    auto& s = *sockets[i];
    s.socket.async_receive_from(
        asio::buffer(s.buffer), s.from, [this, i](const std::error_code& ec, std::size_t n) {
          if (ec == asio::error::operation_aborted) return;
          if (!ec) {
            const auto received = now_utc();
            const auto& buf = sockets[i]->buffer;
            std::unique_lock lock(mu);
            if (ready.size() < kMaxQueued) {
              ready.push_back(Datagram{i, received, {buf.begin(), buf.begin() + n}});
              lock.unlock();
              cv.notify_one();
            } else {
              overflowed.fetch_add(1);
            }
          } else if (ec == asio::error::message_size) {
            truncated.fetch_add(1);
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
  Impl* m = impl.get();
  impl->thread = std::thread([m] { m->io.run(); });
  return UdpReceiver(std::move(impl));
}

std::optional<Datagram> UdpReceiver::receive(Duration timeout) {
  auto& m = *impl_;
  std::unique_lock lock(m.mu);
  m.cv.wait_for(lock, std::chrono::nanoseconds(timeout.ns()),
                [&] { return m.stopped.load() || !m.ready.empty(); });
  if (m.stopped.load() || m.ready.empty()) return std::nullopt;
  Datagram d = std::move(m.ready.front());
  m.ready.pop_front();
  return d;
}

void UdpReceiver::stop() { impl_->halt(); }

bool UdpReceiver::stopped() const { return impl_->stopped.load(); }

void UdpReceiver::stop_on_interrupt() {
  Impl* m = impl_.get();
  asio::post(m->io, [m] {
    if (m->signals) return;
    m->signals.emplace(m->io, SIGINT, SIGTERM);
    m->signals->async_wait([m](const std::error_code& ec, int) {
      if (ec) return;
      m->interrupted.store(true);
      m->halt();
    });
  });
}

bool UdpReceiver::interrupted() const { return impl_->interrupted.load(); }

std::uint16_t UdpReceiver::local_port(std::size_t stream) const {
  std::error_code ec;
  const auto e = impl_->sockets.at(stream)->socket.local_endpoint(ec);
  return ec ? 0 : e.port();
}

std::uint64_t UdpReceiver::truncated() const { return impl_->truncated.load(); }

std::uint64_t UdpReceiver::overflowed() const { return impl_->overflowed.load(); }

}  // namespace skillscope::net
