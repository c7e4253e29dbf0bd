/// @file axes_box.cpp
#include "render/axes_box.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

#include "render/drawing.hpp"

namespace loci {

using Vec2 = Eigen::Vector2d;

BoxEdges boxEdges(const AxesBox& box) {
  BoxEdges e;
  for (int a = 0; a < 3; ++a) {
    const bool high = box.view[a] >= 0;
    e.nearEnd[a] = box.axes[a].range[high ? 1 : 0];
    e.farEnd[a] = box.axes[a].range[high ? 0 : 1];
  }
  e.bottom = e.farEnd[2];  // seen from above, the floor is far
  e.top = e.nearEnd[2];
  return e;
}

namespace {

/// Whether neighbouring labels of `t` on an axis `lengthPixels` long over [lo, hi] keep
/// `gapPixels` between them, each `extent(label)` long along the axis.
bool labelsFit(const AxisTicks& t, double lo, double hi, double lengthPixels,
               const std::function<double(const std::string&)>& extent, double gapPixels) {
  if (t.values.size() < 2) return true;
  if (!(hi > lo)) return false;
  for (std::size_t k = 0; k + 1 < t.values.size(); ++k) {
    const double spacing = lengthPixels * std::abs(t.values[k + 1] - t.values[k]) / (hi - lo);
    if (spacing < 0.5 * (extent(t.labels[k]) + extent(t.labels[k + 1])) + gapPixels) return false;
  }
  return true;
}

/// Every `every`-th of `t`'s ticks, counted from its zero (or its first).
AxisTicks everyNth(const AxisTicks& t, std::size_t every) {
  std::size_t origin = 0;
  for (std::size_t k = 0; k < t.values.size(); ++k)
    if (t.values[k] == 0) origin = k;
  AxisTicks out;
  out.step = t.step * static_cast<double>(every);
  for (std::size_t k = 0; k < t.values.size(); ++k)
    if ((k + every * t.values.size() - origin) % every == 0) {
      out.values.push_back(t.values[k]);
      out.labels.push_back(t.labels[k]);
    }
  return out;
}

/// Only the range's ends, each written with the decimals it needs.
AxisTicks endTicks(double lo, double hi) {
  AxisTicks ends;
  ends.step = hi - lo;
  for (double x : {lo, hi}) {
    char format[16];
    std::snprintf(format, sizeof format, "%%.%df", decimalsFor(std::abs(x)));
    ends.values.push_back(x);
    ends.labels.push_back(formatNumber(x, format));
  }
  return ends;
}

}  // namespace

AxisTicks fittingTicks(double lo, double hi, double lengthPixels, bool angles,
                       const std::function<double(const std::string&)>& extent, double gapPixels,
                       const std::optional<AxisTicks>& given, SharedTicks* shared) {
  if (given && given->values.size() < 2) return *given;  // one value (a flat surface's 0)
  if (given) {
    for (std::size_t every = 1; every <= std::max<std::size_t>(1, given->values.size()); ++every)
      if (const AxisTicks t = everyNth(*given, every);
          t.values.size() >= 2 && labelsFit(t, lo, hi, lengthPixels, extent, gapPixels))
        return t;
  } else if (const AxisTicks t =
                 shared ? shared->choose(lo, hi, lengthPixels, angles, extent, gapPixels)
                        : chooseTicks(lo, hi, lengthPixels, angles, extent, gapPixels);
             t.values.size() >= 2 && labelsFit(t, lo, hi, lengthPixels, extent, gapPixels)) {
    return t;
  }
  if (const AxisTicks ends = endTicks(lo, hi);
      hi > lo && labelsFit(ends, lo, hi, lengthPixels, extent, gapPixels))
    return ends;
  return AxisTicks{hi - lo, {}, {}};
}

std::array<double, 6> axesBoxBounds(const AxesBox& box) {
  std::array<double, 6> b{};
  for (int k = 0; k < 3; ++k) {
    b[2 * k] = 1e300;
    b[2 * k + 1] = -1e300;
  }
  for (double x : box.axes[0].range)
    for (double y : box.axes[1].range)
      for (double z : box.axes[2].range) {
        const Vec3 w = box.world(Vec3(x, y, z));
        for (int k = 0; k < 3; ++k) {
          b[2 * k] = std::min(b[2 * k], w[k]);
          b[2 * k + 1] = std::max(b[2 * k + 1], w[k]);
        }
      }
  return b;
}

namespace {

/// A world point on `r`'s display, in pixels (y up).
Vec2 onScreen(vtkRenderer* r, const Vec3& world) {
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToWorld();
  c->SetValue(world[0], world[1], world[2]);
  const double* d = c->GetComputedDoubleDisplayValue(r);
  return Vec2(d[0], d[1]);
}

/// A label's extent in pixels along the unit screen direction `d`: |d_x| w + |d_y| h.
double extentAlong(const std::array<double, 2>& size, const Vec2& d) {
  return std::abs(d[0]) * size[0] + std::abs(d[1]) * size[1];
}

/// The convex hull of `points`, counter-clockwise (Andrew's monotone chain).
std::vector<Vec2> convexHull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
  });
  const auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {  // the lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // the upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

}  // namespace

