/// @file test_scene_file.cpp
/// @brief Scene files: the paper's twelve parse to what SPEC's table says; defaults;
/// scenes/README.md documents the schema in code. (Each file of tests/bad/scenes is a CTest
/// case, labelled `bad`.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/input_error.hpp"
#include "io/scene_file.hpp"

namespace loci {
namespace {

const std::string kScenes = LOCI_SCENES;
const std::string kData = LOCI_TEST_DATA "/scenes/";

struct PaperFigure {
  const char* name;
  const char* convention;
  int fixedAxis;
  double fixedDeg;
  PanelKind firstPanel;
  std::size_t panels;
  friend void PrintTo(const PaperFigure& f, std::ostream* os) { *os << f.name; }
};

class PaperScene : public ::testing::TestWithParam<PaperFigure> {};

// SPEC, "The paper's figures".
TEST_P(PaperScene, MatchesSpecsTable) {
  const PaperFigure& expected = GetParam();
  const Scene s = loadSceneFile(kScenes + "/" + expected.name + ".toml");
  EXPECT_EQ(s.name, expected.name);
  EXPECT_EQ(s.convention->name, expected.convention);
  EXPECT_EQ(s.plane.fixedAxis, expected.fixedAxis);
  EXPECT_EQ(s.plane.fixedDeg, expected.fixedDeg);
  EXPECT_EQ(s.plane.uRange, (std::array<double, 2>{0, 360}));
  EXPECT_EQ(s.plane.vRange, (std::array<double, 2>{0, 360}));
  EXPECT_EQ(s.plane.stepDeg, 1.0);
  ASSERT_EQ(s.panels.size(), expected.panels);
  EXPECT_EQ(s.panels[0].kind, expected.firstPanel);
  EXPECT_FALSE(s.title.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Paper, PaperScene,
    ::testing::Values(PaperFigure{"fig02", "xyz", 0, 60, PanelKind::Surface, 2},
                      PaperFigure{"fig03", "xyz", 1, 120, PanelKind::Surface, 2},
                      PaperFigure{"fig04", "xyz", 2, 180, PanelKind::Surface, 2},
                      PaperFigure{"fig05", "xyz", 0, 30, PanelKind::Surface, 1},
                      PaperFigure{"fig06", "xyz", 1, 130, PanelKind::Surface, 1},
                      PaperFigure{"fig07", "xyz", 2, 230, PanelKind::Surface, 1},
                      PaperFigure{"fig08", "xyz", 0, 30, PanelKind::Contour, 3},
                      PaperFigure{"fig09", "xyz", 1, 130, PanelKind::Contour, 3},
                      PaperFigure{"fig10", "xyz", 2, 230, PanelKind::Contour, 3},
                      PaperFigure{"fig11", "zyx", 0, 60, PanelKind::Surface, 2},
                      PaperFigure{"fig12", "zyx", 1, 120, PanelKind::Surface, 2},
                      PaperFigure{"fig13", "zyx", 2, 180, PanelKind::Surface, 2}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(SceneFile, LevelScenesUseThePapersLengths) {
  const Scene s = loadSceneFile(kScenes + "/fig09.toml");
  ASSERT_EQ(s.panels.size(), 3u);
  const double levels[3] = {400.1622, 233.9549, 667.0713};
  const Field fields[3] = {Field::L1, Field::L2, Field::L3};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(s.panels[k].fields, std::vector<Field>{fields[k]});
    EXPECT_EQ(s.panels[k].levels, std::vector<double>{levels[k]});
  }
}

TEST(SceneFile, DefaultsAndARelativeManipulatorFile) {
  const Scene s = loadSceneFile(kData + "good_small.toml");
  EXPECT_EQ(s.name, "good_small");
  EXPECT_EQ(s.size, (std::array<int, 2>{400, 600}));
  EXPECT_EQ(s.convention->name, "xyz");
  EXPECT_EQ(s.plane.stepDeg, 5.0);
  EXPECT_EQ(s.plane.uCount(), 73);
  ASSERT_EQ(s.panels.size(), 2u);
  EXPECT_EQ(s.panels[1].levels, std::vector<double>{0.0});  // a contour's default level
  EXPECT_EQ(s.panels[0].height, 1.0);
  EXPECT_EQ(s.manipulator.base[0], paperManipulator().base[0]);
}

// Each bad file of tests/bad/scenes is a CTest case of its own (tests/bad/run_case.cmake).

// scenes/README.md carries the schema exactly as `loci schema` prints it from the code.
TEST(SceneSchema, ScenesReadmeDocumentsEveryKey) {
  std::ifstream in(kScenes + "/README.md");
  ASSERT_TRUE(in) << "scenes/README.md is missing";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(sceneSchemaMarkdown()), std::string::npos)
      << "scenes/README.md is out of date; paste the output of `loci schema`:\n"
      << sceneSchemaMarkdown();
  for (const SceneKey& k : sceneSchema()) EXPECT_FALSE(k.meaning.empty()) << k.key;
}

}  // namespace
}  // namespace loci
