/// @file ink_map.cpp
#include "figure/ink_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace loci {

InkMap::InkMap(const PixelBox& area, double frameWidth) : area_(area), frameWidth_(frameWidth) {
  width_ = std::max(1, static_cast<int>(std::ceil(area.x1 - area.x0)) + 1);
  height_ = std::max(1, static_cast<int>(std::ceil(area.y1 - area.y0)) + 1);
  cells_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), kEmpty);
}

void InkMap::addPolyline(std::span<const Vec2> points, double halfWidth, int family) {
  if (family < 0 || family > 253) throw std::logic_error("InkMap: a family is 0 to 253");
  const auto mark = [&](const Vec2& p) {
    // Pixel (i, j) covers [x0 + i, x0 + i + 1) × [y0 + j, y0 + j + 1); inked where its centre
    // lies within halfWidth of p.
    const double x = p[0] - area_.x0, y = p[1] - area_.y0;
    const int i0 = std::max(0, static_cast<int>(std::floor(x - halfWidth)));
    const int i1 = std::min(width_ - 1, static_cast<int>(std::floor(x + halfWidth)));
    const int j0 = std::max(0, static_cast<int>(std::floor(y - halfWidth)));
    const int j1 = std::min(height_ - 1, static_cast<int>(std::floor(y + halfWidth)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double dx = i + 0.5 - x, dy = j + 0.5 - y;
        if (dx * dx + dy * dy > halfWidth * halfWidth) continue;
        std::uint8_t& cell = cells_[static_cast<std::size_t>(j) * width_ + i];
        const auto own = static_cast<std::uint8_t>(family + 1);
        cell = cell == kEmpty || cell == own ? own : kShared;
      }
  };
  for (std::size_t n = 0; n < points.size(); ++n) {
    if (n == 0) {
      mark(points[0]);
      continue;
    }
    // Along the segment every half pixel: no pixel within halfWidth of it is skipped.
    const Vec2 a = points[n - 1], b = points[n];
    const int steps = std::max(1, static_cast<int>(std::ceil(2 * (b - a).norm())));
    for (int s = 1; s <= steps; ++s) mark(a + (b - a) * (static_cast<double>(s) / steps));
  }
}

std::size_t InkMap::ownPixels(int family, double halfWidth) const {
  const double clear = 0.5 * frameWidth_ + halfWidth;
  const auto own = static_cast<std::uint8_t>(family + 1);
  std::size_t count = 0;
  for (int j = 0; j < height_; ++j)
    for (int i = 0; i < width_; ++i) {
      if (cells_[static_cast<std::size_t>(j) * width_ + i] != own) continue;
      const double x = area_.x0 + i + 0.5, y = area_.y0 + j + 0.5;
      if (x - area_.x0 > clear && area_.x1 - x > clear && y - area_.y0 > clear &&
          area_.y1 - y > clear)
        ++count;
    }
  return count;
}

bool InkMap::inkIn(const PixelBox& box, int except) const {
  const int i0 = std::max(0, static_cast<int>(std::floor(box.x0 - area_.x0)));
  const int i1 = std::min(width_ - 1, static_cast<int>(std::floor(box.x1 - area_.x0)));
  const int j0 = std::max(0, static_cast<int>(std::floor(box.y0 - area_.y0)));
  const int j1 = std::min(height_ - 1, static_cast<int>(std::floor(box.y1 - area_.y0)));
  const auto own = static_cast<std::uint8_t>(except + 1);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const std::uint8_t cell = cells_[static_cast<std::size_t>(j) * width_ + i];
      if (cell != kEmpty && (except < 0 || cell != own)) return true;
    }
  return false;
}

bool InkMap::meetsPlaced(const PixelBox& box, double gap) const {
  return std::any_of(placed_.begin(), placed_.end(),
                     [&](const PixelBox& other) { return box.overlaps(other, gap); });
}

}  // namespace loci