bool rectMeetsPolygon(const std::array<double, 4>& rect, const std::vector<Vec2>& polygon,
                      double depth) {
  if (polygon.size() < 3) return false;
  // Separating axes: the rectangle's two and the polygon's edge normals. They meet when their
  // projections on every axis overlap by more than `depth`.
  const Vec2 corners[4] = {
      {rect[0], rect[1]}, {rect[2], rect[1]}, {rect[2], rect[3]}, {rect[0], rect[3]}};
  std::vector<Vec2> axes{Vec2(1, 0), Vec2(0, 1)};
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vec2 edge = polygon[(k + 1) % polygon.size()] - polygon[k];
    if (edge.norm() > 1e-9) axes.push_back(Vec2(-edge[1], edge[0]).normalized());
  }
  for (const Vec2& axis : axes) {
    double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
    for (const Vec2& c : corners) {
      a0 = std::min(a0, c.dot(axis));
      a1 = std::max(a1, c.dot(axis));
    }
    for (const Vec2& c : polygon) {
      b0 = std::min(b0, c.dot(axis));
      b1 = std::max(b1, c.dot(axis));
    }
    if (std::min(a1, b1) - std::max(a0, b0) <= depth) return false;
  }
  return true;
}

namespace {

/// addAxesBox's work; with `draw` false, only where its texts would go (nothing is added).
std::vector<PlacedLabel> layOutAxesBox(vtkRenderer* r, const AxesBox& box, const FigureStyle& style,
                                       SharedTicks* shared, bool draw) {
  const BoxEdges e = boxEdges(box);
  const auto at = [&](double x, double y, double z) { return box.world(Vec3(x, y, z)); };
  // World units a pixel spans at the focal point: the tick marks are sized in pixels.
  const double worldPerPixel = worldPerPixelAtFocus(r);
  const double tickPixels = 7.2 * style.scale, tick = tickPixels * worldPerPixel;
  const double gap = style.gap();
  const double x0 = box.axes[0].range[0], x1 = box.axes[0].range[1];
  const double y0 = box.axes[1].range[0], y1 = box.axes[1].range[1];
  const double bottom = e.bottom, top = e.top;

  Lines edges, grid;
  // The floor, the far walls' edges, and the verticals but the one nearest the viewer.
  edges.add(at(x0, y0, bottom), at(x1, y0, bottom));
  edges.add(at(x1, y0, bottom), at(x1, y1, bottom));
  edges.add(at(x1, y1, bottom), at(x0, y1, bottom));
  edges.add(at(x0, y1, bottom), at(x0, y0, bottom));
  for (double x : {x0, x1})
    for (double y : {y0, y1})
      if (x != e.nearEnd[0] || y != e.nearEnd[1]) edges.add(at(x, y, bottom), at(x, y, top));
  edges.add(at(x0, e.farEnd[1], top), at(x1, e.farEnd[1], top));
  edges.add(at(e.farEnd[0], y0, top), at(e.farEnd[0], y1, top));

  const double zLow = box.axes[2].range[0], zHigh = box.axes[2].range[1];
  const Vec3 middle = 0.5 * (at(x0, y0, zLow) + at(x1, y1, zHigh));
  const Vec2 centre = onScreen(r, middle);
  // The first two axes are labelled along the floor's near edges, or, seen so steeply that
  // the lid's near edge lies outside the floor's on the screen (in perspective, the nearer lid
  // looks the larger), along the lid's, which is then drawn: labels outside the box's outline.
  const auto outerHeight = [&](const Vec3& floorPoint, const Vec3& lidPoint) {
    return (onScreen(r, lidPoint) - centre).norm() > (onScreen(r, floorPoint) - centre).norm()
               ? top
               : bottom;
  };
  const double xMid = 0.5 * (x0 + x1), yMid = 0.5 * (y0 + y1);
  const double xEdgeHeight =
      outerHeight(at(xMid, e.nearEnd[1], bottom), at(xMid, e.nearEnd[1], top));
  const double yEdgeHeight =
      outerHeight(at(e.nearEnd[0], yMid, bottom), at(e.nearEnd[0], yMid, top));
  if (xEdgeHeight == top) edges.add(at(x0, e.nearEnd[1], top), at(x1, e.nearEnd[1], top));
  if (yEdgeHeight == top) edges.add(at(e.nearEnd[0], y0, top), at(e.nearEnd[0], y1, top));

  // Per axis: the edge labelled (from its low end to its high end), the world direction its
  // ticks point out of the box, and the point of the edge at a value.
  const std::array<std::function<Vec3(double)>, 3> edgeAt{
      [&](double x) { return at(x, e.nearEnd[1], xEdgeHeight); },
      [&](double y) { return at(e.nearEnd[0], y, yEdgeHeight); },
      [&](double z) { return at(e.farEnd[0], e.nearEnd[1], z); }};
  const std::array<Vec3, 3> out{Vec3(0, box.view[1] >= 0 ? 1 : -1, 0),
                                Vec3(box.view[0] >= 0 ? 1 : -1, 0, 0),
                                Vec3(e.farEnd[0] == x0 ? -1 : 1, 0, 0)};
  const double reach = 0.1 * (at(x1, y1, zHigh) - at(x0, y0, zLow)).norm();

  const TextStyle label{style.labelFont()}, heading{style.headingFont()};
  // The box's outline on the screen, over which no label is placed.
  std::vector<Vec2> corners;
  for (double x : {x0, x1})
    for (double y : {y0, y1})
      for (double z : {zLow, zHigh}) corners.push_back(onScreen(r, at(x, y, z)));
  const std::vector<Vec2> outline = convexHull(corners);
  std::vector<PlacedLabel> placed;
  // A text's box on the screen, centred `offset` pixels from its anchor's point.
  const auto rectOf = [&](const std::string& text, const TextStyle& s, const Vec3& anchor,
                          const Vec2& offset) {
    const std::array<double, 2> size = measureText(text, s);
    const Vec2 c = onScreen(r, anchor) + offset;
    return std::array<double, 4>{c[0] - 0.5 * size[0], c[1] - 0.5 * size[1], c[0] + 0.5 * size[0],
                                 c[1] + 0.5 * size[1]};
  };
  // Whether a box would lie over the plot, or over or within `margin` pixels of a text
  // placed before it (labels of two axes side by side at a corner read as one number).
  const auto crowded = [&](const std::array<double, 4>& q, double margin) {
    if (rectMeetsPolygon(q, outline, 0.5)) return true;
    for (const PlacedLabel& other : placed) {
      const auto& p = other.rect;
      if (std::min(p[2], q[2]) - std::max(p[0], q[0]) > 0.5 - margin &&
          std::min(p[3], q[3]) - std::max(p[1], q[1]) > 0.5 - margin)
        return true;
    }
    return false;
  };
  const auto place = [&](const std::string& text, const TextStyle& s, const Vec3& anchor,
                         const Vec2& offset, bool title) {
    if (draw)
      addText(r, text, s, Anchor::inWorld(anchor), VTK_TEXT_CENTERED, VTK_TEXT_CENTERED, offset[0],
              offset[1]);
    placed.push_back({text, title, rectOf(text, s, anchor, offset)});
  };
  // A title at `offset`, or moved on along `outwards` a gap at a time (at most 30) until it
  // lies clear of the plot and of every text placed.
  const auto placeTitle = [&](const std::string& text, const Vec3& anchor, Vec2 offset,
                              const Vec2& outwards) {
    for (int step = 0; step < 30 && crowded(rectOf(text, heading, anchor, offset), 0); ++step)
      offset += gap * outwards;
    place(text, heading, anchor, offset, true);
  };

  for (int a = 0; a < 3; ++a) {
    const BoxAxis& axis = box.axes[a];
    const double lo = axis.range[0], hi = axis.range[1];
    const Vec2 s0 = onScreen(r, edgeAt[a](lo)), s1 = onScreen(r, edgeAt[a](hi));
    const double length = (s1 - s0).norm();
    const Vec2 along = length > 1e-6 ? Vec2((s1 - s0) / length) : Vec2(1, 0);
    // The screen's normal to the axis, away from the box: where its ticks point, less their
    // part along the axis; for ticks pointing at the viewer, the side away from the centre.
    const Vec3 mid = edgeAt[a](0.5 * (lo + hi));
    const Vec2 pointing = onScreen(r, mid + reach * out[a]) - onScreen(r, mid);
    Vec2 normal = pointing - pointing.dot(along) * along;
    if (normal.norm() < 0.1 * std::max(pointing.norm(), 1e-9) || normal.norm() < 1e-6) {
      normal = Vec2(-along[1], along[0]);
      if (normal.dot(onScreen(r, mid) - centre) < 0) normal = -normal;
    }
    normal.normalize();

    const auto alongExtent = [&](const std::string& t) {
      return extentAlong(measureText(t, label), along);
    };
    // The labels' offset from their tick's foot along the normal, and their boxes there.
    const auto offsetOf = [&](const std::string& text) {
      return Vec2((2.5 * tickPixels + 0.5 * extentAlong(measureText(text, label), normal)) *
                  normal);
    };
    // The ticks of `t` whose labels lie clear of the plot and of other axes' labels.
    const auto uncrowded = [&](const AxisTicks& t) {
      AxisTicks kept{t.step, {}, {}};
      for (std::size_t n = 0; n < t.values.size(); ++n)
        if (!crowded(rectOf(t.labels[n], label, edgeAt[a](t.values[n]), offsetOf(t.labels[n])),
                     gap)) {
          kept.values.push_back(t.values[n]);
          kept.labels.push_back(t.labels[n]);
        }
      return kept;
    };
    // As many as fit along the axis, less those over the plot or beside another axis's
    // labels: an axis seen end-on puts its labels at one corner, where the normal is
    // ill-defined and they may fall inside or over its neighbours', and two axes meet at a
    // corner. At least two labels, else only the ends, else none.
    const AxisTicks fitting =
        fittingTicks(lo, hi, length, axis.angles, alongExtent,
                     a == 2 ? 0.5 * measureText("0", label)[1] : 2 * gap, axis.ticks, shared);
    AxisTicks t = uncrowded(fitting);
    if (t.values.size() < std::min<std::size_t>(2, fitting.values.size()))
      t = fitting.values.size() > 2 ? uncrowded(endTicks(lo, hi)) : AxisTicks{hi - lo, {}, {}};
    if (t.values.size() < std::min<std::size_t>(2, fitting.values.size()))
      t = AxisTicks{hi - lo, {}, {}};
    double depth = 0;  // of the labels, along the normal
    for (std::size_t n = 0; n < t.values.size(); ++n) {
      const double v = t.values[n];
      const Vec3 p = edgeAt[a](v);
      edges.add(p, p + tick * out[a]);
      if (a == 0) {
        grid.add(at(v, e.farEnd[1], bottom), at(v, e.farEnd[1], top));
        grid.add(at(v, y0, bottom), at(v, y1, bottom));
      } else if (a == 1) {
        grid.add(at(e.farEnd[0], v, bottom), at(e.farEnd[0], v, top));
        grid.add(at(x0, v, bottom), at(x1, v, bottom));
      } else {
        grid.add(at(e.farEnd[0], y0, v), at(e.farEnd[0], y1, v));
        grid.add(at(x0, e.farEnd[1], v), at(x1, e.farEnd[1], v));
      }
      depth = std::max(depth, extentAlong(measureText(t.labels[n], label), normal));
      place(t.labels[n], label, p, offsetOf(t.labels[n]), false);
    }
    if (axis.title.empty()) continue;
    const std::array<double, 2> size = measureText(axis.title, heading);
    if (a < 2) {
      // Beyond the labels along the normal.
      const double from = 2.5 * tickPixels + (depth > 0 ? depth + 1.5 * gap : 0);
      placeTitle(axis.title, mid, (from + 0.5 * extentAlong(size, normal)) * normal, normal);
    } else {
      // Beyond the edge's end away from the floor, past the labels' half extent there.
      const bool floorLow = bottom == lo;
      const Vec2 away =
          length > 1 ? Vec2(floorLow ? along : Vec2(-along)) : Vec2(0, floorLow ? 1 : -1);
      double half = 0;
      for (const std::string& l : t.labels) half = std::max(half, 0.5 * alongExtent(l));
      placeTitle(axis.title, edgeAt[a](floorLow ? hi : lo),
                 (std::max(half, 0.5 * tickPixels) + gap + 0.5 * extentAlong(size, away)) * away,
                 away);
    }
  }
  if (draw) {
    r->AddActor(edges.actor(kBlack, style.frame()));
    r->AddActor(grid.actor(kLightGrey, style.grid()));
  }
  return placed;
}

}  // namespace

