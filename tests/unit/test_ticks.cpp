/// @file test_ticks.cpp
/// @brief Tick and label arithmetic against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "figure/ticks.hpp"

namespace loci {
namespace {

TEST(Ticks, NiceStepsAreOneTwoTwoAndAHalfOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(niceStep(360, 6), 100);  // 60 a tick is not nice: 100 (angles use angleTicks)
  EXPECT_DOUBLE_EQ(niceStep(3, 3), 1);
  EXPECT_DOUBLE_EQ(niceStep(1.2, 6), 0.2);
  EXPECT_DOUBLE_EQ(niceStep(14, 6), 2.5);
  EXPECT_DOUBLE_EQ(niceStep(2.6e16, 6), 5e15);
  EXPECT_DOUBLE_EQ(niceStep(0.03, 3), 0.01);
}

TEST(Ticks, AreTheMultiplesOfTheStepInTheRange) {
  EXPECT_EQ(ticks(0, 360, 60), (std::vector<double>{0, 60, 120, 180, 240, 300, 360}));
  EXPECT_EQ(ticks(-1.5, 1.5, 0.5), (std::vector<double>{-1.5, -1, -0.5, 0, 0.5, 1, 1.5}));
  EXPECT_EQ(ticks(15, 50, 10), (std::vector<double>{20, 30, 40, 50}));
  // −0 is written 0, and rounding at the ends keeps them.
  const std::vector<double> t = ticks(-0.3, 0.3, 0.1);
  ASSERT_EQ(t.size(), 7u);
  EXPECT_FALSE(std::signbit(t[3]));
}

TEST(Ticks, AngleAxesTickEverySixtyThirtyOrANiceStep) {
  EXPECT_EQ(angleTicks({0, 360}).size(), 7u);
  EXPECT_EQ(angleTicks({0, 120}), (std::vector<double>{0, 30, 60, 90, 120}));
  EXPECT_EQ(angleTicks({10, 40}), (std::vector<double>{10, 15, 20, 25, 30, 35, 40}));
}

TEST(Ticks, NumbersHaveATrueMinusSign) {
  EXPECT_EQ(formatNumber(-1.5), "−1.5");
  EXPECT_EQ(formatNumber(1.5), "1.5");
  EXPECT_EQ(formatNumber(-0.0), "0");
  EXPECT_EQ(formatNumber(-1e-310), "−1e-310");
  EXPECT_EQ(formatNumber(-400.16221, "%.4f"), "−400.1622");
  EXPECT_EQ(formatNumber(-0.01, "%.1f"), "0.0");  // what prints as zero has no sign
  EXPECT_EQ(formatNumber(-2e-5, "%.0e"), "−2e-05");
}

TEST(Ticks, SuperscriptsAreUnicodeDigits) {
  EXPECT_EQ(superscript(16), "¹⁶");
  EXPECT_EQ(superscript(-3), "⁻³");
  EXPECT_EQ(superscript(0), "⁰");
}

}  // namespace
}  // namespace loci
