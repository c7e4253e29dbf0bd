/// @file test_axes_box.cpp
/// @brief The 3D plots' axes box (render/axes_box.hpp): the ticks an axis of a given length on
/// the screen can show, thinned or dropped when it is seen end-on (issue 21, item 3).
#include "render/axes_box.hpp"

#include <gtest/gtest.h>

namespace loci {
namespace {

double tenPixelsAChar(const std::string& s) {
  // Characters, not bytes: the minus sign is three bytes of UTF-8.
  double n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return 10 * n;
}

TEST(AxesBox, AnAxisLongEnoughKeepsChooseTicksChoice) {
  const AxisTicks t = fittingTicks(0, 360, 430, true, tenPixelsAChar, 10);
  EXPECT_EQ(t.step, 60);
  EXPECT_EQ(t.values.size(), 7u);
}

TEST(AxesBox, AForeshortenedAxisShowsItsEndsThenNothing) {
  // 50 pixels over [210, 690]: no nice step leaves two labels 30 pixels wide room, the ends do
  // (30 + 10 ≤ 50); at 30 pixels not even they.
  AxisTicks t = fittingTicks(210, 690, 50, false, tenPixelsAChar, 10);
  EXPECT_EQ(t.values, (std::vector<double>{210, 690}));
  EXPECT_EQ(t.labels, (std::vector<std::string>{"210", "690"}));
  t = fittingTicks(210, 690, 30, false, tenPixelsAChar, 10);
  EXPECT_TRUE(t.values.empty());
  EXPECT_TRUE(t.labels.empty());
  // Seen end-on: 2 pixels.
  EXPECT_TRUE(fittingTicks(0, 360, 2, true, tenPixelsAChar, 10).values.empty());
}

TEST(AxesBox, GivenTicksAreThinnedFromZero) {
  // −4 … 4 by 1 (a colour bar's) on 100 pixels: 12.5 pixels apart, labels up to 20 wide and a
  // gap of 5 need 25: every second, counted from 0.
  const AxisTicks given = ticksWithStep(-4, 4, 1);
  AxisTicks t = fittingTicks(-4, 4, 100, false, tenPixelsAChar, 5, given);
  EXPECT_EQ(t.values, (std::vector<double>{-4, -2, 0, 2, 4}));
  EXPECT_EQ(t.step, 2);
  t = fittingTicks(-4, 4, 400, false, tenPixelsAChar, 5, given);
  EXPECT_EQ(t.values.size(), 9u);
}

TEST(AxesBox, TheEdgesLabelledAreTheOnesNearTheViewer) {
  AxesBox box;
  box.axes[0].range = {0, 360};
  box.axes[1].range = {-90, 90};
  box.axes[2].range = {10, 20};
  box.view = Vec3(0.5, -0.7, 0.5);  // from +x, −y, above
  BoxEdges e = boxEdges(box);
  EXPECT_EQ(e.nearEnd, (std::array<double, 3>{360, -90, 20}));
  EXPECT_EQ(e.bottom, 10);
  box.view = Vec3(-0.5, 0.7, -0.5);  // from below: the floor is the box's top
  e = boxEdges(box);
  EXPECT_EQ(e.nearEnd, (std::array<double, 3>{0, 90, 10}));
  EXPECT_EQ(e.bottom, 20);
}

}  // namespace
}  // namespace loci
