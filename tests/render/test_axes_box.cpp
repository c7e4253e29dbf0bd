/// @file test_axes_box.cpp
/// @brief The 3D plots' axes box (render/axes_box.hpp): the ticks an axis of a given length on
/// the screen can show, thinned or dropped when it is seen end-on (issue 21, item 3).
#include "render/axes_box.hpp"

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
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

TEST(AxesBox, ASingleGivenTickIsKept) {
  // A flat surface's z axis says 0 only, not the ends of the range drawn about it.
  const AxisTicks t = fittingTicks(-1, 1, 200, false, tenPixelsAChar, 5, AxisTicks{1, {0}, {"0"}});
  EXPECT_EQ(t.values, (std::vector<double>{0}));
  EXPECT_EQ(t.labels, (std::vector<std::string>{"0"}));
}

TEST(AxesBox, ARectangleMeetsAPolygonOnlyWhenTheyOverlap) {
  // The triangle (0, 0), (10, 0), (0, 10): its hypotenuse x + y = 10.
  const std::vector<Eigen::Vector2d> triangle{{0, 0}, {10, 0}, {0, 10}};
  EXPECT_TRUE(rectMeetsPolygon({1, 1, 3, 3}, triangle, 0.5));       // inside
  EXPECT_TRUE(rectMeetsPolygon({-5, -5, 2, 2}, triangle, 0.5));     // over a corner
  EXPECT_FALSE(rectMeetsPolygon({6, 6, 9, 9}, triangle, 0.5));      // beyond the hypotenuse
  EXPECT_FALSE(rectMeetsPolygon({4.9, 4.9, 8, 8}, triangle, 0.5));  // touching it, 0.14 deep
  EXPECT_TRUE(rectMeetsPolygon({4, 4, 8, 8}, triangle, 0.5));       // 1.4 pixels over it
  EXPECT_FALSE(rectMeetsPolygon({11, 0, 12, 1}, triangle, 0.5));    // beside it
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

/// Where a box of [0°, 360°]³ was drawn: every text as placed, and the box's outline on the
/// screen (the convex hull of its corners, counter-clockwise).
struct DrawnBox {
  std::vector<PlacedLabel> placed;
  std::vector<Eigen::Vector2d> outline;
};

/// The convex hull of `points` by gift wrapping (independent of the code under test).
std::vector<Eigen::Vector2d> hullOf(const std::vector<Eigen::Vector2d>& points) {
  std::vector<Eigen::Vector2d> hull;
  std::size_t start = 0;
  for (std::size_t k = 1; k < points.size(); ++k)
    if (points[k][0] < points[start][0]) start = k;
  std::size_t current = start;
  do {
    hull.push_back(points[current]);
    std::size_t next = (current + 1) % points.size();
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector2d a = points[next] - points[current], b = points[k] - points[current];
      if (a[0] * b[1] - a[1] * b[0] < 0) next = k;
    }
    current = next;
  } while (current != start && hull.size() <= points.size());
  return hull;
}

/// The box of an isosurface panel over [0°, 360°]³, seen from `azimuth`, `elevation` (degrees)
/// in a `width` × `height` window.
DrawnBox drawnFrom(OffscreenWindow& window, double azimuth, double elevation, int width, int height,
                   double lo) {
  window.clear();
  window.resize(width, height);
  vtkNew<vtkRenderer> r;
  window.window()->AddRenderer(r);
  AxesBox box;
  for (int k = 0; k < 3; ++k) {
    box.axes[k].range = {lo, lo + 360};
    box.axes[k].title = "θ_{" + std::to_string(k + 1) + "} (deg)";
  }
  box.world = [](const Vec3& q) { return q; };
  const double a = azimuth * M_PI / 180, e = elevation * M_PI / 180;
  box.view = Vec3(std::sin(a) * std::cos(e), -std::cos(a) * std::cos(e), std::sin(e));
  vtkCamera* camera = r->GetActiveCamera();
  const Vec3 centre = Vec3::Constant(lo + 180);
  camera->SetFocalPoint(centre.data());
  const Vec3 eye = centre + 2000 * box.view;
  camera->SetPosition(eye.data());
  camera->SetViewUp(0, 0, 1);
  // Framed as the panels frame it: the box and its texts filling the window.
  fitCameraToAxesBox(r, box, FigureStyle{}, {0, 0, double(width), double(height)});
  DrawnBox drawn{addAxesBox(r, box, FigureStyle{}), {}};
  window.render();
  std::vector<Eigen::Vector2d> corners;
  for (double x : {lo, lo + 360})
    for (double y : {lo, lo + 360})
      for (double z : {lo, lo + 360}) {
        vtkNew<vtkCoordinate> c;
        c->SetCoordinateSystemToWorld();
        c->SetValue(x, y, z);
        const double* d = c->GetComputedDoubleDisplayValue(r);
        corners.emplace_back(d[0], d[1]);
      }
  drawn.outline = hullOf(corners);
  return drawn;
}

