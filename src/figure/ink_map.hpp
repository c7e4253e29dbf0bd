/// @file ink_map.hpp
/// @brief Where a plot has ink: its curves rasterised at pixel resolution, family by family, and
/// the boxes of what is placed over them (labels, discs). Labels are placed where it says there
/// is room; a key lists a curve family only where it says the family has ink of its own.
///
/// Pixels throughout, x to the right and y up from the panel's bottom left, as panels lay out.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "fields/refine.hpp"  // Vec2

namespace loci {

/// An axis-aligned box of pixels: [x0, x1] × [y0, y1].
struct PixelBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  /// The box of size (width, height) centred on `centre`.
  static PixelBox centredOn(const Vec2& centre, double width, double height) {
    return {centre[0] - 0.5 * width, centre[1] - 0.5 * height, centre[0] + 0.5 * width,
            centre[1] + 0.5 * height};
  }
  /// Whether the two boxes share any point once this one is grown by `gap` on every side (they
  /// are then less than `gap` apart).
  bool overlaps(const PixelBox& other, double gap = 0) const {
    return x0 - gap < other.x1 && other.x0 < x1 + gap && y0 - gap < other.y1 && other.y0 < y1 + gap;
  }
  /// Whether `inner` lies inside this box shrunk by `margin`.
  bool holds(const PixelBox& inner, double margin = 0) const {
    return inner.x0 >= x0 + margin && inner.x1 <= x1 - margin && inner.y0 >= y0 + margin &&
           inner.y1 <= y1 - margin;
  }
};

class InkMap {
 public:
  /// A map of the plot's box `area` (pixels), whose outline (the frame) is drawn `frameWidth`
  /// pixels wide.
  InkMap(const PixelBox& area, double frameWidth);

  const PixelBox& area() const { return area_; }

  /// Marks the pixels within `halfWidth` of the polyline (pixels) as ink of `family` (0–253).
  /// Several families on one pixel share it.
  void addPolyline(std::span<const Vec2> points, double halfWidth, int family);

  /// How many pixels hold ink of `family` and of no other family, away from the frame (more
  /// than the frame's half width plus `halfWidth` from the area's outline): what a reader sees of
  /// the family alone.
  std::size_t ownPixels(int family, double halfWidth) const;

  /// Whether `box` holds ink of a family other than `except` (−1: of any family).
  bool inkIn(const PixelBox& box, int except = -1) const;

  /// Notes that `box` is taken (a label, a disc): later placements keep clear of it.
  void occupy(const PixelBox& box) { placed_.push_back(box); }
  /// Whether `box`, grown by `gap`, meets anything taken.
  bool meetsPlaced(const PixelBox& box, double gap = 0) const;
  const std::vector<PixelBox>& placed() const { return placed_; }

 private:
  static constexpr std::uint8_t kEmpty = 0, kShared = 255;
  PixelBox area_;
  double frameWidth_;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> cells_;  ///< 0 empty, family + 1 alone, 255 several families
  std::vector<PixelBox> placed_;
};

}  // namespace loci