std::vector<PlacedLabel> addAxesBox(vtkRenderer* r, const AxesBox& box, const FigureStyle& style,
                                    SharedTicks* shared) {
  return layOutAxesBox(r, box, style, shared, true);
}

double worldPerPixelAtFocus(vtkRenderer* r) {
  vtkCamera* camera = r->GetActiveCamera();
  return 2 * camera->GetDistance() * std::tan(0.5 * camera->GetViewAngle() * M_PI / 180) /
         std::max(1, r->GetSize()[1]);
}

namespace {

/// The box's corners' and the whole's (its texts too) extents on the screen: x0, x1, y0, y1.
struct Extents {
  std::array<double, 4> box{1e300, -1e300, 1e300, -1e300};
  std::array<double, 4> whole{};
};

Extents extentsOf(vtkRenderer* r, const AxesBox& box, const FigureStyle& style) {
  Extents e;
  for (double x : box.axes[0].range)
    for (double y : box.axes[1].range)
      for (double z : box.axes[2].range) {
        const Vec2 p = onScreen(r, box.world(Vec3(x, y, z)));
        e.box = {std::min(e.box[0], p[0]), std::max(e.box[1], p[0]), std::min(e.box[2], p[1]),
                 std::max(e.box[3], p[1])};
      }
  e.whole = e.box;
  for (const PlacedLabel& t : layOutAxesBox(r, box, style, nullptr, false))
    e.whole = {std::min(e.whole[0], t.rect[0]), std::max(e.whole[1], t.rect[2]),
               std::min(e.whole[2], t.rect[1]), std::max(e.whole[3], t.rect[3])};
  return e;
}

}  // namespace

