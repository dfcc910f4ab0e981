#include "core/log/message_decoder.h"

#include <gtest/gtest.h>

#include "tests/support/messages.h"

namespace skillscope::log {
namespace {

RecordView view(std::int32_t type, const std::string& bytes, std::uint64_t offset = 123) {
  RecordView r;
  r.type = type;
  r.offset = offset;
  r.payload = std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                            bytes.size());
  return r;
}

TEST(MessageDecoder, DecodesEachPayloadTypeToItsMessage) {
  MessageDecoder dec;
  const std::string vision =
      testing::make_vision(testing::make_detection_frame(1, 2, 3.0)).SerializeAsString();
  auto v = dec.decode(view(4, vision), "f");
  ASSERT_TRUE(v.ok());
  ASSERT_TRUE(std::holds_alternative<const SSL_WrapperPacket*>(v.value()));
  EXPECT_EQ(std::get<const SSL_WrapperPacket*>(v.value())->detection().camera_id(), 1u);

  const std::string legacy = testing::make_legacy_geometry().SerializeAsString();
  auto l = dec.decode(view(2, legacy), "f");
  ASSERT_TRUE(l.ok());
  EXPECT_TRUE(
      std::holds_alternative<const RoboCup2014Legacy::Wrapper::SSL_WrapperPacket*>(l.value()));

  const std::string ref =
      testing::make_referee(1, Referee::NORMAL_FIRST_HALF, Referee::HALT, 0).SerializeAsString();
  auto r = dec.decode(view(3, ref), "f");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(std::get<const Referee*>(r.value())->command(), Referee::HALT);

  const std::string tr = testing::make_tracker("u", "s", 1, 2.0).SerializeAsString();
  auto t = dec.decode(view(5, tr), "f");
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(std::get<const TrackerWrapperPacket*>(t.value())->uuid(), "u");

  auto blank = dec.decode(view(0, ""), "f");
  ASSERT_TRUE(blank.ok());
  EXPECT_TRUE(std::holds_alternative<std::monostate>(blank.value()));
}

TEST(MessageDecoder, GarbagePayloadIsAnErrorNamingFileOffsetAndMessage) {
  MessageDecoder dec;
  auto v = dec.decode(view(4, "\xff\xff\xff\xff garbage", 4242), "game.log");
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.error().offset, 4242u);
  EXPECT_NE(v.error().to_string().find("game.log"), std::string::npos);
  EXPECT_NE(v.error().message.find("SSL_WrapperPacket"), std::string::npos);
}

TEST(MessageDecoder, MissingRequiredFieldIsNamed) {
  MessageDecoder dec;
  Referee r = testing::make_referee(1, Referee::NORMAL_FIRST_HALF, Referee::HALT, 0);
  r.clear_command_counter();
  auto d = dec.decode(view(3, r.SerializePartialAsString()), "f");
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("command_counter"), std::string::npos);
}

}  // namespace
}  // namespace skillscope::log
