/// @file test_layout_cli.cpp
/// @brief What a figure draws, read off its SVG as geometry (issue "figures a reader can trust"):
/// no text run over another or over a disc (a mark, a crossing, a meeting point), statements
/// outside every plot's frame, marks numbered and in the key, the key naming only curve families
/// with ink of their own, and level 0 of a determinant drawn as the singularity loci are.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "run_loci.hpp"

namespace loci {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::runLoci;

struct Box {
  double x0, y0, x1, y1;  ///< page pixels, y down
  bool overlaps(const Box& o, double shrink) const {
    return x0 + shrink < o.x1 - shrink && o.x0 + shrink < x1 - shrink &&
           y0 + shrink < o.y1 - shrink && o.y0 + shrink < y1 - shrink;
  }
};

/// A text run of the SVG with the box of its ink: from its baseline up 0.76 of its size (DejaVu
/// Sans's capitals) and down 0.24 (its descenders), as wide as its textLength; turned a quarter
/// for the vertical axis's title.
struct TextRun {
  std::string text, fill;
  Box box;
};

std::vector<TextRun> textRuns(const std::string& svg) {
  std::vector<TextRun> found;
  static const std::regex run(
      R"re(<g transform="translate\(([-0-9.e]+) ([-0-9.e]+)\)( rotate\(([-0-9.e]+)\))?"><text [^>]*font-size="([0-9.e]+)"[^>]*textLength="([0-9.e]+)"[^>]*fill="(#[0-9a-f]{6})">([^<]*)</text>)re");
  std::istringstream lines(svg);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (line.size() > 2000 || !std::regex_search(line, m, run)) continue;
    const double x = std::stod(m[1]), y = std::stod(m[2]), size = std::stod(m[5]),
                 w = std::stod(m[6]);
    const double rotate = m[4].matched ? std::stod(m[4]) : 0;
    const double up = 0.76 * size, down = 0.24 * size;
    Box b{x, y - up, x + w, y + down};
    if (std::abs(rotate + 90) < 1e-9) b = {x - up, y - w, x + down, y};  // reads upwards
    found.push_back({m[8], m[7], b});
  }
  return found;
}

/// The bounding boxes of the filled paths of many vertices (discs) and of each plot's frame.
struct Shapes {
  std::vector<Box> discs, frames;
};

Box boundsOf(const std::string& d) {
  std::string s = d;
  for (char& ch : s)
    if (ch == 'M' || ch == 'L' || ch == 'Z') ch = ' ';
  std::istringstream in(s);
  Box b{1e300, 1e300, -1e300, -1e300};
  for (double x, y; in >> x >> y;)
    b = {std::min(b.x0, x), std::min(b.y0, y), std::max(b.x1, x), std::max(b.y1, y)};
  return b;
}

/// The value of attribute `name` in an SVG element's text, or "" (read by hand: std::regex
/// recurses once a character, and a curve's path is many thousands of characters long).
std::string attribute(const std::string& element, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = element.find(key);
  if (at == std::string::npos) return "";
  const std::size_t from = at + key.size();
  return element.substr(from, element.find('"', from) - from);
}

/// Every <path ...> element of the SVG, one a line.
std::vector<std::string> pathElements(const std::string& svg) {
  std::vector<std::string> found;
  std::istringstream lines(svg);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("<path ", 0) == 0 || line.find("<path ") != std::string::npos)
      found.push_back(line.substr(line.find("<path ")));
  return found;
}

Shapes shapes(const std::string& svg) {
  Shapes found;
  bool inPlot = false;
  std::istringstream lines(svg);
  for (std::string line; std::getline(lines, line);) {
    // A plot's frame is its group's frame segments together (its ticks lie inside the box).
    if (line.rfind("<g class=\"plot\"", 0) == 0) inPlot = false;
    const std::size_t at = line.find("<path ");
    if (at == std::string::npos) continue;
    const std::string element = line.substr(at);
    const std::string d = attribute(element, "d"), fill = attribute(element, "fill");
    if (attribute(element, "class") == "frame") {
      const Box b = boundsOf(d);
      if (!inPlot) found.frames.push_back(b);
      Box& f = found.frames.back();
      f = {std::min(f.x0, b.x0), std::min(f.y0, b.y0), std::max(f.x1, b.x1), std::max(f.y1, b.y1)};
      inPlot = true;
    } else if (!fill.empty() && fill != "none" && std::count(d.begin(), d.end(), 'L') >= 16) {
      found.discs.push_back(boundsOf(d));
    }
  }
  return found;
}

/// The curves' stroke colours, as the SVG draws them.
std::vector<std::string> curveColours(const std::string& svg) {
  std::vector<std::string> found;
  for (const std::string& element : pathElements(svg))
    if (attribute(element, "class") == "curve") found.push_back(attribute(element, "stroke"));
  return found;
}

bool hasRun(const std::vector<TextRun>& runs, const std::string& text,
            const std::string& fill = "") {
  return std::any_of(runs.begin(), runs.end(), [&](const TextRun& r) {
    return r.text.find(text) != std::string::npos && (fill.empty() || r.fill == fill);
  });
}

class LayoutCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("loci-layout-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Renders `toml` as NAME.toml to SVG and returns the SVG.
  std::string render(const std::string& name, const std::string& toml) {
    std::ofstream(dir_ / (name + ".toml")) << toml;
    const auto r = runLoci(
        {"render", (dir_ / (name + ".toml")).string(), "-o", dir_.string(), "--format", "svg"});
    EXPECT_EQ(r.exitStatus, 0) << r.err;
    return readFile(dir_ / (name + ".svg"));
  }
  std::string renderFile(const fs::path& scene) {
    const auto r = runLoci({"render", scene.string(), "-o", dir_.string(), "--format", "svg"});
    EXPECT_EQ(r.exitStatus, 0) << r.err;
    return readFile(dir_ / (scene.stem().string() + ".svg"));
  }

  /// Nothing printed over anything: no two text runs' ink boxes meet, and no text run meets a
  /// disc (half a pixel's grace for antialiased edges that touch).
  static void expectNothingOverlaps(const std::string& svg, const std::string& what) {
    const std::vector<TextRun> runs = textRuns(svg);
    const Shapes s = shapes(svg);
    ASSERT_GT(runs.size(), 10u) << what;
    for (std::size_t a = 0; a < runs.size(); ++a) {
      for (std::size_t b = a + 1; b < runs.size(); ++b) {
        // The next run of the same label (a subscript after its base) starts where it ends.
        if (b == a + 1 && std::abs(runs[b].box.x0 - runs[a].box.x1) < 1.5) continue;
        EXPECT_FALSE(runs[a].box.overlaps(runs[b].box, 0.5))
            << what << ": \"" << runs[a].text << "\" over \"" << runs[b].text << "\"";
      }
      for (const Box& disc : s.discs)
        EXPECT_FALSE(runs[a].box.overlaps(disc, 0.5))
            << what << ": \"" << runs[a].text << "\" over a disc at (" << disc.x0 << ", " << disc.y0
            << ")";
    }
  }

  fs::path dir_;
};

TEST_F(LayoutCli, AStatementStandsOutsideThePlotAndMarksAreNumberedClearOfTheTicks) {
  // A level never reached, a mark on the frame's corner and one inside: the statement above
  // the frame, the marks' numbers beside them, the corner mark clear of the "0" tick labels.
  const std::string svg = render("corner", R"(size = [800, 900]
[plane]
fixed = "theta1"
value = 30
step = 2
[[panels]]
kind = "contour"
fields = ["L1"]
levels = [5000]
marks = [[30, 0, 0], [30, 130, 230]]
)");
  const std::vector<TextRun> runs = textRuns(svg);
  const Shapes s = shapes(svg);
  ASSERT_EQ(s.frames.size(), 1u);
  ASSERT_EQ(s.discs.size(), 4u);  // each mark a ring: a black disc and a white one in it
  const Box& frame = s.frames[0];
  bool said = false;
  for (const TextRun& r : runs)
    if (r.text.find("is not reached") != std::string::npos) {
      said = true;
      EXPECT_LT(r.box.y1, frame.y0) << "the statement is not above the frame";
    }
  EXPECT_TRUE(said) << "the statement is not drawn";
  EXPECT_TRUE(hasRun(runs, "○ 1: (30°, 0°, 0°)"));
  EXPECT_TRUE(hasRun(runs, "○ 2: (30°, 130°, 230°)"));
  // Each mark's number inside the frame, beside its disc.
  for (const std::string number : {"1", "2"}) {
    const auto it = std::find_if(runs.begin(), runs.end(), [&](const TextRun& r) {
      return r.text == number && r.box.x0 >= frame.x0 && r.box.x1 <= frame.x1 &&
             r.box.y0 >= frame.y0 && r.box.y1 <= frame.y1;
    });
    EXPECT_NE(it, runs.end()) << "mark " << number << " is not numbered inside the frame";
  }
  expectNothingOverlaps(svg, "corner");
}

TEST_F(LayoutCli, AWidePanelsLongKeyStandsBesideThePlotAndASqueezedPlotIsSaid) {
  // Issue 21, item 8: in a panel much wider than high, eight levels and three marks make a
  // key of several rows; above the frame they would leave it less than 90 % of the height it
  // gets with the key in a column at its right.
  const std::string wide = R"(size = [1000, 420]
[plane]
fixed = "theta1"
value = 60
step = 4
[[panels]]
kind = "contour"
fields = ["L1"]
levels = [400, 450, 500, 550, 600, 650]
marks = [[60, 90, 90], [60, 180, 180], [60, 270, 270]]
)";
  const std::string svg = render("wide", wide);
  const std::vector<TextRun> runs = textRuns(svg);
  const Shapes s = shapes(svg);
  ASSERT_EQ(s.frames.size(), 1u);
  const Box& frame = s.frames[0];
  int beside = 0;
  for (const TextRun& r : runs)
    if (r.text.find("○ ") == 0 || r.text.find("━ L") == 0) {
      ++beside;
      EXPECT_GT(r.box.x0, frame.x1) << "'" << r.text << "' is not right of the frame";
      EXPECT_GE(r.box.y0, frame.y0 - 1) << "'" << r.text << "' starts above the frame's top";
      EXPECT_LE(r.box.y1, 420) << "'" << r.text << "' runs off the panel";
    }
  EXPECT_EQ(beside, 9) << "six levels and three marks in the key";
  // 270.5 pixels high; 238.3 with the key above it.
  EXPECT_GT(frame.y1 - frame.y0, 260) << "the frame is no taller than with the key above";
  expectNothingOverlaps(svg, "wide");
  // Where a key does not fit beside the plot either (statements too), it stands above it and
  // stderr says how small that leaves the plot.
  std::ofstream(dir_ / "squeezed.toml") << R"(size = [500, 300]
[plane]
fixed = "theta1"
value = 60
step = 4
[[panels]]
kind = "contour"
fields = ["L1"]
levels = [250, 290, 330, 370, 410, 450, 490, 530, 570, 610, 650, 690, 730, 750]
marks = [[60, 10, 10], [60, 20, 20], [60, 30, 30], [60, 40, 40], [60, 50, 50], [60, 60, 60]]
)";
  const auto r = runLoci({"render", (dir_ / "squeezed.toml").string(), "-o", dir_.string()});
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_NE(r.err.find("squeezed: panels[0]: its key (8 rows) is more than half as tall as its "
                       "plot, which is drawn 129 x 129 pixels"),
            std::string::npos)
      << r.err;
  // The wide figure says nothing of the kind.
  const auto w = runLoci({"render", (dir_ / "wide.toml").string(), "-o", dir_.string()});
  EXPECT_EQ(w.err.find("its key"), std::string::npos) << w.err;
}

