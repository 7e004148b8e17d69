#include "bondsim/ipc/shape_check.h"

#include <charconv>

namespace bondsim::ipc {

namespace {

// shortest round-trip text of a time, independent of the locale
std::string seconds(double t) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, t).ptr;
  return std::string(text, end) + " s";
}

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

}  // namespace

std::optional<std::string> frameMismatch(const Hello& hello, const Frame& frame) {
  const std::size_t colours = hello.colourName.empty() ? 0 : 1;
  if (frame.colour.size() != colours) {
    return "frame at t = " + seconds(frame.time) + " has " +
           plural(frame.colour.size(), "colour value") + " but the hello named " +
           plural(colours, "colour channel");
  }
  if (frame.jointValues.size() == hello.jointNames.size()) return std::nullopt;
  return "frame at t = " + seconds(frame.time) + " has " +
         plural(frame.jointValues.size(), "joint value") + " but the hello named " +
         plural(hello.jointNames.size(), "joint");
}

std::optional<std::string> replyMismatch(const Hello& hello, const Reply& reply) {
  if (reply.probes.size() == hello.probeNames.size()) return std::nullopt;
  return "reply to t = " + seconds(reply.frameTime) + " has " +
         plural(reply.probes.size(), "probe point") + " but the hello named " +
         plural(hello.probeNames.size(), "probe");
}

}  // namespace bondsim::ipc
