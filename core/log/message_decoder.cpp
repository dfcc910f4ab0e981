#include "core/log/message_decoder.h"

#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_legacy_wrapper.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "ssl_vision_wrapper_tracked.pb.h"

namespace skillscope::log {

struct MessageDecoder::Messages {
  SSL_WrapperPacket vision;
  RoboCup2014Legacy::Wrapper::SSL_WrapperPacket legacy;
  Referee referee;
  TrackerWrapperPacket tracker;
};

MessageDecoder::MessageDecoder() : m_(std::make_unique<Messages>()) {}
MessageDecoder::~MessageDecoder() = default;

namespace {
template <typename M>
Result<DecodedMessage> parse(M& msg, const RecordView& r, const std::string& source) {
  const auto* data = r.payload.data();
  const int size = static_cast<int>(r.payload.size());
  if (!msg.ParsePartialFromArray(data, size)) {
    return Error::of(ErrorCode::kDamaged, source, r.offset,
                     "payload of " + std::to_string(size) + " bytes does not parse as " +
                         msg.GetTypeName() + " (record type " + std::to_string(r.type) + ")");
  }
  if (!msg.IsInitialized()) {
    return Error::of(
        ErrorCode::kDamaged, source, r.offset,
        msg.GetTypeName() + " lacks required fields: " + msg.InitializationErrorString());
  }
  return DecodedMessage(static_cast<const M*>(&msg));
}
}  // namespace

Result<DecodedMessage> MessageDecoder::decode(const RecordView& r, const std::string& source) {
  switch (static_cast<MessageType>(r.type)) {
    case MessageType::kVision2010: return parse(m_->legacy, r, source);
    case MessageType::kRefbox2013: return parse(m_->referee, r, source);
    case MessageType::kVision2014: return parse(m_->vision, r, source);
    case MessageType::kVisionTracker2020: return parse(m_->tracker, r, source);
    default: return DecodedMessage(std::monostate{});
  }
}

}  // namespace skillscope::log
