/// @file test_compare_figures.cpp
/// @brief The metric on real figures: a committed baseline against itself, with a missing
/// 40-pixel piece of a curve, and shifted by one pixel; and PNG files that are not PNGs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/input_error.hpp"
#include "render/png_image.hpp"

namespace loci {
namespace {

constexpr double kThreshold = 0.02;
const std::string kFigures = LOCI_FIGURES;

/// Whitens up to `length` pixels of the first curve (Okabe–Ito blue) found scanning the rows
/// from `fromY`, within `length` columns of it: a missing piece of a contour line.
int erasePieceOfCurve(RgbImage& im, int fromY, int length) {
  for (int y = fromY; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      if (!(p[0] < 60 && p[1] > 90 && p[1] < 140 && p[2] > 150)) continue;
      int erased = 0;
      for (int yy = std::max(0, y - length / 2); yy < std::min(im.height, y + length / 2); ++yy)
        for (int xx = std::max(0, x - length / 2); xx < std::min(im.width, x + length / 2); ++xx) {
          std::uint8_t* q = im.rgb.data() + 3 * (static_cast<std::size_t>(yy) * im.width + xx);
          if (q[2] > q[0] + 40) {  // bluish: part of the curve or its anti-aliased edge
            q[0] = q[1] = q[2] = 255;
            ++erased;
          }
        }
      return erased;
    }
  return 0;
}

TEST(CompareFigures, ABaselineMatchesItself) {
  const RgbImage fig = readPng(kFigures + "/fig08.png");
  EXPECT_EQ(compareImages(fig, fig).localChange, 0.0);
}

TEST(CompareFigures, AMissingPieceOfACurveIsCaught) {
  const RgbImage baseline = readPng(kFigures + "/fig08.png");
  RgbImage broken = baseline;
  ASSERT_GT(erasePieceOfCurve(broken, 300, 40), 40);
  const ImageDifference d = compareImages(broken, baseline);
  EXPECT_GT(d.localChange, kThreshold);
  std::printf("fig08 with a 40-pixel piece of a curve missing: local change %.4f\n", d.localChange);
}

TEST(CompareFigures, AOnePixelShiftOfAFigureIsTolerated) {
  const RgbImage baseline = readPng(kFigures + "/fig02.png");
  RgbImage shifted = baseline;
  for (int y = 0; y < baseline.height; ++y)
    for (int x = 1; x < baseline.width; ++x)
      std::copy_n(baseline.pixel(x - 1, y), 3,
                  shifted.rgb.data() + 3 * (static_cast<std::size_t>(y) * baseline.width + x));
  const ImageDifference d = compareImages(shifted, baseline);
  EXPECT_LE(d.localChange, kThreshold);
  std::printf("fig02 shifted by one pixel: local change %.4f\n", d.localChange);
}

TEST(CompareFigures, FilesThatAreNotPngsAreRefused) {
  const auto file = std::filesystem::temp_directory_path() / "loci-not-a-png.png";
  { std::ofstream(file) << "GIF89a, not a PNG"; }
  EXPECT_THROW(readPng(file), InputError);
  EXPECT_THROW(readPng("/nonexistent/figure.png"), InputError);
  std::filesystem::remove(file);
}

TEST(CompareFigures, EncodingAndReadingBackIsLossless) {
  const RgbImage fig = readPng(kFigures + "/fig05.png");
  const auto file = std::filesystem::temp_directory_path() / "loci-roundtrip.png";
  { std::ofstream(file, std::ios::binary) << encodePng(fig); }
  const RgbImage back = readPng(file);
  EXPECT_EQ(back.width, fig.width);
  EXPECT_EQ(back.height, fig.height);
  EXPECT_EQ(back.rgb, fig.rgb);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace loci
