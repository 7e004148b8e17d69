// fuzz target: the protocol decoder of libs/ipc. Bytes either decode to a message that encodes
// back to exactly the same bytes, or are refused with a reason.
#include <algorithm>
#include <cstddef>
#include <span>
#include <variant>

#include "bondsim/ipc/codec.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using bondsim::fuzz::fuzzCheck;
  namespace ipc = bondsim::ipc;
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  const ipc::DecodeResult result = ipc::decode(bytes);
  if (const auto* error = std::get_if<ipc::DecodeError>(&result)) {
    fuzzCheck(!error->message.empty(), "a refused message has a reason");
    return 0;
  }
  const auto encoded = ipc::encode(std::get<ipc::Message>(result));
  fuzzCheck(encoded.size() == size && std::equal(encoded.begin(), encoded.end(), bytes.begin()),
            "a decoded message encodes to the same bytes");
  return 0;
}
