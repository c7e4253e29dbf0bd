/// @file image_metric.cpp
#include "compare/image_metric.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace loci {
namespace {

int channelDifference(const std::uint8_t* a, const std::uint8_t* b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

/// For each pixel of `a`, the best match in `b` within `shift`.
void oneWayError(const RgbImage& a, const RgbImage& b, int shift, std::vector<std::uint8_t>& e) {
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      int best = 255;
      for (int dy = -shift; dy <= shift && best > 0; ++dy)
        for (int dx = -shift; dx <= shift && best > 0; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= b.width || yy >= b.height) continue;
          best = std::min(best, channelDifference(a.pixel(x, y), b.pixel(xx, yy)));
        }
      std::uint8_t& slot = e[static_cast<std::size_t>(y) * a.width + x];
      slot = std::max<std::uint8_t>(slot, static_cast<std::uint8_t>(best));
    }
}

}  // namespace

ImageDifference compareImages(const RgbImage& image, const RgbImage& baseline,
                              const CompareSettings& settings) {
  ImageDifference d;
  d.sameSize = image.width == baseline.width && image.height == baseline.height;
  if (!d.sameSize || image.width == 0 || image.height == 0) {
    d.localChange = d.sameSize ? 0 : 1;
    return d;
  }
  const int w = image.width, h = image.height;
  d.error.assign(static_cast<std::size_t>(w) * h, 0);
  oneWayError(image, baseline, settings.shift, d.error);
  oneWayError(baseline, image, settings.shift, d.error);

  // Changed pixels, and their counts over every window by a summed-area table.
  std::vector<long> sums(static_cast<std::size_t>(w + 1) * (h + 1), 0);
  double squares = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int e = d.error[static_cast<std::size_t>(y) * w + x];
      squares += static_cast<double>(e) * e;
      const long changed = e > settings.colourTolerance;
      d.changedPixels += changed;
      sums[(y + 1) * static_cast<std::size_t>(w + 1) + x + 1] =
          changed + sums[y * static_cast<std::size_t>(w + 1) + x + 1] +
          sums[(y + 1) * static_cast<std::size_t>(w + 1) + x] -
          sums[y * static_cast<std::size_t>(w + 1) + x];
    }
  d.rms = std::sqrt(squares / (static_cast<double>(w) * h));
  const int ww = std::min(settings.window, w), wh = std::min(settings.window, h);
  const auto at = [&](int x, int y) { return sums[y * static_cast<std::size_t>(w + 1) + x]; };
  long worst = 0;
  for (int y = 0; y + wh <= h; ++y)
    for (int x = 0; x + ww <= w; ++x) {
      const long count = at(x + ww, y + wh) - at(x, y + wh) - at(x + ww, y) + at(x, y);
      if (count > worst) {
        worst = count;
        d.worstX = x;
        d.worstY = y;
      }
    }
  d.localChange = static_cast<double>(worst) / (static_cast<double>(ww) * wh);
  return d;
}

RgbImage differenceImage(const RgbImage& baseline, const ImageDifference& difference,
                         const CompareSettings& settings) {
  RgbImage out{baseline.width, baseline.height, baseline.rgb};
  if (!difference.sameSize) return out;
  for (std::size_t k = 0; k < difference.error.size(); ++k) {
    std::uint8_t* p = out.rgb.data() + 3 * k;
    const int grey = (p[0] * 3 + p[1] * 6 + p[2]) / 10;
    const auto faded = static_cast<std::uint8_t>(255 - (255 - grey) / 5);
    const int e = difference.error[k];
    if (e > settings.colourTolerance) {
      const double a = std::min(1.0, 0.4 + 3.0 * e / 255.0);  // amplified
      p[0] = 255;
      p[1] = p[2] = static_cast<std::uint8_t>(255 * (1 - a));
    } else if (e > 0) {
      p[0] = 255;
      p[1] = 210;
      p[2] = 80;
    } else {
      p[0] = p[1] = p[2] = faded;
    }
  }
  return out;
}

}  // namespace loci
