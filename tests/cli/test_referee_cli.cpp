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
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "compare/image_metric.hpp"
#include "run_loci.hpp"

namespace loci {
namespace {

namespace fs = std::filesystem;
using test::readFile;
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
          "small_one_panel", "gimbal_lock_plane", "small_400x300", "smallest_200x200"})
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
  for (const char* name :
       {"four_panels_odd_ranges", "normalised_rotvec", "untitled_mixed", "several_levels", "large",
        "six_panels", "small_one_panel", "small_400x300", "smallest_200x200"}) {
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

/// A text of an SVG figure: its runs joined (a subscript's too), and its box, x0, y0 (top), x1,
/// y1 in pixels, from each run's baseline, width (textLength) and size (glyphs from 0.75 of the
/// size above the baseline to 0.2 below).
struct SvgText {
  std::string text;
  double size;
  std::array<double, 4> box;
};

std::vector<SvgText> svgTexts(const fs::path& file) {
  static const std::regex run(
      R"re(<g transform="translate\(([-0-9.]+) ([-0-9.]+)\)"><text [^>]*font-size="([0-9.]+)")re"
      R"re([^>]*textLength="([0-9.]+)"[^>]*>([^<]*)</text>)re");
  std::vector<SvgText> texts;
  std::istringstream lines(readFile(file));
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (line.size() >= 2000 || !std::regex_search(line, m, run)) continue;
    const double x = std::stod(m[1]), y = std::stod(m[2]), size = std::stod(m[3]),
                 width = std::stod(m[4]);
    const std::array<double, 4> box{x, y - 0.75 * size, x + width, y + 0.2 * size};
    // A run that starts where the last ended, on about its line: the same text.
    if (!texts.empty() && std::abs(x - texts.back().box[2]) < 1.5 &&
        std::abs(y - texts.back().box[3] + 0.2 * texts.back().size) < 0.5 * texts.back().size) {
      SvgText& t = texts.back();
      t.text += m[5].str();
      t.box = {std::min(t.box[0], box[0]), std::min(t.box[1], box[1]), std::max(t.box[2], box[2]),
               std::max(t.box[3], box[3])};
      continue;
    }
    texts.push_back({m[5].str(), size, box});
  }
  return texts;
}

/// Pairs of texts whose boxes overlap by more than half a pixel each way.
std::vector<std::string> overlapping(const std::vector<SvgText>& texts) {
  std::vector<std::string> found;
  for (std::size_t a = 0; a < texts.size(); ++a)
    for (std::size_t b = a + 1; b < texts.size(); ++b) {
      const auto& p = texts[a].box;
      const auto& q = texts[b].box;
      // The next run of one label (a superscript after its base) starts where the last ends.
      if (b == a + 1 && std::abs(q[0] - p[2]) < 2) continue;
      if (std::min(p[2], q[2]) - std::max(p[0], q[0]) > 0.5 &&
          std::min(p[3], q[3]) - std::max(p[1], q[1]) > 0.5)
        found.push_back("'" + texts[a].text + "' and '" + texts[b].text + "'");
    }
  return found;
}

std::string joined(const std::vector<std::string>& list) {
  std::string s;
  for (const std::string& x : list) s += x + "; ";
  return s;
}