TEST_F(LayoutCli, TheKeyNamesOnlyFamiliesWithInkOfTheirOwn) {
  // θ2 from 90° to 180°: det E = cos θ2 = 0 only along the frame's left edge; no grey entry.
  const std::string svg = render("edge", R"(size = [800, 900]
[plane]
fixed = "theta1"
value = 60
u = [90, 180]
step = 1
[[panels]]
kind = "contour"
fields = ["det_D"]
)");
  const std::vector<TextRun> runs = textRuns(svg);
  EXPECT_TRUE(hasRun(runs, " = 0: the manipulator", "#0072b2"));
  EXPECT_FALSE(hasRun(runs, "the parametrisation only"));
  // The whole plane: both are named, each in the colour it is drawn in.
  const std::string whole = render("whole", R"(size = [800, 900]
[plane]
fixed = "theta1"
value = 60
step = 1
[[panels]]
kind = "contour"
fields = ["det_D"]
)");
  const std::vector<TextRun> all = textRuns(whole);
  EXPECT_TRUE(hasRun(all, " = 0: the manipulator", "#0072b2"));
  EXPECT_TRUE(hasRun(all, "the parametrisation only", "#8c8c8c"));
}

TEST_F(LayoutCli, LevelZeroOfADeterminantIsDrawnAsTheLoci) {
  const std::string svg = render("levels", R"(size = [800, 900]
[plane]
fixed = "theta1"
value = 60
step = 2
[[panels]]
kind = "contour"
fields = ["det_D_omega"]
levels = [-1e15, 0, 1e15]
)");
  const std::vector<std::string> colours = curveColours(svg);
  const auto blue = std::count(colours.begin(), colours.end(), "#0072b2");
  EXPECT_GT(blue, 0) << "level 0 is not blue";
  EXPECT_GT(static_cast<long>(colours.size()), blue) << "the other levels are blue too";
  const std::vector<TextRun> runs = textRuns(svg);
  EXPECT_TRUE(hasRun(runs, " = 0: the manipulator", "#0072b2"));
  // The other two levels in the key, in colours of their own, neither blue nor grey.
  int others = 0;
  for (const TextRun& r : runs)
    if (r.text.find("×10") != std::string::npos || r.text.find("= −1") != std::string::npos ||
        r.text.find("= 1") != std::string::npos)
      others += r.fill != "#0072b2" && r.fill != "#8c8c8c" && r.fill != "#000000";
  EXPECT_GE(others, 2);
  expectNothingOverlaps(svg, "levels");
}

