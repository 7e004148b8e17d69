// 10,000 random, truncated and mutated inputs: each is rejected with a reason or decodes to a
// message that re-encodes to exactly the same bytes; none may crash (run under asan too)
#include <gtest/gtest.h>

#include <random>

#include "bondsim/ipc/codec.h"

namespace bondsim::ipc {
namespace {

std::vector<Message> seeds() {
  return {Hello{"robotino", 99, {"a/b", "c"}, {"p"}, "", "", 0.0, 0.0},
          BindingReport{true, {"e1"}, {"w1", "w2"}}, Frame{3.25, {1.0, 2.0, 3.0}, {}},
          Reply{3.25, {{1.0, 2.0, 3.0}}}, Bye{}};
}

TEST(CodecFuzz, TenThousandBadFramesNeverCrash) {
  std::mt19937 rng(20261213u);
  const std::vector<Message> messages = seeds();
  std::uniform_int_distribution<int> byte(0, 255);
  int rejected = 0;
  int accepted = 0;
  for (int round = 0; round < 10000; ++round) {
    std::vector<std::byte> input;
    const auto valid = encode(messages[static_cast<std::size_t>(round) % messages.size()]);
    switch (round % 4) {
      case 0: {  // pure noise, sometimes behind a valid header prefix
        const int length = std::uniform_int_distribution<int>(0, 120)(rng);
        for (int i = 0; i < length; ++i) input.push_back(static_cast<std::byte>(byte(rng)));
        if (round % 8 == 0 && input.size() >= 8) std::copy_n(valid.begin(), 8, input.begin());
        break;
      }
      case 1: {  // a proper prefix of a valid message: always invalid
        const auto cut = std::uniform_int_distribution<std::size_t>(0, valid.size() - 1)(rng);
        input.assign(valid.begin(), valid.begin() + static_cast<long>(cut));
        break;
      }
      case 2: {  // a valid message with a few bytes changed
        input = valid;
        const int flips = std::uniform_int_distribution<int>(1, 4)(rng);
        for (int f = 0; f < flips; ++f) {
          const auto at = std::uniform_int_distribution<std::size_t>(0, input.size() - 1)(rng);
          input[at] = static_cast<std::byte>(byte(rng));
        }
        break;
      }
      default: {  // a valid header with a random payload length and random payload
        input.assign(valid.begin(), valid.begin() + kHeaderBytes);
        const int length = std::uniform_int_distribution<int>(0, 64)(rng);
        for (int i = 0; i < length; ++i) input.push_back(static_cast<std::byte>(byte(rng)));
        input[8] = static_cast<std::byte>(length);
        break;
      }
    }
    const DecodeResult result = decode(input);
    if (const auto* error = std::get_if<DecodeError>(&result)) {
      ASSERT_FALSE(error->message.empty());
      ++rejected;
      if (round % 4 == 1) continue;
    } else {
      ASSERT_NE(round % 4, 1) << "a truncated message was accepted in round " << round;
      ASSERT_EQ(encode(std::get<Message>(result)), input) << "round " << round;
      ++accepted;
    }
  }
  EXPECT_EQ(rejected + accepted, 10000);
  EXPECT_GT(rejected, 5000);
}

}  // namespace
}  // namespace bondsim::ipc
