/// @file test_axes_box.cpp
/// @brief The 3D plots' axes box (render/axes_box.hpp): the ticks an axis of a given length on
/// the screen can show, thinned or dropped when it is seen end-on (issue 21, item 3).
#include "render/axes_box.hpp"

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>

#include "render/offscreen_window.hpp"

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

namespace loci {
namespace {

/// The box of an isosurface panel over [0°, 360°]³, seen from `azimuth`, `elevation` (degrees)
/// in a 600 × 600 window: every text the box places, as placed.
std::vector<PlacedLabel> placedFrom(OffscreenWindow& window, double azimuth, double elevation) {
  window.clear();
  window.resize(600, 600);
  vtkNew<vtkRenderer> r;
  window.window()->AddRenderer(r);
  AxesBox box;
  for (int k = 0; k < 3; ++k) {
    box.axes[k].range = {0, 360};
    box.axes[k].title = "θ_{" + std::to_string(k + 1) + "} (deg)";
  }
  box.world = [](const Vec3& q) { return q; };
  const double a = azimuth * M_PI / 180, e = elevation * M_PI / 180;
  box.view = Vec3(std::sin(a) * std::cos(e), -std::cos(a) * std::cos(e), std::sin(e));
  vtkCamera* camera = r->GetActiveCamera();
  camera->SetFocalPoint(180, 180, 180);
  const Vec3 eye = Vec3(180, 180, 180) + 2000 * box.view;
  camera->SetPosition(eye.data());
  camera->SetViewUp(0, 0, 1);
  const std::array<double, 6> bounds = axesBoxBounds(box);
  r->ResetCamera(bounds.data());
  r->ResetCamera(bounds.data());
  camera->Zoom(1.1);
  const std::vector<PlacedLabel> placed = addAxesBox(r, box, FigureStyle{});
  window.render();
  return placed;
}

TEST(AxesBox, SeenEndOnNoLabelOrTitlePrintsOverAnother) {
  OffscreenWindow window;
  for (const auto& [azimuth, elevation] :
       std::vector<std::pair<double, double>>{{0, 85}, {90, 85}, {0, -85}, {90, -85}, {37.5, 28}}) {
    const std::vector<PlacedLabel> placed = placedFrom(window, azimuth, elevation);
    int titles = 0;
    for (std::size_t a = 0; a < placed.size(); ++a) {
      titles += placed[a].title;
      for (std::size_t b = a + 1; b < placed.size(); ++b) {
        const auto& p = placed[a].rect;
        const auto& q = placed[b].rect;
        const bool meet = std::min(p[2], q[2]) - std::max(p[0], q[0]) > 0.5 &&
                          std::min(p[3], q[3]) - std::max(p[1], q[1]) > 0.5;
        EXPECT_FALSE(meet) << "azimuth " << azimuth << ", elevation " << elevation << ": '"
                           << placed[a].text << "' over '" << placed[b].text << "'";
      }
    }
    EXPECT_EQ(titles, 3) << "azimuth " << azimuth << ", elevation " << elevation;
    // The two axes seen across keep their labels (0 to 360): more than the ends of each.
    EXPECT_GE(static_cast<int>(placed.size()) - titles, 6)
        << "azimuth " << azimuth << ", elevation " << elevation;
  }
}

}  // namespace
}  // namespace loci
