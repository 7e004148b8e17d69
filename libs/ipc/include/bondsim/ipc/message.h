#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace bondsim::ipc {

/// First four bytes of every message: 'B' 'S' 'I' 'M' (0x4D495342 read little-endian).
inline constexpr std::uint32_t kProtocolMagic = 0x4D495342u;
/// The protocol version this build writes and the only one it reads (2: the hello names a trace
/// colour channel and frames carry its value).
inline constexpr std::uint16_t kProtocolVersion = 2;
/// Size of the fixed header (magic, version, type, payload length), bytes.
inline constexpr std::size_t kHeaderBytes = 12;
/// Longest string (model, joint, probe name, error text), bytes of UTF-8.
inline constexpr std::size_t kMaxStringBytes = 512;
/// Most entries of any list (joints, probes, values, errors, warnings).
inline constexpr std::size_t kMaxListCount = 1024;
/// Largest whole message, header included, bytes.
inline constexpr std::size_t kMaxMessageBytes = 65536;

/// The message type field of the header.
enum class MessageType : std::uint16_t {
  Hello = 1,          ///< simulator -> viewer, first message
  BindingReport = 2,  ///< viewer -> simulator, answer to hello
  Frame = 3,          ///< simulator -> viewer, joint values at one time
  Reply = 4,          ///< viewer -> simulator, probe coordinates for one frame
  Bye = 5,            ///< either way, orderly end of the session
};

/// Simulator -> viewer: who is connecting and what it will drive and read.
struct Hello {
  std::string modelName;                ///< the bond-graph model's name
  std::int32_t pid = 0;                 ///< the simulator's process id, for dead-peer checks
  std::vector<std::string> jointNames;  ///< scene joint paths, in the order of Frame values
  std::vector<std::string> probeNames;  ///< probes wanted, in the order of Reply points
  std::string
      colourName;  ///< the trace colour channel (e.g. "Pipe.err"); "" when frames carry none
  std::string colourUnits;  ///< its units as text (e.g. "m"); may be empty
  double colourMin =
      0.0;  ///< colour map range, channel units; colourMin == colourMax: the values seen
  double colourMax = 0.0;  ///< upper end of the colour map range, channel units
  /// field-wise equality
  bool operator==(const Hello&) const = default;
};

/// Viewer -> simulator: whether the hello's names bind to the scene.
struct BindingReport {
  bool ok = false;                    ///< true when every joint and probe was found
  std::vector<std::string> errors;    ///< e.g. unknown joint or probe names
  std::vector<std::string> warnings;  ///< e.g. scene joints that no value drives
  /// field-wise equality
  bool operator==(const BindingReport&) const = default;
};

/// Simulator -> viewer: the joint values at one simulated time.
struct Frame {
  double time = 0.0;                ///< simulated time, s
  std::vector<double> jointValues;  ///< one per hello joint, rad or m by joint kind
  std::vector<double> colour;  ///< the trace colour value (hello colourName's units): one or none
  /// field-wise equality
  bool operator==(const Frame&) const = default;
};

/// One probe position in world coordinates.
struct ProbePoint {
  double x = 0.0;  ///< world x, m
  double y = 0.0;  ///< world y, m
  double z = 0.0;  ///< world z, m
  /// field-wise equality
  bool operator==(const ProbePoint&) const = default;
};

/// Viewer -> simulator: probe positions after posing the scene for one frame.
struct Reply {
  double frameTime = 0.0;          ///< the time of the frame answered, s
  std::vector<ProbePoint> probes;  ///< one per hello probe
  /// field-wise equality
  bool operator==(const Reply&) const = default;
};

/// Either way: the sender is closing the session.
struct Bye {
  /// all byes are equal
  bool operator==(const Bye&) const = default;
};

/// Any protocol message.
using Message = std::variant<Hello, BindingReport, Frame, Reply, Bye>;

/// The header type of a message.
MessageType typeOf(const Message& message);

/// Lowercase name of a message type ("hello", "binding report", ...), "unknown" otherwise.
std::string_view typeName(MessageType type);

}  // namespace bondsim::ipc
