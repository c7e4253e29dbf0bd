/// @file image_metric.hpp
/// @brief How far a rendered figure is from its baseline: a local measure that catches a
/// small defect (a 40 × 40 patch, a missing piece of a curve, a wrong label) and tolerates
/// 1-pixel shifts and faint anti-aliasing differences. Plain RGB buffers; no VTK.
#pragma once

#include <cstdint>
#include <vector>

namespace loci {

/// An 8-bit RGB image, rows from the top, 3 bytes a pixel.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;

  const std::uint8_t* pixel(int x, int y) const {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x);
  }
};

/// The parameters of the metric (tests/README.md says why these).
struct CompareSettings {
  int shift = 1;             ///< a pixel may match its baseline this many pixels away
  int colourTolerance = 24;  ///< per-channel difference (0–255) below which a pixel is unchanged
  int window = 20;           ///< side of the square window of the local measure (pixels)
};

struct ImageDifference {
  bool sameSize = false;
  /// The metric: the largest fraction of changed pixels in any window × window square.
  double localChange = 0;
  int worstX = 0, worstY = 0;       ///< top-left corner of that window
  long changedPixels = 0;           ///< over the whole image
  double rms = 0;                   ///< RMS of the per-pixel error, 0–255 (for information)
  std::vector<std::uint8_t> error;  ///< per-pixel error 0–255, after the shift tolerance
};

/// Per pixel, the error is the smallest max-channel difference between the pixel and any
/// pixel of the other image within `shift`, taken both ways (image → baseline and baseline →
/// image, so that something missing and something added both count). A pixel has changed when
/// its error exceeds `colourTolerance`. Images of different sizes differ, with localChange 1.
ImageDifference compareImages(const RgbImage& image, const RgbImage& baseline,
                              const CompareSettings& settings = {});

/// A picture of the difference for people: the baseline faded to light grey, changed pixels in
/// red (brighter the larger the error), faint ones in yellow.
RgbImage differenceImage(const RgbImage& baseline, const ImageDifference& difference,
                         const CompareSettings& settings = {});

}  // namespace loci
