#include "core/net/endpoint.h"

#include <ifaddrs.h>
#include <netinet/in.h>

#include <asio/ip/address_v4.hpp>
#include <charconv>
#include <set>

namespace skillscope::net {

Result<Endpoint> parse_endpoint(std::string_view text) {
  auto bad = [&](const std::string& why) {
    return Error::of(ErrorCode::kInvalidArgument, std::string(text), std::nullopt,
                     why + " (expected IPv4ADDRESS:PORT, e.g. 224.5.23.2:10006)");
  };
  const auto colon = text.rfind(':');
  if (colon == std::string_view::npos) return bad("no port");
  Endpoint e;
  e.address = std::string(text.substr(0, colon));
  std::error_code ec;
  const auto address = asio::ip::make_address_v4(e.address, ec);
  if (ec) return bad("'" + e.address + "' is not an IPv4 address");
  e.address = address.to_string();
  const auto port = text.substr(colon + 1);
  unsigned value = 0;
  const auto [end, err] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || err != std::errc() || end != port.data() + port.size() || value > 65535)
    return bad("'" + std::string(port) + "' is not a port (0-65535)");
  e.port = static_cast<std::uint16_t>(value);
  return e;
}

bool is_multicast(const Endpoint& endpoint) {
  std::error_code ec;
  const auto address = asio::ip::make_address_v4(endpoint.address, ec);
  return !ec && address.is_multicast();
}

Result<std::string> interface_ipv4(const std::string& name) {
  ifaddrs* list = nullptr;
  if (::getifaddrs(&list) != 0)
    return Error::of(ErrorCode::kIo, name, std::nullopt, "cannot list the network interfaces");
  std::set<std::string> names;
  std::optional<std::string> found;
  bool exists = false;
  for (const ifaddrs* i = list; i; i = i->ifa_next) {
    if (!i->ifa_name) continue;
    names.insert(i->ifa_name);
    if (name != i->ifa_name) continue;
    exists = true;
    if (!found && i->ifa_addr && i->ifa_addr->sa_family == AF_INET) {
      const auto* in = reinterpret_cast<const sockaddr_in*>(i->ifa_addr);
      found = asio::ip::address_v4(ntohl(in->sin_addr.s_addr)).to_string();
    }
  }
  ::freeifaddrs(list);
  if (found) return *found;
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  return Error::of(
      ErrorCode::kNotFound, "interface " + name, std::nullopt,
      exists ? "has no IPv4 address" : "no such network interface (there are: " + known + ")");
}

}  // namespace skillscope::net
