// frames and replies must match the joint and probe counts announced in the hello
#include <gtest/gtest.h>

#include <clocale>

#include "bondsim/ipc/shape_check.h"

namespace bondsim::ipc {
namespace {

const Hello kHello{"m", 1, {"a", "b"}, {"p"}, "", "", 0.0, 0.0};

TEST(ShapeCheck, MatchingMessagesPass) {
  EXPECT_EQ(frameMismatch(kHello, Frame{0.5, {1.0, 2.0}, {}}), std::nullopt);
  EXPECT_EQ(replyMismatch(kHello, Reply{0.5, {{1.0, 2.0, 3.0}}}), std::nullopt);
}

TEST(ShapeCheck, MismatchesAreNamedWithTimeAndCounts) {
  EXPECT_EQ(frameMismatch(kHello, Frame{0.25, {1.0}, {}}),
            "frame at t = 0.25 s has 1 joint value but the hello named 2 joints");
  EXPECT_EQ(replyMismatch(kHello, Reply{1.5, {}}),
            "reply to t = 1.5 s has 0 probe points but the hello named 1 probe");
}

TEST(ShapeCheck, TimesIgnoreTheLocale) {
  if (std::setlocale(LC_NUMERIC, "de_DE.UTF-8") == nullptr) GTEST_SKIP() << "no German locale";
  const auto text = frameMismatch(kHello, Frame{0.25, {}, {}});
  std::setlocale(LC_NUMERIC, "C");
  EXPECT_EQ(text, "frame at t = 0.25 s has 0 joint values but the hello named 2 joints");
}

}  // namespace
}  // namespace bondsim::ipc
