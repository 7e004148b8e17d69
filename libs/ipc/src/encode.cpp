#include <string>
#include <type_traits>

#include "bondsim/ipc/codec.h"
#include "wire_writer.h"

namespace bondsim::ipc {

ProtocolError::ProtocolError(const std::string& message) : std::runtime_error(message) {}

namespace {

using detail::WireWriter;

void writePayload(WireWriter& w, const Hello& m) {
  w.string(m.modelName, "hello model name");
  w.i32(m.pid);
  w.stringList(m.jointNames, "hello joint name");
  w.stringList(m.probeNames, "hello probe name");
  w.string(m.colourName, "hello colour name");
  w.string(m.colourUnits, "hello colour units");
  w.f64(m.colourMin);
  w.f64(m.colourMax);
}

void writePayload(WireWriter& w, const BindingReport& m) {
  w.u8(m.ok ? 1 : 0);
  w.stringList(m.errors, "binding report error");
  w.stringList(m.warnings, "binding report warning");
}

void writePayload(WireWriter& w, const Frame& m) {
  w.f64(m.time);
  w.count(m.jointValues.size(), "frame joint value");
  for (const double v : m.jointValues) w.f64(v);
  w.count(m.colour.size(), "frame colour value");
  for (const double v : m.colour) w.f64(v);
}

void writePayload(WireWriter& w, const Reply& m) {
  w.f64(m.frameTime);
  w.count(m.probes.size(), "reply probe");
  for (const ProbePoint& p : m.probes) {
    w.f64(p.x);
    w.f64(p.y);
    w.f64(p.z);
  }
}

void writePayload(WireWriter&, const Bye&) {}

}  // namespace

std::vector<std::byte> encode(const Message& message) {
  std::vector<std::byte> out;
  out.reserve(64);
  WireWriter w(out);
  // header; the payload length is patched in once known
  w.u32(kProtocolMagic);
  w.u16(kProtocolVersion);
  w.u16(static_cast<std::uint16_t>(typeOf(message)));
  w.u32(0);
  std::visit([&w](const auto& m) { writePayload(w, m); }, message);
  if (out.size() > kMaxMessageBytes) {
    throw ProtocolError("encoded " + std::string(typeName(typeOf(message))) + " is " +
                        std::to_string(out.size()) + " bytes, the limit is " +
                        std::to_string(kMaxMessageBytes));
  }
  w.patchU32(8, static_cast<std::uint32_t>(out.size() - kHeaderBytes));
  return out;
}

std::vector<std::byte> encodeRefusal(const BindingReport& report, std::uint16_t version) {
  std::vector<std::byte> out = encode(report);
  // the version field sits after the four magic bytes, little-endian
  out[4] = static_cast<std::byte>(version & 0xFFu);
  out[5] = static_cast<std::byte>(version >> 8);
  return out;
}

}  // namespace bondsim::ipc
