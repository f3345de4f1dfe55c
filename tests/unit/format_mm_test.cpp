// format_mm: lengths in messages as a person would type them, never std::to_string's six
// decimals, and small or non-finite values still legible.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "interlock/format_mm.h"

namespace interlock {
namespace {

TEST(FormatMm, DropsTrailingZerosAndRoundsToAThousandth) {
  EXPECT_EQ(format_mm(5), "5");
  EXPECT_EQ(format_mm(170), "170");
  EXPECT_EQ(format_mm(0.2), "0.2");
  EXPECT_EQ(format_mm(26.105942), "26.106");
  EXPECT_EQ(format_mm(100.0004), "100");
  EXPECT_EQ(format_mm(-2.5), "-2.5");
  EXPECT_EQ(format_mm(1e6), "1000000");
  EXPECT_EQ(format_mm(0), "0");
  EXPECT_EQ(format_mm(-0.0001), "-0.0001");
  EXPECT_EQ(format_mm(-0.0004999), "-0.0005");
}

TEST(FormatMm, KeepsSmallAndNonFiniteValuesLegible) {
  EXPECT_EQ(format_mm(1.25e-4), "0.000125");
  EXPECT_EQ(format_mm(3e-9), "3e-09");
  EXPECT_EQ(format_mm(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_mm(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(format_mm(std::nan("")), "nan");
}

TEST(FormatMm, SizesJoinTheirThreeLengths) {
  EXPECT_EQ(format_size(Vec3{120.5, 80, 60.0001}), "120.5 x 80 x 60");
  EXPECT_EQ(format_size(std::array<double, 3>{250, 210, 220}), "250 x 210 x 220");
}

}  // namespace
}  // namespace interlock
