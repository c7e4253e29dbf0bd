/// @file test_render_cli.cpp
/// @brief `loci render` as a user runs it, with DISPLAY unset: PNGs of the right size that are
/// not blank, the data files, no stray output, and batch behaviour when a scene is bad.
#include <gtest/gtest.h>
#include <unistd.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "run_loci.hpp"

namespace loci {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::runLoci;
const std::string kData = LOCI_TEST_DATA "/scenes/";
const std::string kBad = LOCI_TEST_DATA "/../bad/scenes/";

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("loci-render-test-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RenderCli, WritesAPngOfTheSceneSizeThatIsNotBlank) {
  const test::RunResult r = runLoci({"render", kData + "good_small.toml", "-o", dir_.string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.out, "");
  // Not a terminal: one summary line, and no error or warning from VTK or OpenGL.
  EXPECT_TRUE(std::regex_match(r.err, std::regex("loci render: 1 of 1 figures written to .* in "
                                                 "[0-9.]+ s\n")))
      << r.err;

  const fs::path png = dir_ / "good_small.png";
  ASSERT_TRUE(fs::exists(png));
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(png.c_str());
  reader->Update();
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 500);
  EXPECT_EQ(dims[1], 700);
  vtkDataArray* pixels = reader->GetOutput()->GetPointData()->GetScalars();
  ASSERT_GE(pixels->GetNumberOfComponents(), 3);
  std::set<long> colours;
  long nonWhite = 0;
  for (vtkIdType k = 0; k < pixels->GetNumberOfTuples(); ++k) {
    const long r8 = static_cast<long>(pixels->GetComponent(k, 0)),
               g8 = static_cast<long>(pixels->GetComponent(k, 1)),
               b8 = static_cast<long>(pixels->GetComponent(k, 2));
    colours.insert((r8 << 16) | (g8 << 8) | b8);
    nonWhite += (r8 + g8 + b8) < 3 * 250;
  }
  const double share = static_cast<double>(nonWhite) / pixels->GetNumberOfTuples();
  EXPECT_GT(share, 0.05) << "the image is nearly blank";
  EXPECT_LT(share, 0.8) << "the background is not white";
  EXPECT_GT(colours.size(), 200u) << "too few colours for a colour-mapped surface";
  // No temporary file is left behind.
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename(), "good_small.png");
}

