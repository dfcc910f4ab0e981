// Receives UDP datagrams on several endpoints at once (the league's multicast groups, or
// unicast addresses), each stamped with the receive time on arrival. Asio underneath.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/common/time.h"
#include "core/net/endpoint.h"

namespace skillscope::net {

struct Datagram {
  std::size_t stream = 0;  // index of the endpoint it arrived on
  Timestamp received;      // system clock, nanoseconds since the Unix epoch, at arrival
  std::vector<std::uint8_t> bytes;
};

// One owner thread calls receive(); stop() may be called from any thread. The sockets are
// read by a thread of the receiver's own, so a slow consumer does not lose datagrams to a
// full socket buffer; they wait (up to about a million) until it takes them.
class UdpReceiver {
 public:
  // Binds one socket per endpoint. A multicast group is joined on the interface named
  // `interface_name` (empty: the system's choice) and its port may be shared with other
  // listeners; a unicast address is bound alone. Errors name the endpoint or the interface
  // (an address in use, an interface that does not exist).
  static Result<UdpReceiver> open(const std::vector<Endpoint>& endpoints,
                                  const std::string& interface_name = {});
  UdpReceiver(UdpReceiver&&) noexcept;
  UdpReceiver& operator=(UdpReceiver&&) noexcept;
  ~UdpReceiver();

  // The next datagram of any endpoint, in arrival order; nullopt when none came within
  // `timeout` or the receiver was stopped (stopped() tells them apart).
  std::optional<Datagram> receive(Duration timeout);
  // Ends a receive() in progress and every later one. Thread-safe.
  void stop();
  bool stopped() const;
  // SIGINT and SIGTERM stop the receiver (Ctrl+C ends a live run cleanly); interrupted()
  // says that a signal did.
  void stop_on_interrupt();
  bool interrupted() const;

  // The port endpoint `stream` is bound to (the chosen one when it asked for port 0).
  std::uint16_t local_port(std::size_t stream) const;
  // Datagrams cut because they were larger than 64 KiB (never with UDP over IPv4).
  std::uint64_t truncated() const;
  // Datagrams dropped because a million were already waiting for the consumer.
  std::uint64_t overflowed() const;

 private:
  struct Impl;
  explicit UdpReceiver(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace skillscope::net
