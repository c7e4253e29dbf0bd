/// @file test_vector_cli.cpp
/// @brief `loci render --format png,pdf,svg` as a user runs it: the SVG's curves are the .vtp's
/// refined loci vertex for vertex (mapped through the plot's frame, to 1e-6 of the axis range);
/// the PDF is valid (qpdf --check), its text is text (pdftotext) and its 3D panel a picture of
/// 300 dpi or more (pdfimages); the three formats carry one provenance; bad formats and
/// outputs that cannot be written are refused before any work.
#include <gtest/gtest.h>
#include <unistd.h>

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "run_loci.hpp"

namespace loci {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::runLoci;
const std::string kScenes = LOCI_SCENES "/";

/// Runs a shell command; returns its exit status and standard output.
std::pair<int, std::string> shell(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, ""};
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

using Polyline = std::vector<std::array<double, 2>>;

/// The points of an SVG path's d attribute ("M12.5 3 L13 4.25 ...").
Polyline pathPoints(std::string d) {
  for (char& ch : d)
    if (ch == 'M' || ch == 'L' || ch == 'Z') ch = ' ';
  Polyline points;
  std::istringstream in(d);
  for (double x, y; in >> x >> y;) points.push_back({x, y});
  return points;
}

struct Plot {
  std::vector<Polyline> curves, frame;
};

/// The SVG's plot groups, in order, each with its curves and its frame's segments.
std::vector<Plot> plots(const std::string& svg) {
  std::vector<Plot> found;
  const std::string open = "<g class=\"plot\"";
  for (std::size_t at = svg.find(open); at != std::string::npos; at = svg.find(open, at + 1)) {
    const std::size_t end = svg.find("</g>\n", at);
    Plot plot;
    for (const auto& [role, list] : {std::pair{"curve", &plot.curves}, {"frame", &plot.frame}}) {
      const std::string tag = "<path class=\"" + std::string(role) + "\" d=\"";
      for (std::size_t p = svg.find(tag, at); p != std::string::npos && p < end;
           p = svg.find(tag, p + 1)) {
        const std::size_t from = p + tag.size();
        list->push_back(pathPoints(svg.substr(from, svg.find('"', from) - from)));
      }
    }
    if (!plot.frame.empty()) found.push_back(std::move(plot));
  }
  return found;
}

/// Every polyline of the .vtp, as (u, v) in degrees.
std::vector<Polyline> vtpPolylines(const fs::path& file) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* curves = reader->GetOutput();
  std::vector<Polyline> lines;
  vtkNew<vtkIdList> ids;
  vtkCellArray* cells = curves->GetLines();
  for (cells->InitTraversal(); cells->GetNextCell(ids);) {
    Polyline& line = lines.emplace_back();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      double x[3];
      curves->GetPoint(ids->GetId(k), x);
      line.push_back({x[0], x[1]});
    }
  }
  return lines;
}

class VectorCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("loci-vector-test-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

/// Renders the scene in all three formats with its data, and checks that every curve of the
/// SVG's plots is a .vtp polyline, vertex for vertex, mapped through the plot's frame onto the
/// plane's ranges u and v, and every .vtp polyline drawn once; and that the SVG is well-formed
/// XML (xmllint).
void checkSvgCurvesAreTheLoci(const fs::path& dir, const std::string& scene, std::size_t panels,
                              std::array<double, 2> u = {0, 360},
                              std::array<double, 2> v = {0, 360}) {
  const std::string name = fs::path(scene).stem().string();
  const auto r = runLoci(
      {"render", scene, "-o", dir.string(), "--data", dir.string(), "--format", "png,pdf,svg"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const auto [wellFormed, lint] =
      shell("xmllint --noout '" + (dir / (name + ".svg")).string() + "'");
  EXPECT_EQ(wellFormed, 0) << lint;
  const std::vector<Plot> found = plots(readFile(dir / (name + ".svg")));
  ASSERT_EQ(found.size(), panels);
  const std::vector<Polyline> loci = vtpPolylines(dir / (name + ".vtp"));
  std::vector<int> drawn(loci.size(), 0);
  double worst = 0;
  std::size_t vertices = 0;
  for (const Plot& plot : found) {
    // The frame's box: its corners are (u0, v0) and (u1, v1); the ticks point inwards.
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const Polyline& segment : plot.frame)
      for (const auto& [x, y] : segment) {
        x0 = std::min(x0, x), x1 = std::max(x1, x);
        y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    ASSERT_GT(x1 - x0, 100);
    for (const Polyline& curve : plot.curves) {
      Polyline uv;
      for (const auto& [x, y] : curve)
        uv.push_back({u[0] + (u[1] - u[0]) * (x - x0) / (x1 - x0),
                      v[0] + (v[1] - v[0]) * (y1 - y) / (y1 - y0)});
      bool matched = false;
      for (std::size_t n = 0; n < loci.size() && !matched; ++n) {
        if (loci[n].size() != uv.size()) continue;
        double off = 0;
        for (std::size_t k = 0; k < uv.size(); ++k)
          off = std::max(
              {off, std::abs(uv[k][0] - loci[n][k][0]), std::abs(uv[k][1] - loci[n][k][1])});
        if (off <= 1e-6 * std::max(u[1] - u[0], v[1] - v[0])) {
          matched = true;
          ++drawn[n];
          worst = std::max(worst, off);
          vertices += uv.size();
        }
      }
      EXPECT_TRUE(matched) << name << ": an SVG curve of " << uv.size()
                           << " vertices is no .vtp polyline";
    }
  }
  for (std::size_t n = 0; n < loci.size(); ++n)
    EXPECT_EQ(drawn[n], 1) << name << ": .vtp polyline " << n << " drawn " << drawn[n] << " times";
  EXPECT_GT(vertices, 1000u);
  std::printf("%s: %zu SVG curve vertices, worst |SVG − .vtp| %.2e° (tolerance %.2e°)\n",
              name.c_str(), vertices, worst, 1e-6 * std::max(u[1] - u[0], v[1] - v[0]));
}

TEST_F(VectorCli, SvgCurvesAreTheRefinedLociVertexForVertex) {
  checkSvgCurvesAreTheLoci(dir_, kScenes + "fig08.toml", 3);  // three contour panels
  checkSvgCurvesAreTheLoci(dir_, kScenes + "fig02.toml", 1);  // a surface (a picture), a plot
  // Free aspect over 100° by 1440°, two plots between two surfaces.
  checkSvgCurvesAreTheLoci(dir_, LOCI_TEST_DATA "/scenes/referee/four_panels_odd_ranges.toml", 2,
                           {0, 100}, {0, 1440});
}

/// A text run of the SVG: where its baseline starts, its width (textLength) and its words.
struct TextRun {
  double x, y, width;
  std::string text;
};

std::vector<TextRun> runs(const std::string& svg) {
  std::vector<TextRun> found;
  static const std::regex run(
      R"re(<g transform="translate\(([-0-9.]+) ([-0-9.]+)\)"><text [^>]*textLength="([0-9.]+)")re"
      R"re([^>]*>([^<]*)</text>)re");
  std::istringstream lines(svg);
  for (std::string line; std::getline(lines, line);)  // one item a line, each short
    if (std::smatch m; line.size() < 2000 && std::regex_search(line, m, run))
      found.push_back({std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), m[4]});
  return found;
}

TEST_F(VectorCli, TextStandsWhereThePngHasIt) {
  // fig08's plots: each tick of the bottom axis has its label centred under it, as text.cpp
  // centres it (to a pixel), and the labels read 0 to 360 by 60.
  const auto r =
      runLoci({"render", kScenes + "fig08.toml", "-o", dir_.string(), "--format", "svg"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const std::string svg = readFile(dir_ / "fig08.svg");
  const std::vector<TextRun> text = runs(svg);
  ASSERT_GT(text.size(), 40u);
  for (const Plot& plot : plots(svg)) {
    double x0 = 1e300, x1 = -1e300, bottom = -1e300;
    for (const Polyline& segment : plot.frame)
      for (const auto& [x, y] : segment)
        x0 = std::min(x0, x), x1 = std::max(x1, x), bottom = std::max(bottom, y);
    std::vector<double> ticks;  // x of the short vertical segments standing on the bottom edge
    for (const Polyline& segment : plot.frame)
      if (segment.size() == 2 && segment[0][0] == segment[1][0] &&
          std::max(segment[0][1], segment[1][1]) == bottom &&
          std::abs(segment[0][1] - segment[1][1]) < 20)
        ticks.push_back(segment[0][0]);
    ASSERT_EQ(ticks.size(), 7u);
    std::sort(ticks.begin(), ticks.end());
    for (std::size_t n = 0; n < ticks.size(); ++n) {
      const std::string label = std::to_string(60 * n);
      const auto it = std::find_if(text.begin(), text.end(), [&](const TextRun& t) {
        return t.text == label && t.y > bottom && t.y < bottom + 40 &&
               std::abs(t.x + 0.5 * t.width - ticks[n]) <= 1;
      });
      EXPECT_NE(it, text.end()) << "no label " << label
                                << " centred under the tick at x = " << ticks[n];
    }
  }
}

TEST_F(VectorCli, PdfIsValidItsTextIsTextAndItsSurfaceA300DpiPicture) {
  const auto r =
      runLoci({"render", kScenes + "fig02.toml", "-o", dir_.string(), "--format", "pdf"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "fig02.png"));  // only the formats asked for
  const std::string pdf = (dir_ / "fig02.pdf").string();
  const auto [checked, report] = shell("qpdf --check '" + pdf + "'");
  EXPECT_EQ(checked, 0) << report;
  EXPECT_NE(report.find("No syntax or stream encoding errors"), std::string::npos) << report;

  const auto [infoStatus, info] = shell("pdfinfo '" + pdf + "'");
  EXPECT_EQ(infoStatus, 0) << info;
  EXPECT_NE(info.find("Page size:       480 x 720 pts"), std::string::npos) << info;  // 150 px/in

  const auto [textStatus, text] = shell("pdftotext '" + pdf + "' -");
  EXPECT_EQ(textStatus, 0) << text;
  for (const char* words :
       {"Fig. 2: det[D] over (θ₂, θ₃) at θ₁ = 60°", "Singularity loci, det D = 0", "θ₂ (deg)",
        "the parametrisation only", "240"})
    EXPECT_NE(text.find(words), std::string::npos) << words << " not in:\n" << text;

  // One picture, the surface, at 300 dpi or more.
  const auto [listStatus, images] = shell("pdfimages -list '" + pdf + "'");
  EXPECT_EQ(listStatus, 0) << images;
  std::istringstream rows(images);
  std::string line;
  int pictures = 0;
  while (std::getline(rows, line)) {
    std::istringstream f(line);
    std::vector<std::string> fields;
    for (std::string x; f >> x;) fields.push_back(x);
    if (fields.size() < 14 || fields[2] != "image") continue;
    ++pictures;
    // Exactly twice the PNG's pixels over exactly its rectangle: 300 dpi both ways.
    EXPECT_EQ(std::stoi(fields[12]), 300) << line;  // x-ppi
    EXPECT_EQ(std::stoi(fields[13]), 300) << line;  // y-ppi
  }
  EXPECT_EQ(pictures, 1) << images;

  // A figure at half the scale (500 pixels wide): its surface drawn at four times the pixels,
  // 300 dpi still.
  ASSERT_EQ(runLoci({"render", LOCI_TEST_DATA "/scenes/good_small.toml", "-o", dir_.string(),
                     "--format", "pdf"})
                .exitStatus,
            0);
  const auto [smallStatus, small] =
      shell("pdfimages -list '" + (dir_ / "good_small.pdf").string() + "'");
  EXPECT_EQ(smallStatus, 0) << small;
  EXPECT_NE(small.find(" 300   300 "), std::string::npos) << small;
}

TEST_F(VectorCli, TheThreeFormatsCarryOneProvenance) {
  const auto r = runLoci(
      {"render", kScenes + "volume-xyz.toml", "-o", dir_.string(), "--format", "svg,png,pdf,png"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  std::string first;
  for (const char* format : {"png", "pdf", "svg"}) {
    const fs::path figure = dir_ / (std::string("volume-xyz.") + format);
    const auto info = runLoci({"info", figure.string(), "--json"});
    ASSERT_EQ(info.exitStatus, 0) << info.err;
    const std::string entries = info.out.substr(info.out.find("\"Software\""));
    if (first.empty()) first = entries;
    EXPECT_EQ(entries, first) << format;
    EXPECT_NE(entries.find("\"loci.sampling\":\"volume theta1 from 0 to 360 deg, 91 samples 4 deg"),
              std::string::npos)
        << entries;
  }
  // The SVG renders again to the same bytes, and its words are text.
  const std::string svg = readFile(dir_ / "volume-xyz.svg");
  ASSERT_EQ(runLoci({"render", kScenes + "volume-xyz.toml", "-o", (dir_ / "again").string(),
                     "--format", "svg"})
                .exitStatus,
            0);
  EXPECT_EQ(readFile(dir_ / "again" / "volume-xyz.svg"), svg);
  EXPECT_NE(svg.find("<title>the singularity surface det D_ω = 0 over"), std::string::npos);
}

TEST_F(VectorCli, BadFormatsAndUnwritableOutputsAreRefusedBeforeAnyWork) {
  auto r = runLoci(
      {"render", kScenes + "fig08.toml", "-o", (dir_ / "a").string(), "--format", "png,eps"});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_NE(r.err.find("--format 'png,eps': 'eps' is not a format of loci's"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "a"));

  // A directory where the SVG would go: nothing is written, not even the PNG.
  fs::create_directories(dir_ / "b" / "fig08.svg");
  r = runLoci(
      {"render", kScenes + "fig08.toml", "-o", (dir_ / "b").string(), "--format", "png,svg"});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_NE(r.err.find("fig08.svg': cannot be written: it is a directory"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "b" / "fig08.png"));
}

}  // namespace
}  // namespace loci
