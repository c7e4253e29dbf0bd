/// @file axes_box.hpp
/// @brief The labelled box of a 3D plot (surface and isosurface panels): its floor and far
/// walls with grid lines at the ticks, ticks and labels on the three edges nearest the viewer
/// (the first axis along the front, the second along the side, the third up a corner), and
/// the axes' titles; labels sized and placed on the screen, so that an axis seen end-on thins
/// or drops its labels and keeps its title clear of them.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "figure/ticks.hpp"
#include "kinematics/types.hpp"
#include "render/panel_canvas.hpp"
#include "render/text.hpp"

class vtkRenderer;

namespace loci {

/// One axis of the box, in label units (degrees, mm, or a field over its unit).
struct BoxAxis {
  std::array<double, 2> range{0, 1};
  std::string title;               ///< markup; the third axis's may be empty (drawn elsewhere)
  bool angles = true;              ///< ticks at angle steps (15°, 30°, 45° …)
  std::optional<AxisTicks> ticks;  ///< given (a colour bar shares them), else chosen
};

/// A box: three axes, where a point of label coordinates lies in the world, and the direction
/// from the box's centre towards the camera (a unit vector; the screen's up is world z).
struct AxesBox {
  std::array<BoxAxis, 3> axes;
  std::function<Vec3(const Vec3&)> world;
  Vec3 view = Vec3(0, -1, 0);
};

/// Which end of each axis is nearer the viewer, in label units: the edges labelled.
struct BoxEdges {
  std::array<double, 3> nearEnd, farEnd;
  double bottom, top;  ///< the floor's third coordinate and the lid's (seen from below, swapped)
};
BoxEdges boxEdges(const AxesBox& box);

/// The ticks an axis `lengthPixels` long on the screen can show when its labels are measured
/// `extent(label)` pixels along it and need `gapPixels` between them: chooseTicks' (or, for
/// `given` ticks, every one, else every second, third …; through `shared`, the figure's choice
/// for the range), as long as neighbouring labels keep the gap; else only the range's two
/// ends; else none. A single given tick (a flat surface's 0) is kept.
AxisTicks fittingTicks(double lo, double hi, double lengthPixels, bool angles,
                       const std::function<double(const std::string&)>& extent, double gapPixels,
                       const std::optional<AxisTicks>& given = std::nullopt,
                       SharedTicks* shared = nullptr);

/// A text of the box as placed: its box on the screen (display pixels, y up), for tests.
struct PlacedLabel {
  std::string text;
  bool title = false;
  std::array<double, 4> rect{};  ///< x0, y0, x1, y1
};

/// Whether the rectangle (x0, y0, x1, y1) and the convex `polygon` overlap by more than
/// `depth` pixels across every separating direction (touching or nearly so is not meeting).
bool rectMeetsPolygon(const std::array<double, 4>& rect,
                      const std::vector<Eigen::Vector2d>& polygon, double depth);

/// The box's world bounds (x0, x1, y0, y1, z0, z1), for framing the camera.
std::array<double, 6> axesBoxBounds(const AxesBox& box);

/// Draws the box into `r`, whose camera must be set: its floor, far walls and grid; each
/// axis's ticks as its length on the screen allows (fittingTicks), the labels beside them along
/// the screen's normal to the axis, away from the box, and the title beyond the labels on that
/// normal, never over them (the third axis's beyond its upper end, clear of its labels).
/// Axes without given ticks share their step through `shared` (the panel's canvas's).
/// Returns the texts' boxes as placed.
std::vector<PlacedLabel> addAxesBox(vtkRenderer* r, const AxesBox& box, const FigureStyle& style,
                                    SharedTicks* shared = nullptr);

/// World units a pixel of `r` spans at its camera's focal point.
double worldPerPixelAtFocus(vtkRenderer* r);

/// The view angle of the 3D plots' cameras before they are fitted (degrees): a mild perspective.
constexpr double kViewAngleDeg = 20;

/// Frames `r`'s camera, whose direction of view and view up must be set, so that the box and
/// its texts fill `region` (pixels from the renderer's lower left corner: x0, y0, x1, y1) as
/// far as the box's shape allows, centred in it: from kViewAngleDeg, zoomed, and moved across
/// the line of sight. Returns whether the box and its texts lie in the region (to a pixel);
/// where its texts alone are wider, the box is drawn small and they overrun it.
bool fitCameraToAxesBox(vtkRenderer* r, const AxesBox& box, const FigureStyle& style,
                        const std::array<double, 4>& region);

}  // namespace loci
