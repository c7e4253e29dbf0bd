/// @file test_referee_cli.cpp
/// @brief Scenes a referee would try, each for one promise of the figures (tests/README.md):
/// a layout that scales, levels told apart, statements where the picture alone would mislead,
/// a step reported, curves whole.
#include <gtest/gtest.h>
#include <unistd.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>

#include <array>
#include <cmath>
#include <filesystem>

#include "compare/image_metric.hpp"
#include "run_loci.hpp"

namespace loci {
namespace {

namespace fs = std::filesystem;
using test::runLoci;
const std::string kReferee = LOCI_TEST_DATA "/scenes/referee/";

class RefereeScenes : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("loci-referee-test-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::vector<std::string> arguments{"render"};
    for (const char* name :
         {"singular_design", "untitled_mixed", "four_panels_odd_ranges", "large", "large_1x",
          "several_levels", "unreached_level", "uneven_step", "normalised_rotvec", "six_panels",
          "small_one_panel", "gimbal_lock_plane"})
      arguments.push_back(kReferee + name + ".toml");
    for (const char* a : {"-o", "", "-j", "2"}) arguments.emplace_back(a);
    arguments[arguments.size() - 3] = dir_.string();
    result_ = runLoci(arguments);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static RgbImage read(const std::string& name) {
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName((dir_ / (name + ".png")).c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    RgbImage out{dims[0], dims[1], {}};
    vtkDataArray* pixels = image->GetPointData()->GetScalars();
    out.rgb.resize(static_cast<std::size_t>(dims[0]) * dims[1] * 3);
    for (int y = 0; y < dims[1]; ++y)  // VTK's rows run from the bottom
      for (int x = 0; x < dims[0]; ++x)
        for (int c = 0; c < 3; ++c)
          out.rgb[3 * (static_cast<std::size_t>(dims[1] - 1 - y) * dims[0] + x) + c] =
              static_cast<std::uint8_t>(pixels->GetComponent(y * dims[0] + x, c));
    return out;
  }

  /// Pixels within `tolerance` (each channel, 0–255) of the colour `rgb` (0–1).
  static long pixelsNear(const RgbImage& image, const std::array<double, 3>& rgb,
                         int tolerance = 12) {
    long n = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const std::uint8_t* p = image.pixel(x, y);
        bool near = true;
        for (int c = 0; c < 3; ++c) near = near && std::abs(p[c] - 255.0 * rgb[c]) <= tolerance;
        n += near;
      }
    return n;
  }

  static inline fs::path dir_;
  static inline test::RunResult result_;
};

// The palette of the actuator lengths (Okabe & Ito): blue, vermillion, bluish green.
constexpr std::array<double, 3> kBlue{0.0, 0.447, 0.698}, kVermillion{0.835, 0.369, 0.0},
    kGreen{0.0, 0.620, 0.451};

TEST_F(RefereeScenes, AllRenderAndSayWhatThePictureCannot) {
  EXPECT_EQ(result_.exitStatus, 0) << result_.err;
  // Item 4: statements on stderr as well as in the panel.
  EXPECT_NE(result_.err.find("loci: unreached_level: panels[0]: L₁ = 10000 mm is not reached: "
                             "L₁ spans 231.1–754.6 mm"),
            std::string::npos)
      << result_.err;
  EXPECT_NE(result_.err.find("loci: singular_design: panels[1]: det D_ω = 0 everywhere: the "
                             "design is architecturally singular"),
            std::string::npos)
      << result_.err;
  // Only the parametrisation is singular on all of θ2 = 90°: said so, not blamed on the design.
  EXPECT_NE(result_.err.find("loci: gimbal_lock_plane: panels[1]: det D = 0 everywhere on this "
                             "plane, as det E = 0: the parametrisation is singular at every pose "
                             "shown"),
            std::string::npos)
      << result_.err;
  // Item 7: the step that does not divide its range.
  EXPECT_NE(result_.err.find("uneven_step.toml: plane.u: 34 samples at 3.0303°, as 100° is not a "
                             "multiple of the step 3°"),
            std::string::npos)
      << result_.err;
  // Scenes with nothing to say say nothing.
  EXPECT_EQ(result_.err.find("several_levels:"), std::string::npos) << result_.err;
}

// Item 1: a figure at 3× the pixels, scaled down, looks like the 1× figure. (A layout in fixed
// pixels scores 1.0 here: its text is a third of the size and everything else moves.)
TEST_F(RefereeScenes, AFigureAtThreeTimesThePixelsScaledDownLooksTheSame) {
  const RgbImage large = read("large"), small = read("large_1x");
  ASSERT_EQ(large.width, 3 * small.width);
  ASSERT_EQ(large.height, 3 * small.height);
  RgbImage down{small.width, small.height, std::vector<std::uint8_t>(small.rgb.size())};
  for (int y = 0; y < small.height; ++y)
    for (int x = 0; x < small.width; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < 3; ++dy)
          for (int dx = 0; dx < 3; ++dx) sum += large.pixel(3 * x + dx, 3 * y + dy)[c];
        down.rgb[3 * (static_cast<std::size_t>(y) * small.width + x) + c] =
            static_cast<std::uint8_t>((sum + 4) / 9);
      }
  const ImageDifference d = compareImages(down, small, {.shift = 2, .colourTolerance = 64});
  std::printf("large scaled down against 1x: local change %.4f, %ld pixels changed\n",
              d.localChange, d.changedPixels);
  EXPECT_LT(static_cast<double>(d.changedPixels) / (small.width * small.height), 0.01);
  EXPECT_LT(d.localChange, 0.5);
}

// Item 3: several levels in colours apart from L1–L3's (and no L1–L3 colour drawn at all).
TEST_F(RefereeScenes, SeveralLevelsAreInColoursApartFromTheLengths) {
  const RgbImage image = read("several_levels");
  EXPECT_GT(pixelsNear(image, {0.22, 0.0, 0.33}), 200);   // the lowest level
  EXPECT_GT(pixelsNear(image, {0.85, 0.37, 0.63}), 200);  // the highest
  for (const auto& colour : {kBlue, kVermillion, kGreen}) EXPECT_EQ(pixelsNear(image, colour), 0);
}

// Item 4: a design singular everywhere draws no blue loci, and its key does not claim any.
TEST_F(RefereeScenes, ASingularDesignClaimsNoLoci) {
  const RgbImage image = read("singular_design");
  EXPECT_EQ(pixelsNear(image, kBlue), 0);
  EXPECT_GT(pixelsNear(image, {0.55, 0.55, 0.55}, 6), 500);  // the grey lines of det E = 0
}

// Item 1: text scales with the figure, and stays clear of the edges: the outermost columns and
// rows of every figure are white.
TEST_F(RefereeScenes, NothingTouchesTheEdges) {
  for (const char* name : {"four_panels_odd_ranges", "normalised_rotvec", "untitled_mixed",
                           "several_levels", "large", "six_panels", "small_one_panel"}) {
    const RgbImage image = read(name);
    long dark = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x : {0, 1, image.width - 2, image.width - 1})
        dark += image.pixel(x, y)[0] < 200 || image.pixel(x, y)[2] < 200;
    for (int x = 0; x < image.width; ++x)
      for (int y : {0, 1, image.height - 2, image.height - 1})
        dark += image.pixel(x, y)[0] < 200 || image.pixel(x, y)[2] < 200;
    EXPECT_EQ(dark, 0) << name;
  }
}

}  // namespace
}  // namespace loci
