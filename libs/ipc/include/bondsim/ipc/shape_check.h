#pragma once

#include <optional>
#include <string>

#include "bondsim/ipc/message.h"

namespace bondsim::ipc {

/// Why `frame` does not fit the session opened by `hello` (its value count differs from the
/// hello's joint count, or it carries no colour value for the hello's colour channel, or one
/// without a channel), or nullopt if it fits.
std::optional<std::string> frameMismatch(const Hello& hello, const Frame& frame);

/// Why `reply` does not fit the session opened by `hello` (its probe count differs from the
/// hello's probe count), or nullopt if it fits.
std::optional<std::string> replyMismatch(const Hello& hello, const Reply& reply);

}  // namespace bondsim::ipc
