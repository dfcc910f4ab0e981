// Sends UDP datagrams to a few fixed endpoints (multicast groups or unicast addresses) from
// one socket, the way a log player feeds the league's groups.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/net/endpoint.h"

namespace skillscope::net {

class UdpSender {
 public:
  // `interface_name` (empty: the system's choice) is the interface multicast leaves by;
  // multicast is looped back to this host, so a receiver on the same machine hears it.
  static Result<UdpSender> open(const std::vector<Endpoint>& targets,
                                const std::string& interface_name = {});
  UdpSender(UdpSender&&) noexcept;
  UdpSender& operator=(UdpSender&&) noexcept;
  ~UdpSender();

  // Sends one datagram to target `index`; an error names the target.
  Status send(std::size_t index, std::span<const std::uint8_t> bytes);
  std::size_t targets() const;

 private:
  struct Impl;
  explicit UdpSender(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace skillscope::net