bool fitCameraToAxesBox(vtkRenderer* r, const AxesBox& box, const FigureStyle& style,
                        const std::array<double, 4>& region) {
  vtkCamera* camera = r->GetActiveCamera();
  const std::array<double, 6> bounds = axesBoxBounds(box);
  camera->SetViewAngle(kViewAngleDeg);
  r->ResetCamera(bounds.data());
  const int* origin = r->GetOrigin();
  const double targetWidth = region[2] - region[0], targetHeight = region[3] - region[1];
  const Vec2 targetCentre(origin[0] + 0.5 * (region[0] + region[2]),
                          origin[1] + 0.5 * (region[1] + region[3]));
  // The box's corners scale with the zoom, its texts (sized in pixels) do not: each round
  // zooms the box to fill what the texts leave of the region, and moves the camera across
  // so that the whole lies at the region's centre. Perspective, and labels that come and go
  // with the zoom, make it a few rounds: until the zoom and the shift are within a thousandth
  // and half a pixel, at most ten.
  for (int round = 0; round < 10; ++round) {
    const Extents e = extentsOf(r, box, style);
    const auto& [x0, x1, y0, y1] = e.box;
    const auto& [X0, X1, Y0, Y1] = e.whole;
    const double zoom = std::min((targetWidth - (X1 - X0 - (x1 - x0))) / std::max(x1 - x0, 1.0),
                                 (targetHeight - (Y1 - Y0 - (y1 - y0))) / std::max(y1 - y0, 1.0));
    // Moved by `shift` pixels, then zoomed about the viewport's centre v, the whole's centre
    // c lands at v + zoom (c − shift − v): at the region's centre t for this shift.
    const int* size = r->GetSize();
    const Vec2 v(origin[0] + 0.5 * size[0], origin[1] + 0.5 * size[1]);
    const Vec2 c(0.5 * (X0 + X1), 0.5 * (Y0 + Y1));
    const Vec2 shift = c - v - (targetCentre - v) / (zoom > 0 ? zoom : 1.0);
    if (std::abs(zoom - 1) < 1e-3 && shift.norm() < 0.5) break;
    // World units a pixel spans at the focal point, across the screen and up it.
    const double worldPerPixel = worldPerPixelAtFocus(r);
    // The screen's right and up in the world (the camera's view up need not be orthogonal
    // to its line of sight).
    double viewUp[3], forward[3], right[3], up[3];
    camera->GetViewUp(viewUp);
    camera->GetDirectionOfProjection(forward);
    vtkMath::Cross(forward, viewUp, right);
    vtkMath::Normalize(right);
    vtkMath::Cross(right, forward, up);
    vtkMath::Normalize(up);
    const Vec3 across = worldPerPixel * (shift[0] * Vec3(right[0], right[1], right[2]) +
                                         shift[1] * Vec3(up[0], up[1], up[2]));
    const Vec3 focal = Eigen::Map<const Vec3>(camera->GetFocalPoint()) + across;
    const Vec3 eye = Eigen::Map<const Vec3>(camera->GetPosition()) + across;
    camera->SetFocalPoint(focal.data());
    camera->SetPosition(eye.data());
    // Texts wider than the region leave it no room: the box at a tenth of its size at most.
    camera->Zoom(std::max(zoom, 0.1));
  }
  r->ResetCameraClippingRange(bounds.data());
  // Whether the whole lies in the region, to a pixel.
  const Extents e = extentsOf(r, box, style);
  return e.whole[0] >= origin[0] + region[0] - 1 && e.whole[1] <= origin[0] + region[2] + 1 &&
         e.whole[2] >= origin[1] + region[1] - 1 && e.whole[3] <= origin[1] + region[3] + 1;
}

}  // namespace loci