// A hexapod's CSV has all six lengths, as its .vtp's point arrays L1 … L6: each row's six
// values are those arrays' at that vertex.
TEST_F(RenderCli, AHexapodsCsvHasEveryLength) {
  const fs::path data = dir_ / "data";
  const test::RunResult r = runLoci(
      {"render", LOCI_SCENES "/hexapod-plane.toml", "-o", dir_.string(), "--data", data.string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  std::istringstream csv(readFile(data / "hexapod-plane.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "curve,field,level,u,v,L1,L2,L3,L4,L5,L6,representation");
  vtkNew<vtkXMLPolyDataReader> curves;
  curves->SetFileName((data / "hexapod-plane.vtp").c_str());
  curves->Update();
  vtkPolyData* c = curves->GetOutput();
  ASSERT_GT(c->GetNumberOfLines(), 0);
  vtkNew<vtkIdList> ids;
  c->GetLines()->InitTraversal();
  c->GetLines()->GetNextCell(ids);
  std::getline(csv, line);  // the first line's first vertex (the plane has no touch points)
  std::vector<double> values;
  std::istringstream row(line);
  for (std::string cell; std::getline(row, cell, ',');) values.push_back(std::atof(cell.c_str()));
  ASSERT_EQ(values.size(), 12u) << line;
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(values[5 + i], c->GetPointData()
                                 ->GetArray(("L" + std::to_string(i + 1)).c_str())
                                 ->GetTuple1(ids->GetId(0)))
        << i;
}

TEST_F(RenderCli, DataFilesHoldTheFieldsAndTheCurves) {
  const fs::path data = dir_ / "data";
  const test::RunResult r =
      runLoci({"render", kData + "good_small.toml", "-o", dir_.string(), "--data", data.string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  vtkNew<vtkXMLImageDataReader> image;
  image->SetFileName((data / "good_small.vti").c_str());
  image->Update();
  int dims[3];
  image->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 73);
  EXPECT_EQ(dims[1], 73);
  for (const char* name : {"det_D", "det_D_omega", "det_E", "L1", "L2", "L3"})
    EXPECT_NE(image->GetOutput()->GetPointData()->GetArray(name), nullptr) << name;

  vtkNew<vtkXMLPolyDataReader> curves;
  curves->SetFileName((data / "good_small.vtp").c_str());
  curves->Update();
  vtkPolyData* c = curves->GetOutput();
  EXPECT_GT(c->GetNumberOfLines(), 0);
  EXPECT_EQ(c->GetPoints()->GetDataType(), VTK_DOUBLE);
  for (const char* name : {"L1", "L2", "L3"})
    EXPECT_NE(c->GetPointData()->GetArray(name), nullptr) << name;

  // The CSV beside it: one row a vertex of each polyline, in order, the same doubles.
  std::istringstream csv(readFile(data / "good_small.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "curve,field,level,u,v,L1,L2,L3,representation");
  const char* names[] = {
      "det_D", "det_D_omega", "det_E", "L1", "L2",   "L3", "det_D_omega_normalised",
      "det_C", "L4",          "L5",    "L6", "reach"};
  vtkNew<vtkIdList> ids;
  vtkIdType cell = c->GetNumberOfVerts(), rows = 0;  // the cells: vertices first, then lines
  vtkCellArray* lines = c->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(ids); ++cell)
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k, ++rows) {
      ASSERT_TRUE(std::getline(csv, line)) << "row " << rows;
      std::istringstream fields(line);
      std::vector<std::string> f;
      for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
      ASSERT_EQ(f.size(), 9u) << line;
      const vtkIdType p = ids->GetId(k);
      double x[3];
      c->GetPoint(p, x);
      EXPECT_EQ(std::stoll(f[0]), cell);
      EXPECT_EQ(f[1],
                names[static_cast<int>(c->GetCellData()->GetArray("field")->GetTuple1(cell))]);
      EXPECT_EQ(std::stod(f[2]), c->GetCellData()->GetArray("level")->GetTuple1(cell));
      EXPECT_EQ(std::stod(f[3]), x[0]);
      EXPECT_EQ(std::stod(f[4]), x[1]);
      for (int i = 0; i < 3; ++i)
        EXPECT_EQ(std::stod(f[5 + i]),
                  c->GetPointData()->GetArray(("L" + std::to_string(i + 1)).c_str())->GetTuple1(p));
      EXPECT_EQ(std::stoi(f[8]),
                static_cast<int>(c->GetCellData()->GetArray("representation")->GetTuple1(cell)));
    }
  EXPECT_GT(rows, 100);
  EXPECT_FALSE(std::getline(csv, line)) << "a row more than the vertices: " << line;
}

TEST_F(RenderCli, ABadSceneDoesNotStopTheOthersAndExitsTwo) {
  const fs::path kept = dir_ / "type.png";
  { std::ofstream(kept) << "an earlier, good figure"; }
  const test::RunResult r =
      runLoci({"render", kBad + "type.toml", kData + "good_small.toml", "-o", dir_.string()});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_NE(r.err.find("type.toml:3:9: plane.value: expected number, got string"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("1 of 2 figures written"), std::string::npos) << r.err;
  // Refused as bad input, not failed: the summary tells the two apart.
  EXPECT_NE(r.err.find(" s; 1 refused (bad input)\n"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("failed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "good_small.png"));
  EXPECT_EQ(readFile(kept), "an earlier, good figure");  // nothing good is overwritten
}

TEST_F(RenderCli, ParallelJobsWriteTheSameBytes) {
  const fs::path one = dir_ / "one", two = dir_ / "two";
  const std::vector<std::string> scenes{kData + "good_small.toml", LOCI_SCENES "/fig08.toml"};
  std::vector<std::string> args{"render"};
  args.insert(args.end(), scenes.begin(), scenes.end());
  auto withDir = [&](const fs::path& d, const char* jobs) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"-o", d.string(), "-j", jobs});
    return a;
  };
  ASSERT_EQ(runLoci(withDir(one, "1")).exitStatus, 0);
  ASSERT_EQ(runLoci(withDir(two, "2")).exitStatus, 0);
  for (const char* name : {"good_small.png", "fig08.png"})
    EXPECT_EQ(readFile(one / name), readFile(two / name)) << name;
}

// The huge-page heap (src/batch/huge_page_heap.hpp), glibc's own huge pages and none: the same
// statuses, messages and bytes.
TEST_F(RenderCli, TheHugePageHeapChangesNeitherStatusNorOutput) {
  const std::vector<std::vector<std::string>> environments{
      {"GLIBC_TUNABLES="},
      {"GLIBC_TUNABLES=glibc.malloc.hugetlb=1"},
      {"GLIBC_TUNABLES=glibc.malloc.hugetlb=0"}};
  std::vector<std::string> images;
  for (std::size_t k = 0; k < environments.size(); ++k) {
    const fs::path out = dir_ / std::to_string(k);
    const test::RunResult r =
        runLoci({"render", kData + "good_small.toml", kBad + "type.toml", "-o", out.string()}, 0, 0,
                environments[k]);
    EXPECT_EQ(r.exitStatus, 2) << environments[k][0];  // one scene bad, the other written
    EXPECT_NE(r.err.find("1 of 2 figures written"), std::string::npos) << r.err;
    images.push_back(readFile(out / "good_small.png"));
    EXPECT_FALSE(images.back().empty());
  }
  EXPECT_EQ(images[0], images[1]);
  EXPECT_EQ(images[0], images[2]);
}

TEST_F(RenderCli, AnOutputDirectoryThatCannotBeMadeIsAnErrorBeforeAnyWork) {
  { std::ofstream(dir_ / "file") << "x"; }
  const test::RunResult r =
      runLoci({"render", kData + "good_small.toml", "-o", (dir_ / "file" / "sub").string()});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_NE(r.err.find("-o '"), std::string::npos) << r.err;
}

TEST_F(RenderCli, TwoScenesOfOneNameAreRefusedBeforeAnyWork) {
  const fs::path other = dir_ / "copy";
  fs::create_directories(other);
  fs::copy_file(LOCI_SCENES "/fig08.toml", other / "fig08.toml");
  const fs::path out = dir_ / "out";
  const test::RunResult r = runLoci(
      {"render", LOCI_SCENES "/fig08.toml", (other / "fig08.toml").string(), "-o", out.string()});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_NE(r.err.find("would both write fig08.png; rename one"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "fig08.png"));
}

/// Every file in `dir` is a whole PNG of a scene's size, and nothing else is there.
void expectOnlyWholePngs(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    ASSERT_EQ(entry.path().extension(), ".png") << "left behind: " << name;
    vtkNew<vtkPNGReader> reader;
    ASSERT_TRUE(reader->CanReadFile(entry.path().c_str())) << name;
    reader->SetFileName(entry.path().c_str());
    reader->Update();
    int dims[3];
    reader->GetOutput()->GetDimensions(dims);
    EXPECT_EQ(dims[0], 1000) << name;
    EXPECT_GE(dims[1], 900) << name;
  }
}

/// The twelve paper scenes into `out`: 2.5 s of work here (the first figure written at about
/// 0.6 s), so that a signal at 0.7–0.8 s lands mid-batch on a machine up to three times as fast.
std::vector<std::string> allScenesInto(const fs::path& out, const char* jobs) {
  std::vector<std::string> args{"render"};
  for (const auto& entry : fs::directory_iterator(LOCI_SCENES))
    if (entry.path().extension() == ".toml") args.push_back(entry.path().string());
  args.insert(args.end(), {"-o", out.string(), "-j", jobs});
  return args;
}

TEST_F(RenderCli, SigintStopsABatchLeavingOnlyWholePngs) {
  const fs::path out = dir_ / "out";
  const test::RunResult r = runLoci(allScenesInto(out, "1"), SIGINT, 800);
  EXPECT_EQ(r.exitStatus, 128 + SIGINT) << r.err;
  expectOnlyWholePngs(out);
}

TEST_F(RenderCli, SigtermStopsParallelWorkersLeavingOnlyWholePngs) {
  const fs::path out = dir_ / "out";
  const test::RunResult r = runLoci(allScenesInto(out, "2"), SIGTERM, 800);
  EXPECT_EQ(r.exitStatus, 128 + SIGTERM) << r.err;
  usleep(300000);  // the workers, stopped too, remove their own temporaries
  expectOnlyWholePngs(out);
}

TEST_F(RenderCli, AfterSigkillTheNextRunRemovesWhatWasLeft) {
  const fs::path out = dir_ / "out";
  runLoci(allScenesInto(out, "1"), SIGKILL, 700);
  // Killed before it made the directory (a slow start, under a sanitizer or a loaded machine):
  // nothing was left, and the stale temporary below stands for what a later kill leaves.
  fs::create_directories(out);
  for (const auto& entry : fs::directory_iterator(out)) {  // whole PNGs, or hidden temporaries
    if (entry.path().extension() == ".png") {
      EXPECT_TRUE(vtkNew<vtkPNGReader>()->CanReadFile(entry.path().c_str()));
    }
  }
  { std::ofstream(out / ".fig02.png.abcdef") << "half a PNG"; }  // as a kill mid-write leaves
  ASSERT_EQ(runLoci({"render", LOCI_SCENES "/fig02.toml", "-o", out.string()}).exitStatus, 0);
  EXPECT_FALSE(fs::exists(out / ".fig02.png.abcdef"));
}

TEST_F(RenderCli, MissingSceneArgumentIsUsageError) {
  const test::RunResult r = runLoci({"render"});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_NE(r.err.find("scenes"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace loci

namespace loci {
namespace {

// A hexapod on a conic and its projective image is singular at every pose (Röschel & Mick
// 1998): its plane's zero contour is empty, and the figure says why, in its panel and on stderr;
// the figure's provenance names the family and its design.
TEST(RenderCliFamilies, AnArchitecturallySingularHexapodIsSaidInWords) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("loci-families-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  const test::RunResult r = test::runLoci(
      {"render", LOCI_TEST_DATA "/scenes/families/architectural_hexapod.toml", "-o", dir.string()});
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_NE(r.err.find("loci: architectural_hexapod: panels[0]: det D_ω = 0 everywhere: the "
                       "design is architecturally singular"),
            std::string::npos)
      << r.err;
  const std::string png = test::readFile(dir / "architectural_hexapod.png");
  EXPECT_NE(png.find("loci.mechanism"), std::string::npos);
  EXPECT_NE(png.find("gough-stewart"), std::string::npos);
  EXPECT_NE(png.find("plane z = 350 mm, theta1 = 10 deg, theta2 = -8 deg, theta3 = 15 deg; x from "
                     "-100 to 100 mm, 41 samples 5 mm apart"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace loci
