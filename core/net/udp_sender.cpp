#include "core/net/udp_sender.h"

#include <asio/io_context.hpp>
#include <asio/ip/multicast.hpp>
#include <asio/ip/udp.hpp>

namespace skillscope::net {

struct UdpSender::Impl {
  asio::io_context io;
  asio::ip::udp::socket socket{io};
  std::vector<asio::ip::udp::endpoint> targets;
  std::vector<std::string> names;
};

UdpSender::UdpSender(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
UdpSender::UdpSender(UdpSender&&) noexcept = default;
UdpSender& UdpSender::operator=(UdpSender&&) noexcept = default;
UdpSender::~UdpSender() = default;

Result<UdpSender> UdpSender::open(const std::vector<Endpoint>& targets,
                                  const std::string& interface_name) {
  auto impl = std::make_unique<Impl>();
  std::error_code ec;
  auto fail = [&](const std::string& source, const std::string& what) {
    return Error::of(ErrorCode::kIo, source, std::nullopt, what + ": " + ec.message());
  };
  impl->socket.open(asio::ip::udp::v4(), ec);
  if (ec) return fail("udp", "cannot open a socket");
  if (!interface_name.empty()) {
    auto ip = interface_ipv4(interface_name);
    if (!ip) return ip.error();
    impl->socket.set_option(asio::ip::multicast::outbound_interface(asio::ip::make_address_v4(*ip)),
                            ec);
    if (ec) return fail("interface " + interface_name, "cannot send multicast on it");
  }
  impl->socket.set_option(asio::ip::multicast::enable_loopback(true), ec);
  if (ec) return fail("udp", "cannot loop multicast back");
  for (const auto& t : targets) {
    const auto address = asio::ip::make_address_v4(t.address, ec);
    if (ec)
      return Error::of(ErrorCode::kInvalidArgument, t.to_string(), std::nullopt,
                       "not an IPv4 address");
    impl->targets.emplace_back(address, t.port);
    impl->names.push_back(t.to_string());
  }
  return UdpSender(std::move(impl));
}

Status UdpSender::send(std::size_t index, std::span<const std::uint8_t> bytes) {
  std::error_code ec;
  impl_->socket.send_to(asio::buffer(bytes.data(), bytes.size()), impl_->targets.at(index), 0, ec);
  if (ec)
    return Error::of(ErrorCode::kIo, impl_->names.at(index), std::nullopt,
                     "send failed: " + ec.message());
  return Status::Ok();
}

std::size_t UdpSender::targets() const { return impl_->targets.size(); }

}  // namespace skillscope::net