TEST(AxesBox, FromAnyAllowedCameraNoTextLiesOverThePlotOrAnotherAndTheWholeFillsItsRoom) {
  OffscreenWindow window;
  for (const double lo : {0.0, -180.0})  // [0°, 360°]³, and a rotation vector's [−180°, 180°]³
    for (const auto& [width, height] :
         std::vector<std::pair<int, int>>{{600, 600}, {480, 420}, {300, 260}})
      for (const auto& [azimuth, elevation] : std::vector<std::pair<double, double>>{
               {0, 85}, {90, 85}, {0, -85}, {90, -85}, {37.5, 28}}) {
        const std::string where = "from " + std::to_string(lo) + ", " + std::to_string(width) +
                                  " x " + std::to_string(height) + ", azimuth " +
                                  std::to_string(azimuth) + ", elevation " +
                                  std::to_string(elevation);
        const DrawnBox drawn = drawnFrom(window, azimuth, elevation, width, height, lo);
        const std::vector<PlacedLabel>& placed = drawn.placed;
        ASSERT_GE(drawn.outline.size(), 4u);
        int titles = 0;
        for (std::size_t a = 0; a < placed.size(); ++a) {
          titles += placed[a].title;
          // Not over the plot: no text lies more than half a pixel into the box's outline.
          EXPECT_FALSE(rectMeetsPolygon(placed[a].rect, drawn.outline, 0.5))
              << where << ": '" << placed[a].text << "' over the plot at (" << placed[a].rect[0]
              << ", " << placed[a].rect[1] << ")";
          for (std::size_t b = a + 1; b < placed.size(); ++b) {
            const auto& p = placed[a].rect;
            const auto& q = placed[b].rect;
            // Nor within 3 pixels of another: two labels side by side read as one number.
            const bool meet = std::min(p[2], q[2]) - std::max(p[0], q[0]) > -3 &&
                              std::min(p[3], q[3]) - std::max(p[1], q[1]) > -3;
            EXPECT_FALSE(meet) << where << ": '" << placed[a].text << "' over '" << placed[b].text
                               << "'";
          }
        }
        EXPECT_EQ(titles, 3) << where;
        // Framed to fill the window: every text inside it, and the whole as wide or as high as
        // the window, to within a few pixels.
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        for (const PlacedLabel& t : placed) {
          EXPECT_GE(t.rect[0], -1) << where << ": " << t.text;
          EXPECT_GE(t.rect[1], -1) << where << ": " << t.text;
          EXPECT_LE(t.rect[2], width + 1) << where << ": " << t.text;
          EXPECT_LE(t.rect[3], height + 1) << where << ": " << t.text;
          x0 = std::min(x0, t.rect[0]), x1 = std::max(x1, t.rect[2]);
          y0 = std::min(y0, t.rect[1]), y1 = std::max(y1, t.rect[3]);
        }
        for (const Eigen::Vector2d& q : drawn.outline) {
          x0 = std::min(x0, q[0]), x1 = std::max(x1, q[0]);
          y0 = std::min(y0, q[1]), y1 = std::max(y1, q[1]);
        }
        EXPECT_GE(std::max(x1 - x0 - width, y1 - y0 - height), -4) << where;
        // The two axes seen across keep their labels (0 to 360): more than the ends of each,
        // and at least the ends in the smallest window (whose labels are 15 pixels high).
        EXPECT_GE(static_cast<int>(placed.size()) - titles, width >= 400 ? 6 : 4) << where;
      }
}

}  // namespace
}  // namespace loci
