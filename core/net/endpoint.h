// UDP endpoints as the command line spells them ("224.5.23.2:10006") and network interfaces
// by name, for the receiver and the sender.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace skillscope::net {

struct Endpoint {
  std::string address;  // IPv4, dotted: a multicast group or a unicast address
  std::uint16_t port = 0;
  std::string to_string() const { return address + ":" + std::to_string(port); }
};

// "ADDRESS:PORT" with an IPv4 address and a port in 0-65535 (0: any free port, for tests);
// a usage error (kInvalidArgument) naming what is wrong otherwise.
Result<Endpoint> parse_endpoint(std::string_view text);
bool is_multicast(const Endpoint& endpoint);

// The IPv4 address of the network interface `name` ("lo", "eth0"); kNotFound naming the
// interfaces there are when there is no such interface or it has no IPv4 address.
Result<std::string> interface_ipv4(const std::string& name);

}  // namespace skillscope::net
