// numbers are parsed and printed the same whatever LC_NUMERIC says
#include <gtest/gtest.h>

#include <string>

#include "bondsim/expr/parser.h"
#include "bondsim/expr/printer.h"
#include "comma_locale.h"

namespace bondsim::expr {
namespace {

using test_support::CommaLocale;

void expectLocaleFreeNumbers() {
  EXPECT_EQ(parse("1.5").value(), 1.5);
  EXPECT_EQ(parse("2.5E+3").value(), 2500.0);
  EXPECT_EQ(toString(parse("0.25 + 1e-6*x")), "0.25 + 1e-06*x");
  EXPECT_EQ(formatNumber(-1234.5), "-1234.5");
  // a decimal comma is never a number: it separates function arguments
  EXPECT_THROW(parse("1,5"), ParseError);
}

TEST(Locale, ClassicLocale) {
  expectLocaleFreeNumbers();
}

TEST(Locale, DecimalCommaLocale) {
  CommaLocale comma;
  if (!comma.active()) GTEST_SKIP() << "no de_DE or fr_FR locale, and localedef could not make one";
  ASSERT_STREQ(std::localeconv()->decimal_point, ",");
  expectLocaleFreeNumbers();
}

}  // namespace
}  // namespace bondsim::expr
