/// @file axes_box.cpp
#include "render/axes_box.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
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

std::vector<PlacedLabel> addAxesBox(vtkRenderer* r, const AxesBox& box, const FigureStyle& style,
                                    SharedTicks* shared) {
  const BoxEdges e = boxEdges(box);
  const auto at = [&](double x, double y, double z) { return box.world(Vec3(x, y, z)); };
  // World units a pixel spans at the focal point: the tick marks are sized in pixels.
  vtkCamera* camera = r->GetActiveCamera();
  const double worldPerPixel = 2 * camera->GetDistance() *
                               std::tan(0.5 * camera->GetViewAngle() * M_PI / 180) /
                               std::max(1, r->GetSize()[1]);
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
  const auto place = [&](const std::string& text, const TextStyle& s, const Vec3& anchor,
                         const Vec2& offset, bool title) {
    addText(r, text, s, Anchor::inWorld(anchor), VTK_TEXT_CENTERED, VTK_TEXT_CENTERED, offset[0],
            offset[1]);
    const std::array<double, 2> size = measureText(text, s);
    const Vec2 c = onScreen(r, anchor) + offset;
    placed.push_back(
        {text,
         title,
         {c[0] - 0.5 * size[0], c[1] - 0.5 * size[1], c[0] + 0.5 * size[0], c[1] + 0.5 * size[1]}});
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
    const auto overPlot = [&](const AxisTicks& t) {
      for (std::size_t n = 0; n < t.values.size(); ++n) {
        const std::array<double, 2> size = measureText(t.labels[n], label);
        const Vec2 c = onScreen(r, edgeAt[a](t.values[n])) + offsetOf(t.labels[n]);
        if (rectMeetsPolygon({c[0] - 0.5 * size[0], c[1] - 0.5 * size[1], c[0] + 0.5 * size[0],
                              c[1] + 0.5 * size[1]},
                             outline, 0.5))
          return true;
      }
      return false;
    };
    // As many as fit along the axis; of those, none over the plot: an axis seen end-on puts
    // its labels at one corner, where the normal is ill-defined and they may fall inside.
    AxisTicks t =
        fittingTicks(lo, hi, length, axis.angles, alongExtent,
                     a == 2 ? 0.5 * measureText("0", label)[1] : 2 * gap, axis.ticks, shared);
    if (overPlot(t)) t = t.values.size() > 2 ? endTicks(lo, hi) : AxisTicks{hi - lo, {}, {}};
    if (overPlot(t)) t = AxisTicks{hi - lo, {}, {}};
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
      place(axis.title, heading, mid, (from + 0.5 * extentAlong(size, normal)) * normal, true);
    } else {
      // Beyond the edge's end away from the floor, past the labels' half extent there.
      const bool floorLow = bottom == lo;
      const Vec2 away =
          length > 1 ? Vec2(floorLow ? along : Vec2(-along)) : Vec2(0, floorLow ? 1 : -1);
      double half = 0;
      for (const std::string& l : t.labels) half = std::max(half, 0.5 * alongExtent(l));
      place(axis.title, heading, edgeAt[a](floorLow ? hi : lo),
            (std::max(half, 0.5 * tickPixels) + gap + 0.5 * extentAlong(size, away)) * away, true);
    }
  }
  r->AddActor(edges.actor(kBlack, style.frame()));
  r->AddActor(grid.actor(kLightGrey, style.grid()));
  return placed;
}

}  // namespace loci
