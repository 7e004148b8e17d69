#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "bondsim/ipc/message.h"

namespace bondsim::ipc {

/// Thrown by encode() when a message breaks a protocol limit (string, list or total size).
class ProtocolError : public std::runtime_error {
 public:
  /// builds the error from a complete, human-readable message
  explicit ProtocolError(const std::string& message);
};

/// Why a byte sequence is not a valid message.
struct DecodeError {
  std::string message;  ///< human-readable reason, e.g. "unknown message type 9"
};

/// Either the decoded message or the reason it was rejected.
using DecodeResult = std::variant<Message, DecodeError>;

/// Serialises a message to the little-endian layout of docs/formats/ipc-protocol.md.
/// Throws ProtocolError if a string, list or the whole message exceeds its limit.
std::vector<std::byte> encode(const Message& message);

/// Parses one whole message; any malformed input yields a DecodeError, never a crash.
DecodeResult decode(std::span<const std::byte> bytes);

/// The header of a message with the right magic, whatever its version; nullopt when `bytes` is
/// shorter than a header or the magic is not "BSIM".
struct HeaderFields {
  std::uint16_t version = 0;  ///< the sender's protocol version
  std::uint16_t type = 0;     ///< its MessageType value
};
/// Reads the version and type of a message without checking the rest (see HeaderFields).
std::optional<HeaderFields> peekHeader(std::span<const std::byte> bytes);

/// A binding report with `version` in its header instead of kProtocolVersion: the refusal a
/// peer of another version can read (the report's layout is the same in versions 1 and 2).
std::vector<std::byte> encodeRefusal(const BindingReport& report, std::uint16_t version);

}  // namespace bondsim::ipc
