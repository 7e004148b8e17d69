// files are written and read the same whatever LC_NUMERIC says
#include <gtest/gtest.h>

#include <clocale>

#include "bondsim/bondgraph/model_compare.h"
#include "bondsim/bondgraph/model_io.h"
#include "comma_locale.h"
#include "sample_model.h"

namespace bondsim::bondgraph {
namespace {

const char* const kDecimals =
    "<bondgraph version=\"1\" name=\"n\"><run end=\"2.5\" interval=\"1e-3\"/><document>"
    "<component name=\"U\" kind=\"SE\" x=\"1.25\" y=\"-0.5\"/></document></bondgraph>";

TEST(BondgraphLocale, DecimalCommaLocaleChangesNothing) {
  const std::string classic = writeModelString(testing::sampleModel());
  test_support::CommaLocale comma;
  if (!comma.active()) GTEST_SKIP() << "no de_DE or fr_FR locale, and localedef could not make one";
  ASSERT_STREQ(std::localeconv()->decimal_point, ",");
  // the same text is written, and it reads back to the same model
  EXPECT_EQ(writeModelString(testing::sampleModel()), classic);
  EXPECT_EQ(modelDifference(readModelString(classic, "sample.bgm"), testing::sampleModel()), "");
  const Model m = readModelString(kDecimals, "decimals.bgm");
  EXPECT_EQ(m.run.endTime, 2.5);
  EXPECT_EQ(m.run.outputInterval, 1e-3);
  EXPECT_EQ(m.root.components[0].placement.position, (Point{1.25, -0.5}));
  // a decimal comma is not a number, in any locale
  EXPECT_THROW(readModelString("<bondgraph version=\"1\" name=\"n\"><run end=\"2,5\"/><document/>"
                               "</bondgraph>",
                               "comma.bgm"),
               ModelError);
}

TEST(BondgraphLocale, ClassicLocaleReadsDecimalPoints) {
  const Model m = readModelString(kDecimals, "decimals.bgm");
  EXPECT_EQ(m.root.components[0].placement.position.x, 1.25);
}

}  // namespace
}  // namespace bondsim::bondgraph
