// the wire codec: exact layout, round trips of every message type, and every rejection message
#include <gtest/gtest.h>

#include <initializer_list>
#include <limits>

#include "bondsim/ipc/codec.h"

namespace bondsim::ipc {
namespace {

std::vector<std::byte> bytesOf(std::initializer_list<int> values) {
  std::vector<std::byte> out;
  for (const int v : values) out.push_back(static_cast<std::byte>(v));
  return out;
}

// the rejection text, or "<decoded>" if the bytes were accepted
std::string rejection(const std::vector<std::byte>& bytes) {
  const DecodeResult result = decode(bytes);
  if (const auto* error = std::get_if<DecodeError>(&result)) return error->message;
  return "<decoded>";
}

Message roundTrip(const Message& message) {
  const DecodeResult result = decode(encode(message));
  if (const auto* error = std::get_if<DecodeError>(&result)) {
    ADD_FAILURE() << "round trip rejected: " << error->message;
    return Bye{};
  }
  return std::get<Message>(result);
}

// frame{time 1, values {2}}: the smallest frame with a value, used as a template below
std::vector<std::byte> smallFrame() {
  return encode(Frame{1.0, {2.0}, {}});
}

TEST(Codec, FrameHasTheDocumentedLittleEndianLayout) {
  const auto expected = bytesOf({'B',  'S',  'I',  'M',  0x02, 0x00, 0x03, 0x00, 0x18, 0x00, 0x00,
                                 0x00,                                            // header
                                 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F,  // time 1.0
                                 0x01, 0x00, 0x00, 0x00,                          // one value
                                 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40,  // 2.0
                                 0x00, 0x00, 0x00, 0x00});                        // no colour value
  EXPECT_EQ(smallFrame(), expected);
}

TEST(Codec, HelloHasTheDocumentedLittleEndianLayout) {
  Hello hello{"m", 7, {"a"}, {}, "", "", 0.0, 0.0};
  const auto expected = bytesOf({'B',  'S',  'I',  'M',  0x02, 0x00, 0x01, 0x00, 38, 0x00, 0x00,
                                 0x00,                    // header, 38 payload bytes
                                 0x01, 0x00, 'm',         // model name
                                 0x07, 0x00, 0x00, 0x00,  // pid
                                 0x01, 0x00, 0x00, 0x00, 0x01, 0x00, 'a',  // one joint
                                 0x00, 0x00, 0x00, 0x00,                   // no probes
                                 0x00, 0x00, 0x00, 0x00,                   // no colour channel
                                 0,    0,    0,    0,    0,    0,    0,    0,    0,  0,    0,
                                 0,    0,    0,    0,    0});  // range 0, 0
  EXPECT_EQ(encode(hello), expected);
}

TEST(Codec, EveryMessageTypeRoundTrips) {
  const Hello hello{
      "robotino", 4242, {"base/wheel0", "base/wheel1", "arm/lift"}, {"tcp", "cam"}, "", "",
      0.0,        0.0};
  const BindingReport report{false, {"unknown joint 'base/wheel9'"}, {"joint 'x' is never driven"}};
  const Frame frame{12.5, {0.0, -1.5, std::numeric_limits<double>::max(), 1e-310}, {}};
  const Reply reply{12.5, {{1.0, 2.0, 3.0}, {-0.25, 0.0, 1e9}}};
  EXPECT_EQ(roundTrip(hello), Message(hello));
  EXPECT_EQ(roundTrip(report), Message(report));
  EXPECT_EQ(roundTrip(frame), Message(frame));
  EXPECT_EQ(roundTrip(reply), Message(reply));
  EXPECT_EQ(roundTrip(Bye{}), Message(Bye{}));
  EXPECT_EQ(roundTrip(Hello{}), Message(Hello{}));
  EXPECT_EQ(roundTrip(BindingReport{true, {}, {}}), Message(BindingReport{true, {}, {}}));
  EXPECT_EQ(roundTrip(Frame{}), Message(Frame{}));
  EXPECT_EQ(roundTrip(Reply{}), Message(Reply{}));
}

TEST(Codec, LimitsAreInclusive) {
  Hello hello;
  hello.modelName = std::string(kMaxStringBytes, 'x');
  hello.jointNames.assign(kMaxListCount, "j");
  EXPECT_EQ(roundTrip(hello), Message(hello));
  Frame frame{0.0, std::vector<double>(kMaxListCount, 0.5), {}};
  EXPECT_EQ(roundTrip(frame), Message(frame));
}

TEST(Codec, MessageTypesAndNames) {
  EXPECT_EQ(typeOf(Hello{}), MessageType::Hello);
  EXPECT_EQ(typeOf(Bye{}), MessageType::Bye);
  EXPECT_EQ(typeName(MessageType::BindingReport), "binding report");
  EXPECT_EQ(typeName(static_cast<MessageType>(77)), "unknown");
}

TEST(Codec, RejectsTooShortAndTooLong) {
  EXPECT_EQ(rejection({}), "message too short: 0 bytes, a header needs 12");
  EXPECT_EQ(rejection(bytesOf({'B', 'S', 'I', 'M', 1})),
            "message too short: 5 bytes, a header needs 12");
  std::vector<std::byte> huge = encode(Bye{});
  huge.resize(kMaxMessageBytes + 1);
  EXPECT_EQ(rejection(huge), "message too long: 65537 bytes, the limit is 65536");
}

TEST(Codec, RejectsBadMagic) {
  auto bytes = encode(Bye{});
  bytes[0] = std::byte{'X'};
  EXPECT_EQ(rejection(bytes), "bad magic 0x4D495358, expected 0x4D495342 (\"BSIM\")");
}

TEST(Codec, RejectsStaleAndNewerVersions) {
  auto bytes = encode(Bye{});
  bytes[4] = std::byte{1};
  EXPECT_EQ(rejection(bytes), "stale protocol version 1, this build speaks version 2");
  bytes[4] = std::byte{3};
  EXPECT_EQ(rejection(bytes), "newer protocol version 3, this build speaks version 2");
}

TEST(Codec, Version2CarriesTheTraceColourChannel) {
  Hello hello{"robotino", 7, {"a"}, {"p"}, "Pipe.err", "m", 0.0, 0.05};
  EXPECT_EQ(roundTrip(hello), Message(hello));
  Frame frame{0.5, {1.0}, {0.0125}};
  EXPECT_EQ(roundTrip(frame), Message(frame));
  // a frame's colour list holds at most kMaxListCount values, like its joint values
  auto bytes = encode(Frame{0.5, {}, {1.0}});
  EXPECT_EQ(bytes.size(), kHeaderBytes + 8 + 4 + 4 + 8);
}

TEST(Codec, PeekHeaderReadsTheVersionOfAnyRelease) {
  auto bytes = encode(Hello{});
  bytes[4] = std::byte{1};
  const auto header = peekHeader(bytes);
  ASSERT_TRUE(header.has_value());
  EXPECT_EQ(header->version, 1);
  EXPECT_EQ(header->type, static_cast<std::uint16_t>(MessageType::Hello));
  bytes[0] = std::byte{'X'};
  EXPECT_FALSE(peekHeader(bytes).has_value());
  EXPECT_FALSE(peekHeader(std::vector<std::byte>(5)).has_value());
}

TEST(Codec, RefusalCarriesThePeersVersion) {
  const BindingReport report{false, {"too old"}, {}};
  auto bytes = encodeRefusal(report, 1);
  EXPECT_EQ(peekHeader(bytes)->version, 1);
  EXPECT_EQ(rejection(bytes), "stale protocol version 1, this build speaks version 2");
  // apart from the version it is the ordinary report, which version 1 lays out the same way
  bytes[4] = std::byte{2};
  EXPECT_EQ(std::get<Message>(decode(bytes)), Message(report));
}

TEST(Codec, RejectsUnknownTypes) {
  auto bytes = encode(Bye{});
  bytes[6] = std::byte{9};
  EXPECT_EQ(rejection(bytes), "unknown message type 9");
  bytes[6] = std::byte{0};
  EXPECT_EQ(rejection(bytes), "unknown message type 0");
  bytes[6] = std::byte{5};
  bytes[7] = std::byte{1};
  EXPECT_EQ(rejection(bytes), "unknown message type 261");
}

TEST(Codec, RejectsWrongSize) {
  auto longer = smallFrame();
  longer.push_back(std::byte{0});
  EXPECT_EQ(rejection(longer), "payload length field says 24 bytes but 25 follow the header");
  auto shorter = smallFrame();
  shorter.resize(shorter.size() - 3);
  EXPECT_EQ(rejection(shorter), "payload length field says 24 bytes but 21 follow the header");
}

TEST(Codec, RejectsTruncatedPayloadWithConsistentHeader) {
  auto frame = smallFrame();
  frame.resize(frame.size() - 12);  // the joint value and the colour count cut off
  frame[8] = std::byte{12};         // claim the 12 bytes that are left
  EXPECT_EQ(rejection(frame),
            "truncated frame payload: joint value count 1 needs at least 8 bytes at offset 12 but "
            "only 0 remain");
  // hello whose model name claims 5 bytes but carries 2
  const auto hello = bytesOf({'B', 'S', 'I', 'M', 2, 0, 1, 0, 4, 0, 0, 0, 5, 0, 'a', 'b'});
  EXPECT_EQ(rejection(hello),
            "truncated hello payload: needs 5 bytes at offset 2 but only 2 remain");
  // reply cut in the middle of its time field
  const auto reply = bytesOf({'B', 'S', 'I', 'M', 2, 0, 4, 0, 3, 0, 0, 0, 1, 2, 3});
  EXPECT_EQ(rejection(reply),
            "truncated reply payload: needs 8 bytes at offset 0 but only 3 remain");
}

TEST(Codec, RejectsTrailingBytes) {
  const auto bye = bytesOf({'B', 'S', 'I', 'M', 2, 0, 5, 0, 2, 0, 0, 0, 0, 0});
  EXPECT_EQ(rejection(bye), "bye payload has 2 unexpected trailing bytes");
}

TEST(Codec, RejectsBadFieldValues) {
  const auto report =
      bytesOf({'B', 'S', 'I', 'M', 2, 0, 2, 0, 9, 0, 0, 0, 7, 0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_EQ(rejection(report), "binding report ok flag must be 0 or 1, got 7");
  auto frame = smallFrame();
  frame[20] = std::byte{0x88};  // count 5000 = 0x1388
  frame[21] = std::byte{0x13};
  EXPECT_EQ(rejection(frame), "frame joint value count 5000 exceeds the limit of 1024");
  // hello model name of 600 (0x258) bytes
  const auto hello = bytesOf({'B', 'S', 'I', 'M', 2, 0, 1, 0, 2, 0, 0, 0, 0x58, 0x02});
  EXPECT_EQ(rejection(hello), "hello model name is 600 bytes, the limit is 512");
}

TEST(Codec, EncodeRefusesMessagesPastTheLimits) {
  Hello longName;
  longName.modelName = std::string(kMaxStringBytes + 1, 'x');
  try {
    encode(longName);
    FAIL() << "expected ProtocolError";
  } catch (const ProtocolError& e) {
    EXPECT_STREQ(e.what(), "hello model name is 513 bytes, the limit is 512");
  }
  Hello longJoint;
  longJoint.jointNames = {"a", "b", "c", std::string(600, 'j')};
  try {
    encode(longJoint);
    FAIL() << "expected ProtocolError";
  } catch (const ProtocolError& e) {
    EXPECT_STREQ(e.what(), "hello joint name 3 is 600 bytes, the limit is 512");
  }
  try {
    encode(Frame{0.0, std::vector<double>(kMaxListCount + 1, 0.0), {}});
    FAIL() << "expected ProtocolError";
  } catch (const ProtocolError& e) {
    EXPECT_STREQ(e.what(), "frame joint value count 1025 exceeds the limit of 1024");
  }
  Hello bulky;
  bulky.jointNames.assign(kMaxListCount, std::string(100, 'n'));
  try {
    encode(bulky);
    FAIL() << "expected ProtocolError";
  } catch (const ProtocolError& e) {
    EXPECT_STREQ(e.what(), "encoded hello is 104494 bytes, the limit is 65536");
  }
}

}  // namespace
}  // namespace bondsim::ipc