/// Renders referee scenes as SVG (and PNG) into a directory of their own.
fs::path renderedAsSvg(const std::vector<std::string>& names, const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("loci-referee-svg-" + tag + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<std::string> arguments{"render"};
  for (const std::string& n : names) arguments.push_back(kReferee + n + ".toml");
  for (const char* a : {"--format", "svg,png", "-o"}) arguments.emplace_back(a);
  arguments.push_back(dir.string());
  const test::RunResult r = runLoci(arguments);
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  return dir;
}

// Issue 21, item 3 (3D axes seen end-on): the texts of a 3D panel are part of its picture in
// an SVG, so the end-on cameras are checked on the boxes the axes box places
// (render/test_axes_box.cpp, AxesBox.SeenEndOnNoLabelOrTitlePrintsOverAnother) and by the image
// test of referee/end_on_cameras.

// Issue 21, item 9: figures of 400 × 300 and 200 × 200 pixels render, their labels at least
// 8 pixels high and apart (nothing within 2 pixels of the edge: NothingTouchesTheEdges).
TEST(RefereeSmall, SmallFiguresKeepTheirTextReadableAndApart) {
  const fs::path dir = renderedAsSvg({"small_400x300", "smallest_200x200"}, "small");
  for (const char* name : {"small_400x300", "smallest_200x200"}) {
    const std::vector<SvgText> texts = svgTexts(dir / (std::string(name) + ".svg"));
    EXPECT_GE(texts.size(), 8u) << name;
    EXPECT_EQ(overlapping(texts), std::vector<std::string>{})
        << name << ": " << joined(overlapping(texts));
    const double width = std::string(name) == "small_400x300" ? 400 : 200;
    for (const SvgText& t : texts) {
      EXPECT_GE(t.size, 5.5) << name << ": '" << t.text << "'";  // a subscript: 0.7 × 8
      EXPECT_GE(t.box[0], 2) << name << ": '" << t.text << "'";
      EXPECT_LE(t.box[2], width - 2) << name << ": '" << t.text << "'";
    }
  }
  fs::remove_all(dir);
}

// Issue 21, item 8: six panels in a figure 1000 pixels wide lie in two columns (three rows);
// in cells so much taller than wide, the 3D plot takes the cell's width and its colour bar
// lies under it, across; panels over the same θ range share their tick step.
TEST(RefereeSixPanels, TwoColumnsColourBarUnderAndSharedTicks) {
  const fs::path dir = renderedAsSvg({"six_panels", "four_panels_odd_ranges"}, "six");
  const std::vector<SvgText> texts = svgTexts(dir / "six_panels.svg");
  EXPECT_EQ(overlapping(texts), std::vector<std::string>{}) << joined(overlapping(texts));
  // Labels of the second column start right of the middle.
  int right = 0;
  for (const SvgText& t : texts) right += t.box[0] > 505;
  EXPECT_GT(right, 20);
  // One step for θ1 and θ2 in all six panels, 90° (3D plots that fill their cells leave their
  // labels the room; 180° before): every multiple of it on the 8 axes of the contour panels
  // (the 3D plots are pictures in the SVG), and no other.
  std::map<std::string, int> thetaLabels;
  for (const SvgText& t : texts) ++thetaLabels[t.text];
  for (const char* label : {"90", "180", "270", "360"}) EXPECT_EQ(thetaLabels[label], 8);
  EXPECT_EQ(thetaLabels["0"], 9);  // and the colour bar's middle
  for (const char* label : {"60", "120", "240", "300"}) EXPECT_EQ(thetaLabels[label], 0);
  // The det D plot's colour bar: one horizontal gradient, wider than half its cell (500).
  const std::string all = readFile(dir / "six_panels.svg");
  const std::size_t at = all.find("<linearGradient ");
  ASSERT_NE(at, std::string::npos);
  const std::string tag = all.substr(at, all.find('>', at) - at);
  const auto attribute = [&](const std::string& name) {
    const std::size_t k = tag.find(" " + name + "=\"");
    return k == std::string::npos ? std::nan("") : std::stod(tag.substr(k + name.size() + 3));
  };
  EXPECT_EQ(attribute("y1"), 0) << tag;
  EXPECT_EQ(attribute("y2"), 0) << tag;
  EXPECT_GT(attribute("x2") - attribute("x1"), 250) << tag;
  EXPECT_EQ(all.find("<linearGradient ", at + 1), std::string::npos) << "a second colour bar";
  // Its ramp runs from the cool end at the left (offset 0, −2 × 10¹⁶ mm⁶) to the warm end at the
  // right (offset 1): the first stop blue, the last red.
  const std::size_t end = all.find("</linearGradient>", at);
  const std::size_t first = all.find("stop-color=\"#", at), last = all.rfind("stop-color=\"#", end);
  ASSERT_LT(first, end);
  const auto rgb = [&](std::size_t k) {
    const std::string hex = all.substr(k + 13, 6);
    return std::array<int, 3>{std::stoi(hex.substr(0, 2), nullptr, 16),
                              std::stoi(hex.substr(2, 2), nullptr, 16),
                              std::stoi(hex.substr(4, 2), nullptr, 16)};
  };
  EXPECT_GT(rgb(first)[2], rgb(first)[0] + 80) << all.substr(first, 22);
  EXPECT_GT(rgb(last)[0], rgb(last)[2] + 80) << all.substr(last, 22);
  EXPECT_NE(all.find("<stop offset=\"0\" ", at), std::string::npos);
  // The odd ranges: θ₃ over [0°, 1440°] in two contour panels and two 3D boxes, one step for
  // all: the same labels of θ₃ wherever it is labelled (each a multiple of the one step).
  const std::vector<SvgText> odd = svgTexts(dir / "four_panels_odd_ranges.svg");
  EXPECT_EQ(overlapping(odd), std::vector<std::string>{}) << joined(overlapping(odd));
  std::map<std::string, int> counts;
  for (const SvgText& t : odd)
    if (t.text == "360" || t.text == "720" || t.text == "1080" || t.text == "1440" ||
        t.text == "180" || t.text == "540" || t.text == "240" || t.text == "480")
      ++counts[t.text];
  std::string seen;
  for (const auto& [label, n] : counts) seen += label + "×" + std::to_string(n) + " ";
  // Whatever the step, every axis over [0°, 1440°] shows the same labels: counts agree.
  for (const auto& [label, n] : counts) EXPECT_EQ(n, counts.begin()->second) << seen;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace loci
