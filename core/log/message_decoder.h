// Typed decoding of log payloads (types 2 to 5); message objects are reused between calls.
#pragma once

#include <memory>
#include <variant>

#include "core/common/result.h"
#include "core/log/log_reader.h"

class SSL_WrapperPacket;
class Referee;
class TrackerWrapperPacket;
namespace RoboCup2014Legacy::Wrapper {
class SSL_WrapperPacket;
}

namespace skillscope::log {

// A decoded payload. Pointers refer to the decoder's messages and stay valid until the
// next decode(). std::monostate for types that carry nothing to decode (0, 1, 6, unknown).
using DecodedMessage = std::variant<std::monostate, const SSL_WrapperPacket*,
                                    const RoboCup2014Legacy::Wrapper::SSL_WrapperPacket*,
                                    const Referee*, const TrackerWrapperPacket*>;

class MessageDecoder {
 public:
  MessageDecoder();
  ~MessageDecoder();
  MessageDecoder(const MessageDecoder&) = delete;
  MessageDecoder& operator=(const MessageDecoder&) = delete;

  // Fails, naming the record's offset and type, when the payload does not parse or lacks
  // a required field. `source` names the file in the error.
  Result<DecodedMessage> decode(const RecordView& record, const std::string& source);

 private:
  struct Messages;
  std::unique_ptr<Messages> m_;
};

}  // namespace skillscope::log
