#include <cstdio>
#include <string>

#include "bondsim/ipc/codec.h"
#include "wire_reader.h"

namespace bondsim::ipc {

namespace {

using detail::WireFormatError;
using detail::WireReader;

Message readHello(WireReader& r) {
  Hello m;
  m.modelName = r.string("model name");
  m.pid = r.i32();
  m.jointNames = r.stringList("joint name");
  m.probeNames = r.stringList("probe name");
  m.colourName = r.string("colour name");
  m.colourUnits = r.string("colour units");
  m.colourMin = r.f64();
  m.colourMax = r.f64();
  return m;
}

Message readBindingReport(WireReader& r) {
  BindingReport m;
  const std::uint8_t ok = r.u8();
  if (ok > 1) {
    throw WireFormatError("binding report ok flag must be 0 or 1, got " + std::to_string(ok));
  }
  m.ok = ok == 1;
  m.errors = r.stringList("error");
  m.warnings = r.stringList("warning");
  return m;
}

Message readFrame(WireReader& r) {
  Frame m;
  m.time = r.f64();
  const std::size_t n = r.count("joint value", 8);
  m.jointValues.reserve(n);
  for (std::size_t i = 0; i < n; ++i) m.jointValues.push_back(r.f64());
  const std::size_t c = r.count("colour value", 8);
  m.colour.reserve(c);
  for (std::size_t i = 0; i < c; ++i) m.colour.push_back(r.f64());
  return m;
}

Message readReply(WireReader& r) {
  Reply m;
  m.frameTime = r.f64();
  const std::size_t n = r.count("probe", 24);
  m.probes.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    ProbePoint p;
    p.x = r.f64();
    p.y = r.f64();
    p.z = r.f64();
    m.probes.push_back(p);
  }
  return m;
}

std::string hex32(std::uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08X", static_cast<unsigned>(value));
  return text;
}

Message readMessage(std::span<const std::byte> bytes) {
  if (bytes.size() < kHeaderBytes) {
    throw WireFormatError("message too short: " + std::to_string(bytes.size()) +
                          " bytes, a header needs " + std::to_string(kHeaderBytes));
  }
  if (bytes.size() > kMaxMessageBytes) {
    throw WireFormatError("message too long: " + std::to_string(bytes.size()) +
                          " bytes, the limit is " + std::to_string(kMaxMessageBytes));
  }
  WireReader header(bytes.first(kHeaderBytes), "header");
  const std::uint32_t magic = header.u32();
  const std::uint16_t version = header.u16();
  const std::uint16_t type = header.u16();
  const std::uint32_t payloadLength = header.u32();
  if (magic != kProtocolMagic) {
    throw WireFormatError("bad magic " + hex32(magic) + ", expected " + hex32(kProtocolMagic) +
                          " (\"BSIM\")");
  }
  if (version != kProtocolVersion) {
    const char* age = version < kProtocolVersion ? "stale" : "newer";
    throw WireFormatError(std::string(age) + " protocol version " + std::to_string(version) +
                          ", this build speaks version " + std::to_string(kProtocolVersion));
  }
  const auto kind = static_cast<MessageType>(type);
  if (typeName(kind) == "unknown") {
    throw WireFormatError("unknown message type " + std::to_string(type));
  }
  const std::size_t after = bytes.size() - kHeaderBytes;
  if (payloadLength != after) {
    throw WireFormatError("payload length field says " + std::to_string(payloadLength) +
                          " bytes but " + std::to_string(after) + " follow the header");
  }
  WireReader r(bytes.subspan(kHeaderBytes), typeName(kind));
  Message message;
  switch (kind) {
    case MessageType::Hello:
      message = readHello(r);
      break;
    case MessageType::BindingReport:
      message = readBindingReport(r);
      break;
    case MessageType::Frame:
      message = readFrame(r);
      break;
    case MessageType::Reply:
      message = readReply(r);
      break;
    case MessageType::Bye:
      message = Bye{};
      break;
  }
  r.expectEnd();
  return message;
}

}  // namespace

std::optional<HeaderFields> peekHeader(std::span<const std::byte> bytes) {
  if (bytes.size() < kHeaderBytes) return std::nullopt;
  WireReader header(bytes.first(kHeaderBytes), "header");
  if (header.u32() != kProtocolMagic) return std::nullopt;
  HeaderFields fields;
  fields.version = header.u16();
  fields.type = header.u16();
  return fields;
}

DecodeResult decode(std::span<const std::byte> bytes) {
  try {
    return readMessage(bytes);
  } catch (const WireFormatError& e) {
    return DecodeError{e.what()};
  }
}

}  // namespace bondsim::ipc
