/// @file test_image_metric.cpp
/// @brief The image metric on synthetic images: what it must tolerate (identical, a 1-pixel
/// shift, faint colour noise, a lone pixel) and what it must catch (a 40 × 40 patch, a missing
/// 40-pixel piece of a line, a 3-pixel shift, a different size).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "compare/image_metric.hpp"

namespace loci {
namespace {

constexpr double kThreshold = 0.02;  // loci compare's default

void setPixel(RgbImage& im, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  std::uint8_t* p = im.rgb.data() + 3 * (static_cast<std::size_t>(y) * im.width + x);
  p[0] = r;
  p[1] = g;
  p[2] = b;
}

/// A figure-like image: white margins, a gradient band, a frame and a 2-pixel diagonal curve,
/// drawn with an offset (dx, dy).
RgbImage synthetic(int dx = 0, int dy = 0, int w = 300, int h = 200) {
  RgbImage im{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3, 255)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int X = x - dx, Y = y - dy;
      if (Y > 20 && Y < 60 && X > 10 && X < 290)
        setPixel(im, x, y, static_cast<std::uint8_t>(X % 256), 80, 200);
      if (X == 30 || X == 270 || Y == 80 || Y == 190) setPixel(im, x, y, 0, 0, 0);
      if (Y > 80 && std::abs(Y - 80 - X / 3) <= 1) setPixel(im, x, y, 0, 114, 178);
    }
  return im;
}

TEST(ImageMetric, IdenticalImagesMatchExactly) {
  const ImageDifference d = compareImages(synthetic(), synthetic());
  EXPECT_TRUE(d.sameSize);
  EXPECT_EQ(d.localChange, 0.0);
  EXPECT_EQ(d.changedPixels, 0);
  EXPECT_EQ(d.rms, 0.0);
}

TEST(ImageMetric, AOnePixelShiftIsTolerated) {
  for (const auto& [dx, dy] : {std::pair{1, 0}, {0, 1}, {1, 1}, {-1, 0}}) {
    const ImageDifference d = compareImages(synthetic(dx, dy), synthetic());
    EXPECT_LE(d.localChange, kThreshold) << dx << ", " << dy;
  }
}

TEST(ImageMetric, AThreePixelShiftIsCaught) {
  EXPECT_GT(compareImages(synthetic(3, 0), synthetic()).localChange, kThreshold);
}

TEST(ImageMetric, FaintColourNoiseIsTolerated) {
  RgbImage noisy = synthetic();
  for (std::size_t k = 0; k < noisy.rgb.size(); k += 7)
    noisy.rgb[k] = static_cast<std::uint8_t>(std::clamp(noisy.rgb[k] + (k % 2 ? 10 : -10), 0, 255));
  const ImageDifference d = compareImages(noisy, synthetic());
  EXPECT_EQ(d.localChange, 0.0);
  EXPECT_GT(d.rms, 0.0);
}

TEST(ImageMetric, ALonePixelIsBelowTheThreshold) {
  RgbImage one = synthetic();
  setPixel(one, 150, 120, 255, 0, 0);
  const ImageDifference d = compareImages(one, synthetic());
  EXPECT_EQ(d.changedPixels, 1);
  EXPECT_DOUBLE_EQ(d.localChange, 1.0 / 400);
  EXPECT_LE(d.localChange, kThreshold);
}

TEST(ImageMetric, AFortyPixelPatchIsCaught) {
  RgbImage patched = synthetic();
  for (int y = 100; y < 140; ++y)
    for (int x = 150; x < 190; ++x) setPixel(patched, x, y, 200, 200, 200);
  const ImageDifference d = compareImages(patched, synthetic());
  EXPECT_DOUBLE_EQ(d.localChange, 1.0);
  EXPECT_GE(d.worstX, 150);
  EXPECT_LE(d.worstX, 170);
}

TEST(ImageMetric, AMissingFortyPixelPieceOfALineIsCaught) {
  RgbImage broken = synthetic();
  for (int y = 0; y < broken.height; ++y)
    for (int x = 120; x < 160; ++x) {
      const std::uint8_t* p = broken.pixel(x, y);
      if (p[0] == 0 && p[1] == 114) setPixel(broken, x, y, 255, 255, 255);
    }
  const ImageDifference d = compareImages(broken, synthetic());
  EXPECT_GT(d.localChange, kThreshold);
  EXPECT_GT(d.localChange, 0.05);
}

TEST(ImageMetric, ImagesOfDifferentSizesDiffer) {
  const ImageDifference d = compareImages(synthetic(0, 0, 300, 201), synthetic());
  EXPECT_FALSE(d.sameSize);
  EXPECT_EQ(d.localChange, 1.0);
}

TEST(ImageMetric, TheDifferencePictureMarksChangedPixelsInRed) {
  RgbImage patched = synthetic();
  for (int y = 100; y < 140; ++y)
    for (int x = 150; x < 190; ++x) setPixel(patched, x, y, 0, 0, 0);
  const RgbImage baseline = synthetic();
  const RgbImage picture = differenceImage(baseline, compareImages(patched, baseline));
  ASSERT_EQ(picture.width, baseline.width);
  ASSERT_EQ(picture.height, baseline.height);
  const std::uint8_t* changed = picture.pixel(170, 120);
  EXPECT_EQ(changed[0], 255);
  EXPECT_LT(changed[1], 60);
  const std::uint8_t* unchanged = picture.pixel(5, 5);
  EXPECT_EQ(unchanged[0], unchanged[1]);  // faded grey
  EXPECT_GT(unchanged[0], 200);
}

// The colours docs/compare.md and tests/README.md document: faded grey for error 0 (also for a pixel
// that matches one a pixel away), yellow (255, 210, 80) for 1–24 (within the colour
// tolerance, not counted), red above 24, pale at 25 (255, 78, 78) and full from 51.
TEST(ImageMetric, TheDifferencePictureColoursEachPixelByItsError) {
  const RgbImage baseline = synthetic();
  RgbImage changed = synthetic();
  const int errors[] = {1, 10, 24, 25, 50, 51, 200};
  for (int k = 0; k < 7; ++k) {  // lone pixels of the white margin, 4 apart
    const auto v = static_cast<std::uint8_t>(255 - errors[k]);
    setPixel(changed, 4 + 4 * k, 6, v, v, v);
  }
  const ImageDifference d = compareImages(changed, baseline);
  EXPECT_EQ(d.changedPixels, 4);  // 25, 50, 51 and 200
  const RgbImage picture = differenceImage(baseline, d);
  const auto colour = [&](int x, int y) {
    const std::uint8_t* p = picture.pixel(x, y);
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  const std::array<int, 3> yellow{255, 210, 80}, red{255, 0, 0};
  EXPECT_EQ(colour(4, 6), yellow);
  EXPECT_EQ(colour(8, 6), yellow);
  EXPECT_EQ(colour(12, 6), yellow);
  EXPECT_EQ(colour(16, 6)[0], 255);
  EXPECT_NEAR(colour(16, 6)[1], 78, 1);  // 255 (1 − (0.4 + 3 · 25 / 255))
  EXPECT_EQ(colour(16, 6)[1], colour(16, 6)[2]);
  EXPECT_NEAR(colour(20, 6)[1], 3, 1);
  EXPECT_EQ(colour(24, 6), red);
  EXPECT_EQ(colour(28, 6), red);
  // Between them, faded grey (white stays white).
  EXPECT_EQ(colour(6, 6), (std::array<int, 3>{255, 255, 255}));
  // A whole image shifted by one pixel: every pixel matches one a pixel away, all grey.
  const RgbImage shifted = differenceImage(baseline, compareImages(synthetic(1, 0), baseline));
  for (std::size_t k = 0; k < shifted.rgb.size(); k += 3)
    ASSERT_TRUE(shifted.rgb[k] == shifted.rgb[k + 1] && shifted.rgb[k + 1] == shifted.rgb[k + 2])
        << "pixel " << k / 3 << " is not grey";
}

}  // namespace
}  // namespace loci
