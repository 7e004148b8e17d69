#include "bondsim/scene/values.h"

#include <clocale>
#include <string>

#include <gtest/gtest.h>

#include <cmath>

namespace bondsim::scene {
namespace {

TEST(Values, FormatNumberIsShortestAndExact) {
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(-2.0), "-2");
  EXPECT_EQ(formatNumber(-0.0), "0");
  EXPECT_EQ(formatNumber(1e-7), "1e-07");
  EXPECT_EQ(formatNumber(1234.5), "1234.5");
  for (double v : {0.132, 1.0 / 3.0, 6.02214076e23, -0.028}) {
    EXPECT_EQ(parseNumber(formatNumber(v)).value(), v);
  }
  EXPECT_EQ(formatVec3({1, 0.5, -3}), "1 0.5 -3");
}

TEST(Values, ParseNumberRejectsJunk) {
  EXPECT_EQ(parseNumber("+1.5").value(), 1.5);
  EXPECT_EQ(parseNumber("-2e3").value(), -2000.0);
  for (const char* bad : {"", "abc", "1,5", "1.5x", " 1", "nan", "inf", "1e999"}) {
    EXPECT_FALSE(parseNumber(bad).has_value()) << bad;
  }
  EXPECT_EQ(parseInteger("42").value(), 42);
  EXPECT_FALSE(parseInteger("4.2").has_value());
  EXPECT_FALSE(parseInteger("99999999999999999999").has_value());
}

TEST(Values, Lists) {
  const auto v = parseVec3("  1\t2\n 3 ");
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(*v, (Vec3{1, 2, 3}));
  EXPECT_FALSE(parseVec3("1 2").has_value());
  EXPECT_FALSE(parseVec3("1 2 3 4").has_value());
  EXPECT_EQ(parseNumberList("").value().size(), 0u);
  EXPECT_FALSE(parseNumberList("1 x").has_value());
}

TEST(Values, Colours) {
  const auto steel = parseColour("SteelBlue");
  ASSERT_TRUE(steel.has_value());
  EXPECT_NEAR(steel->r, 70 / 255.0, 1e-12);
  EXPECT_NEAR(steel->g, 130 / 255.0, 1e-12);
  EXPECT_NEAR(steel->b, 180 / 255.0, 1e-12);
  EXPECT_EQ(parseColour("0.2 0.4 1").value(), (Colour{0.2, 0.4, 1.0}));
  EXPECT_FALSE(parseColour("1.5 0 0").has_value());
  EXPECT_FALSE(parseColour("blurple").has_value());
  EXPECT_FALSE(parseColour("").has_value());
  EXPECT_EQ(colourNames().size(), 148u);
  EXPECT_TRUE(std::is_sorted(colourNames().begin(), colourNames().end()));
  for (const auto& name : colourNames()) EXPECT_TRUE(parseColour(name).has_value()) << name;
}

// numbers never follow the C locale: a German LC_NUMERIC would use ',' as decimal point
TEST(Values, UnitAxisNormalisesOrRefuses) {
  const auto a = unitAxis({3.0, 0.0, -4.0});  // a 3-4-5 triangle
  ASSERT_TRUE(a.has_value());
  EXPECT_DOUBLE_EQ(a->x, 0.6);
  EXPECT_DOUBLE_EQ(a->y, 0.0);
  EXPECT_DOUBLE_EQ(a->z, -0.8);
  // huge components: the length is found without overflow
  const auto big = unitAxis({1e300, 1e300, 0.0});
  ASSERT_TRUE(big.has_value());
  EXPECT_DOUBLE_EQ(big->x, 1.0 / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(big->y, 1.0 / std::sqrt(2.0));
  // too short to trust, and not finite
  EXPECT_FALSE(unitAxis({1e-200, 0.0, 0.0}).has_value());
  EXPECT_FALSE(unitAxis({0.0, 0.0, 0.0}).has_value());
  EXPECT_FALSE(unitAxis({INFINITY, 0.0, 0.0}).has_value());
  EXPECT_TRUE(unitAxis({kMinAxisLength, 0.0, 0.0}).has_value());
}

TEST(Values, IndependentOfGermanLocale) {
  const char* old = std::setlocale(LC_NUMERIC, nullptr);
  const std::string saved = old ? old : "C";
  if (!std::setlocale(LC_NUMERIC, "de_DE.UTF-8") && !std::setlocale(LC_NUMERIC, "de_DE")) {
    GTEST_SKIP() << "no German locale installed";
  }
  EXPECT_EQ(formatNumber(0.5), "0.5");
  EXPECT_EQ(parseNumber("0.5").value(), 0.5);
  EXPECT_FALSE(parseNumber("0,5").has_value());
  std::setlocale(LC_NUMERIC, saved.c_str());
}

}  // namespace
}  // namespace bondsim::scene
