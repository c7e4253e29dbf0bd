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

TEST(Ticks, DecimalsWriteEveryMultipleOfTheStep) {
  EXPECT_EQ(decimalsFor(60), 0);
  EXPECT_EQ(decimalsFor(2.5), 1);
  EXPECT_EQ(decimalsFor(0.25), 2);
  EXPECT_EQ(decimalsFor(5e15), 0);
  EXPECT_EQ(decimalsFor(0.001), 3);
}

// Labels 10 pixels a character, a gap of 10 pixels.
double tenPixelsAChar(const std::string& s) {
  int chars = 0;
  for (unsigned char c : s) chars += (c & 0xC0) != 0x80;  // UTF-8 characters
  return 10.0 * chars;
}

TEST(Ticks, StepsAreChosenForTheSpaceTheLabelsNeed) {
  // 360° over 430 pixels: every 60° (7 ticks; 45° would be 9).
  AxisTicks t = chooseTicks(0, 360, 430, true, tenPixelsAChar, 10);
  EXPECT_EQ(t.step, 60);
  EXPECT_EQ(t.labels.front(), "0");
  EXPECT_EQ(t.labels.back(), "360");
  // 100° over 40 pixels: labels of 2-3 characters need 40 pixels apart: one step of 90°.
  t = chooseTicks(0, 100, 40, true, tenPixelsAChar, 10);
  EXPECT_EQ(t.step, 90);
  EXPECT_EQ(t.values, (std::vector<double>{0, 90}));
  // 1440° over 600 pixels: 360° steps, 5 ticks; labels "1440" fit.
  t = chooseTicks(0, 1440, 600, true, tenPixelsAChar, 10);
  EXPECT_EQ(t.step, 360);
  // Lengths 210-690 mm over 300 pixels: 100 mm (20 would give too many ticks; 50 too close).
  t = chooseTicks(210, 690, 300, false, tenPixelsAChar, 10);
  EXPECT_EQ(t.step, 100);
  EXPECT_EQ(t.labels.front(), "300");
  // One format per axis: every label of a 0.5 step has one decimal.
  t = chooseTicks(-1.5, 1.5, 600, false, tenPixelsAChar, 10);
  EXPECT_EQ(t.step, 0.5);
  EXPECT_EQ(t.labels,
            (std::vector<std::string>{"−1.5", "−1.0", "−0.5", "0.0", "0.5", "1.0", "1.5"}));
}

// Ranges no plane of the paper has, but a scene may: none hangs or asks for millions of labels.
TEST(Ticks, OddRangesGiveAFewTicksQuickly) {
  AxisTicks t = chooseTicks(1e17, 1.00000000000004e17, 400, true, tenPixelsAChar, 10);
  EXPECT_LE(t.values.size(), 7u);
  EXPECT_GE(t.values.size(), 1u);
  t = chooseTicks(0, 1e9, 400, true, tenPixelsAChar, 10);
  EXPECT_LE(t.values.size(), 7u);
  t = chooseTicks(5, 5, 400, false, tenPixelsAChar, 10);  // a constant: one tick
  EXPECT_EQ(t.values, std::vector<double>{5});
  EXPECT_DOUBLE_EQ(niceStep(0, 6), 1);
  EXPECT_TRUE(ticks(1e17, 1e17 + 1, 1).empty());  // below the numbers' resolution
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

// Issue 21, item 8: axes over one range share the coarsest step any of them chose.
TEST(SharedTicks, TheCoarsestStepOfARangeIsImposedOnAll) {
  SharedTicks shared;
  EXPECT_EQ(shared.choose(0, 360, 430, true, tenPixelsAChar, 10).step, 60);
  EXPECT_FALSE(shared.differ());
  EXPECT_EQ(shared.choose(0, 360, 200, true, tenPixelsAChar, 10).step, 90);
  EXPECT_EQ(shared.choose(0, 100, 400, true, tenPixelsAChar, 10).step, 15);  // another range
  EXPECT_TRUE(shared.differ());
  shared.impose();
  const AxisTicks wide = shared.choose(0, 360, 430, true, tenPixelsAChar, 10);
  EXPECT_EQ(wide.step, 90);
  EXPECT_EQ(wide.labels, (std::vector<std::string>{"0", "90", "180", "270", "360"}));
  EXPECT_EQ(shared.choose(0, 100, 400, true, tenPixelsAChar, 10).step, 15);
}

}  // namespace
}  // namespace loci
