// the words of a list-valued property (an ipc block's joints, probes, trace-range)
#include <gtest/gtest.h>

#include <bondsim/bondgraph/property_words.h>

namespace bondsim::bondgraph {
namespace {

TEST(PropertyWords, SplitsOnAnyWhitespaceAndKeepsTheOrder) {
  EXPECT_EQ(propertyWords("Robotino/Chassis  Wheel1\tWheel2\nWheel3"),
            (std::vector<std::string>{"Robotino/Chassis", "Wheel1", "Wheel2", "Wheel3"}));
  EXPECT_EQ(propertyWords("0 2e-06"), (std::vector<std::string>{"0", "2e-06"}));
}

TEST(PropertyWords, ABlankTextHasNoWords) {
  EXPECT_TRUE(propertyWords("").empty());
  EXPECT_TRUE(propertyWords(" \t\n ").empty());
}

}  // namespace
}  // namespace bondsim::bondgraph