TEST_F(LayoutCli, MarksTakeTheirLabels) {
  const std::string svg = render("labelled", R"(size = [800, 900]
[plane]
fixed = "theta1"
value = 30
step = 2
[[panels]]
kind = "contour"
fields = ["det_D"]
marks = [[30, 130, 230], [30, 200, 100]]
labels = ["home", "goal"]
)");
  const std::vector<TextRun> runs = textRuns(svg);
  EXPECT_TRUE(hasRun(runs, "○ home: (30°, 130°, 230°)"));
  EXPECT_TRUE(hasRun(runs, "○ goal: (30°, 200°, 100°)"));
  EXPECT_TRUE(
      std::any_of(runs.begin(), runs.end(), [](const TextRun& r) { return r.text == "home"; }));
  expectNothingOverlaps(svg, "labelled");
}

TEST_F(LayoutCli, NothingOverlapsInTheSceneFigures) {
  for (const std::string& scene :
       {std::string(LOCI_SCENES "/path-example.toml"),
        std::string(LOCI_SCENES "/fk-plane-theta1.toml"), std::string(LOCI_SCENES "/fig08.toml"),
        std::string(LOCI_TEST_DATA "/scenes/referee/several_levels.toml"),
        std::string(LOCI_TEST_DATA "/scenes/referee/unreached_level.toml"),
        std::string(LOCI_TEST_DATA "/scenes/referee/normalised_rotvec.toml"),
        std::string(LOCI_TEST_DATA "/scenes/referee/six_panels.toml")})
    expectNothingOverlaps(renderFile(scene), fs::path(scene).stem().string());
}

}  // namespace
}  // namespace loci
