/// @file test_scene_file.cpp
/// @brief Scene files: the paper's twelve parse to the table of the paper's figures (README);
/// defaults; domains; panel kinds' own keys; scenes/README.md documents the schema in code. (Each
/// file of tests/bad/scenes is a CTest case, labelled `bad`.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "figure/panel_declarations.hpp"
#include "io/input_error.hpp"
#include "io/path_csv.hpp"
#include "io/scene_file.hpp"

namespace loci {
namespace {

const std::string kScenes = LOCI_SCENES;
const std::string kData = LOCI_TEST_DATA "/scenes/";

Scene load(const std::string& file) {
  return loadSceneFile(file, panelDeclarations()).scene;
}

LoadedScene parse(std::string_view text) {
  return parseSceneText(text, "test.toml", panelDeclarations());
}

/// The message of the InputError that parsing `text` throws, or "" if it parses.
std::string parseError(std::string_view text, PanelDeclarations kinds = panelDeclarations()) {
  try {
    parseSceneText(text, "test.toml", kinds);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct PaperFigure {
  const char* name;
  const char* convention;
  int fixedAxis;
  double fixedDeg;
  const char* firstPanel;
  std::size_t panels;
  friend void PrintTo(const PaperFigure& f, std::ostream* os) { *os << f.name; }
};

class PaperScene : public ::testing::TestWithParam<PaperFigure> {};

// The table of the paper's figures (docs/MATHEMATICS.md, "What each figure shows").
TEST_P(PaperScene, MatchesThePapersTable) {
  const PaperFigure& expected = GetParam();
  const Scene s = load(kScenes + "/" + expected.name + ".toml");
  EXPECT_EQ(s.name, expected.name);
  EXPECT_EQ(s.parametrisation->name, expected.convention);
  EXPECT_EQ(s.plane().fixedAxis(), expected.fixedAxis);
  EXPECT_EQ(s.plane().fixedValue(), expected.fixedDeg);
  EXPECT_EQ(s.plane().uRange, (std::array<double, 2>{0, 360}));
  EXPECT_EQ(s.plane().vRange, (std::array<double, 2>{0, 360}));
  EXPECT_EQ(s.plane().step, 1.0);
  ASSERT_EQ(s.panels.size(), expected.panels);
  EXPECT_EQ(s.panels[0].declaration->name, expected.firstPanel);
  EXPECT_FALSE(s.title.empty());
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperScene,
                         ::testing::Values(PaperFigure{"fig02", "xyz", 0, 60, "surface", 2},
                                           PaperFigure{"fig03", "xyz", 1, 120, "surface", 2},
                                           PaperFigure{"fig04", "xyz", 2, 180, "surface", 2},
                                           PaperFigure{"fig05", "xyz", 0, 30, "surface", 1},
                                           PaperFigure{"fig06", "xyz", 1, 130, "surface", 1},
                                           PaperFigure{"fig07", "xyz", 2, 230, "surface", 1},
                                           PaperFigure{"fig08", "xyz", 0, 30, "contour", 3},
                                           PaperFigure{"fig09", "xyz", 1, 130, "contour", 3},
                                           PaperFigure{"fig10", "xyz", 2, 230, "contour", 3},
                                           PaperFigure{"fig11", "zyx", 0, 60, "surface", 2},
                                           PaperFigure{"fig12", "zyx", 1, 120, "surface", 2},
                                           PaperFigure{"fig13", "zyx", 2, 180, "surface", 2}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SceneFile, LevelScenesUseThePapersLengths) {
  const Scene s = load(kScenes + "/fig09.toml");
  ASSERT_EQ(s.panels.size(), 3u);
  const double levels[3] = {400.1622, 233.9549, 667.0713};
  const Field fields[3] = {Field::L1, Field::L2, Field::L3};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(s.panels[k].fields, std::vector<Field>{fields[k]});
    EXPECT_EQ(s.panels[k].numbers("levels", {}), std::vector<double>{levels[k]});
  }
}

TEST(SceneFile, DefaultsAndARelativeManipulatorFile) {
  const Scene s = load(kData + "good_small.toml");
  EXPECT_EQ(s.name, "good_small");
  EXPECT_EQ(s.size, (std::array<int, 2>{500, 700}));
  EXPECT_EQ(s.parametrisation->name, "xyz");
  EXPECT_EQ(s.plane().step, 5.0);
  EXPECT_EQ(s.plane().uCount(), 73);
  ASSERT_EQ(s.panels.size(), 2u);
  EXPECT_FALSE(s.panels[1].options.contains("levels"));  // the kind's default, [0]
  EXPECT_EQ(s.panels[1].declaration, &contourDeclaration());
  EXPECT_EQ(s.panels[1].kind, nullptr);  // read without the renderer's kinds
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
  EXPECT_NE(text.str().find(sceneSchemaMarkdown(panelDeclarations())), std::string::npos)
      << "scenes/README.md is out of date; paste the output of `loci schema`:\n"
      << sceneSchemaMarkdown(panelDeclarations());
  for (const SceneKey& k : sceneSchema()) EXPECT_FALSE(k.meaning.empty()) << k.key;
  for (const PanelDeclaration* kind : panelDeclarations()) {
    EXPECT_NE(text.str().find("| `" + std::string(kind->name) + "` |"), std::string::npos);
    for (const SceneKey& k : kind->keys) EXPECT_FALSE(k.meaning.empty()) << k.key;
  }
  for (const FieldDescriptor& f : fieldDescriptors())
    EXPECT_NE(text.str().find("| `" + std::string(f.name) + "` |"), std::string::npos) << f.name;
}

constexpr std::string_view kPlaneScene = R"(
[plane]
fixed = "theta2"
value = 10
u = [0, 100]
step = 3
[[panels]]
kind = "contour"
fields = ["det_D_omega_normalised"]
)";

// A step that does not divide its range is reported, not silently changed.
TEST(SceneFile, AStepThatDoesNotDivideItsRangeIsReported) {
  const LoadedScene loaded = parse(kPlaneScene);
  ASSERT_EQ(loaded.notes.size(), 1u);
  EXPECT_EQ(loaded.notes[0],
            "test.toml: plane.u: 34 samples at 3.0303°, as 100° is not a multiple of the step 3°");
  EXPECT_EQ(loaded.scene.plane().uCount(), 34);
  EXPECT_EQ(loaded.scene.plane().vCount(), 121);  // 360 / 3: no note
  EXPECT_EQ(loaded.scene.panels[0].fields, std::vector<Field>{Field::DetDOmegaNormalised});
}

/// A panel kind drawn over a volume, for the reader's tests: it reads and checks like any
/// kind, and is never drawn.
const PanelDeclaration probe{
    .name = "probe",
    .meaning = "A test kind over a volume.",
    .domain = DomainKind::Volume,
    .keys = {},
    .check =
        [](const Panel& panel, const PanelProblem& problem) {
          if (panel.fields.size() != 1) problem("fields", "exactly one field");
        },
};

TEST(SceneFile, AVolumeTakesThreeRangesAndAStep) {
  const std::array<const PanelDeclaration*, 1> kinds{&probe};
  const LoadedScene loaded = parseSceneText(R"(
convention = "rotvec"
[volume]
q1 = [-90, 90]
step = 10
[[panels]]
kind = "probe"
fields = ["det_D"]
)",
                                            "test.toml", kinds);
  ASSERT_TRUE(std::holds_alternative<Volume>(loaded.scene.domain));
  const Volume& v = std::get<Volume>(loaded.scene.domain);
  EXPECT_EQ(v.ranges[0], (std::array<double, 2>{-90, 90}));
  EXPECT_EQ(v.ranges[1], (std::array<double, 2>{-180, 180}));  // rotvec's default
  EXPECT_EQ(v.count(2), 37);
  EXPECT_EQ(loaded.scene.panels[0].declaration, &probe);
  EXPECT_TRUE(loaded.notes.empty());
}

TEST(SceneFile, AVolumeTakesAStepForEachCoordinate) {
  const std::array<const PanelDeclaration*, 1> kinds{&probe};
  const LoadedScene loaded = parseSceneText(R"(
[volume]
q2 = [-90, 90]
step = [4, 2, 7]
[[panels]]
kind = "probe"
fields = ["det_D_omega"]
)",
                                            "test.toml", kinds);
  const Volume& v = std::get<Volume>(loaded.scene.domain);
  EXPECT_EQ(v.count(0), 91);
  EXPECT_EQ(v.count(1), 91);
  EXPECT_EQ(v.count(2), 52);  // 360 / 7 is not whole: 51 steps of 7.0588°
  EXPECT_NEAR(v.spacing(2), 360.0 / 51, 1e-12);
  EXPECT_EQ(v.ballRadiusDeg, 0.0);  // Euler angles fill the box
  ASSERT_EQ(loaded.notes.size(), 1u);
  EXPECT_NE(loaded.notes[0].find("volume.q3: 52 samples at 7.05882°"), std::string::npos)
      << loaded.notes[0];
}

TEST(SceneFile, TheRotationVectorsVolumeIsTheBallWithinPlusOrMinus180) {
  const std::array<const PanelDeclaration*, 1> kinds{&probe};
  const LoadedScene loaded = parseSceneText(
      "convention = \"rotvec\"\n[volume]\n[[panels]]\nkind = \"probe\"\nfields = "
      "[\"det_D_omega\"]\n",
      "test.toml", kinds);
  const Volume& v = std::get<Volume>(loaded.scene.domain);
  EXPECT_EQ(v.ballRadiusDeg, 180.0);
  EXPECT_TRUE(v.contains(Vec3(180, 0, 0)));
  EXPECT_TRUE(v.contains(Vec3(100, -100, 100)));  // |r| = 173.2°
  EXPECT_FALSE(v.contains(Vec3(180, 4, 0)));
  EXPECT_FALSE(v.contains(Vec3(-180, -180, -180)));

  const std::string panel = "\n[[panels]]\nfields = [\"det_D_omega\"]\nkind = ";
  for (const std::string& message :
       {parseError("convention = \"rotvec\"\n[volume]\nq2 = [-200, 0]" + panel + "\"probe\"",
                   kinds),
        parseError("convention = \"rotvec\"\n[plane]\nfixed = \"r1\"\nvalue = 0\nv = [0, 181]" +
                   panel + "\"contour\"")})
    EXPECT_NE(message.find("rotvec coordinates lie within [-180, 180] (|r| ≤ 180°), got ["),
              std::string::npos)
        << message;
}

TEST(SceneFile, AVolumeStepMustBePositive) {
  const std::array<const PanelDeclaration*, 1> kinds{&probe};
  for (const char* step : {"0", "[4, -1, 4]"}) {
    const std::string message =
        parseError(std::string("[volume]\nstep = ") + step +
                       "\n[[panels]]\nkind = \"probe\"\nfields = [\"det_D_omega\"]\n",
                   kinds);
    EXPECT_NE(
        message.find("test.toml:2:8: volume.step: must be > 0 degrees, got " + std::string(step)),
        std::string::npos)
        << message;
  }
  EXPECT_NE(parseError("[volume]\nstep = [4, 4]\n[[panels]]\nkind = \"probe\"\nfields = "
                       "[\"det_D_omega\"]\n",
                       kinds)
                .find("volume.step: expected number or [number, number, number], got array"),
            std::string::npos);
}

TEST(SceneFile, PanelsMustMatchTheDomain) {
  const std::string message = parseError(R"(
[volume]
[[panels]]
kind = "contour"
fields = ["det_D"]
)");
  EXPECT_NE(message.find("test.toml:3:1: panels[0]: a contour panel is drawn over a [plane]; "
                         "this scene has a [volume]"),
            std::string::npos)
      << message;
  EXPECT_NE(parseError("[plane]\nfixed = \"theta1\"\nvalue = 0\n[volume]\n[[panels]]\n"
                       "kind = \"surface\"\nfields = [\"L1\"]\n")
                .find("a scene has a [plane] or a [volume], not both"),
            std::string::npos);
}

// The rotation vector's coordinates are r1, r2, r3, over [−180°, 180°] by default.
TEST(SceneFile, CoordinatesAreTheParametrisations) {
  const LoadedScene loaded = parse(R"(
convention = "rotvec"
[plane]
fixed = "r3"
value = 20
[[panels]]
kind = "contour"
fields = ["det_D_omega"]
)");
  EXPECT_EQ(loaded.scene.plane().fixedAxis(), 2);
  EXPECT_EQ(loaded.scene.plane().uRange, (std::array<double, 2>{-180, 180}));
  const std::string message = parseError(R"(
convention = "rotvec"
[plane]
fixed = "theta3"
value = 20
[[panels]]
kind = "contour"
fields = ["det_D_omega"]
)");
  EXPECT_NE(message.find("plane.fixed: expected r1, r2 or r3, got 'theta3' (convention rotvec)"),
            std::string::npos)
      << message;
}

// A title's markup that does not balance is refused at its character's line and column (code
// points, as TOML counts them); where the string's source is not its text (an escape), at the
// string, with the character's place in it.
TEST(SceneFile, UnbalancedMarkupInTheTitleIsRefusedWhereItIs) {
  const std::string rest =
      "\n[plane]\nfixed = \"theta1\"\nvalue = 0\n[[panels]]\nkind = "
      "\"surface\"\nfields = [\"det_D\"]\n";
  EXPECT_EQ(parseError("title = \"θ₁ = 30°: D_{omega\"" + rest),
            "test.toml:1:21: title: unbalanced markup: '_{' is never closed by '}' in \"θ₁ = "
            "30°: D_{omega\" (scenes/README.md, \"Markup\")");
  EXPECT_NE(parseError("\n  title = 'L_{1}}'" + rest)
                .find("test.toml:2:17: title: unbalanced "
                      "markup: '}' closes no"),
            std::string::npos)
      << parseError("\n  title = 'L_{1}}'" + rest);
  EXPECT_NE(parseError("title = \"\\u03b8 D_{x\"" + rest)
                .find("test.toml:1:9: title: unbalanced markup (character 4 of the string): '_{'"),
            std::string::npos)
      << parseError("title = \"\\u03b8 D_{x\"" + rest);
  EXPECT_EQ(parseError("title = \"det D_{ω} = 0, {u, v}\"" + rest), "");
}

// A bare word where a value belongs is a string without its quotes, and said so; any other
// syntax error keeps toml++'s words.
TEST(SceneFile, ABareWordIsAStringThatNeedsQuotes) {
  const std::string panels = "[[panels]]\nkind = \"surface\"\nfields = [\"det_D\"]\n";
  EXPECT_EQ(parseError("[plane]\nfixed = theta1\nvalue = 0\n" + panels),
            "test.toml:2:9: a string value needs quotes: fixed = \"theta1\"");
  EXPECT_EQ(parseError("[plane]\n  fixed=xyz  # the axis\nvalue = 0\n" + panels),
            "test.toml:2:9: a string value needs quotes: fixed = \"xyz\"");
  EXPECT_EQ(parseError("convention = rotvec\n[plane]\nfixed = \"r1\"\nvalue = 0\n" + panels),
            "test.toml:1:14: a string value needs quotes: convention = \"rotvec\"");
  EXPECT_EQ(parseError("[plane]\nfixed = \"theta1\"\nvalue = 0\n[[panels]]\nkind = "
                       "\"surface\"\nfields = [det_D]\n"),
            "test.toml:6:11: a string value needs quotes: \"det_D\"");
  EXPECT_EQ(parseError("[plane]\nfixed = \"theta1\"\nvalue = 0\n[[panels]]\nkind = "
                       "\"surface\"\nfields = [\"det_D\", nope]\n"),
            "test.toml:6:20: a string value needs quotes: \"nope\"");
  // Not bare words: a number gone wrong, a boolean, a table header.
  EXPECT_EQ(parseError("[plane\n").find("a string value needs quotes"), std::string::npos);
  EXPECT_NE(parseError("[plane]\nvalue = 3x\n").find("test.toml:2:"), std::string::npos);
  EXPECT_EQ(parseError("[plane]\nvalue = 3x\n").find("needs quotes"), std::string::npos);
  EXPECT_EQ(parseError("title = D_{ω}\n").find("needs quotes"), std::string::npos);
}

// A key of one kind written in a panel of another is named for what it is.
TEST(SceneFile, AKeyOfAnotherKindIsNamedAsSuch) {
  const std::string message = parseError(R"(
[plane]
fixed = "theta1"
value = 0
[[panels]]
kind = "surface"
fields = ["det_D"]
levels = [0]
)");
  EXPECT_NE(message.find("test.toml:8:1: panels[0].levels: only contour panels have levels (this "
                         "is a surface panel)"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace loci

namespace loci {
namespace {

TEST(SceneFile, APathAndMarksAreReadAsTheirPosesInTheDomain) {
  const Scene plane = loadSceneFile(LOCI_SCENES "/path-example.toml", panelDeclarations()).scene;
  const PathFile csv = readPathCsv(LOCI_SCENES "/path-example.csv", *plane.parametrisation);
  const std::vector<double> rows = plane.panels[0].numbers("path", {});
  ASSERT_EQ(rows.size(), 4 * csv.rows.size());
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    EXPECT_EQ(rows[4 * k], csv.rows[k].t);
    EXPECT_EQ(rows[4 * k + 1], 30.0);  // in the plane θ1 = 30°
    EXPECT_EQ(rows[4 * k + 3], csv.rows[k].values[2]);
  }
  EXPECT_EQ(plane.panels[0].numbers("marks", {}), (std::vector<double>{30, 130, 230}));
  const Scene volume = loadSceneFile(LOCI_SCENES "/path-volume.toml", panelDeclarations()).scene;
  EXPECT_EQ(volume.panels[0].numbers("path", {}).size(), 4u * 241);
}

TEST(SceneFile, APathOrAMarkOffThePlaneIsRefused) {
  const std::string plane =
      "[plane]\nfixed = \"theta2\"\nvalue = 90\nstep = 5\n"
      "[[panels]]\nkind = \"contour\"\nfields = [\"det_D\"]\n";
  EXPECT_NO_THROW(
      parseSceneText(plane + "marks = [[10, 90, 20]]\n", "test.toml", panelDeclarations()));
  EXPECT_THROW(parseSceneText(plane + "marks = [[10, 91, 20]]\n", "test.toml", panelDeclarations()),
               InputError);
  EXPECT_THROW(
      parseSceneText(plane + "marks = [[10, 90, 361]]\n", "test.toml", panelDeclarations()),
      InputError);  // outside the plane's range of θ3
}

}  // namespace
}  // namespace loci

namespace loci {
namespace {

/// A scene beside tests/data/manipulators, so that its `manipulator` is found there.
const std::string kBesideManipulators = LOCI_TEST_DATA "/manipulators/scene.toml";

std::string freeFormError(std::string_view text) {
  try {
    parseSceneText(text, kBesideManipulators, panelDeclarations());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

constexpr std::string_view kHexapodPlane = R"(
manipulator = "hexapod-general.toml"
convention = "zyx"
[plane]
free = ["y", "x"]
x = [-150, 150]
y = [-100, 100]
at = { z = 420, theta1 = 5, theta2 = -3, theta3 = 10 }
step = 2
[[panels]]
kind = "contour"
fields = ["L6"]
levels = [400]
)";

// The issue's form: the free coordinates by name, in the order given (u, v), the others at
// their values; the units are the coordinates' own.
TEST(SceneFile, AFreeFormPlaneOfAHexapodNamesItsCoordinates) {
  const Scene s = parseSceneText(kHexapodPlane, kBesideManipulators, panelDeclarations()).scene;
  EXPECT_EQ(s.mechanism->family(), "gough-stewart");
  const Plane& p = s.plane();
  EXPECT_EQ(p.coordinateCount, 6);
  EXPECT_EQ(p.uAxis(), 1);  // y
  EXPECT_EQ(p.vAxis(), 0);  // x
  EXPECT_EQ(p.uRange, (std::array<double, 2>{-100, 100}));
  EXPECT_EQ(p.vRange, (std::array<double, 2>{-150, 150}));
  EXPECT_EQ(p.uCount(), 101);
  EXPECT_EQ(p.vCount(), 151);
  const std::array<double, kMaxDof> q = p.coordinates(7, 8);
  EXPECT_EQ(q, (std::array<double, kMaxDof>{8, 7, 420, 5, -3, 10}));
  EXPECT_EQ(s.panels[0].fields, std::vector<Field>{Field::L6});
}

TEST(SceneFile, AFreeFormVolumeOfThePlanar3RprAndThePapersFormMeanTheSame) {
  const Scene planar = parseSceneText(R"(
manipulator = "merlet-3rpr.toml"
[volume]
free = ["x", "y", "phi"]
x = [-5, 15]
y = [-5, 15]
phi = [-180, 180]
step = [0.5, 0.5, 5]
[[panels]]
kind = "isosurface"
fields = ["det_D_omega"]
)",
                                      kBesideManipulators, panelDeclarations())
                           .scene;
  const Volume& v = std::get<Volume>(planar.domain);
  EXPECT_EQ(v.axes, (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(v.count(0), 41);
  EXPECT_EQ(v.count(2), 73);
  // The paper's family: free = ["theta2", "theta3"] at theta1 is `fixed = "theta1"`.
  const Scene given = parse(R"(
[plane]
free = ["theta2", "theta3"]
theta2 = [0, 360]
theta3 = [0, 360]
at = { theta1 = 30 }
[[panels]]
kind = "contour"
fields = ["det_D"]
)")
                          .scene;
  const Scene paper = parse(R"(
[plane]
fixed = "theta1"
value = 30
[[panels]]
kind = "contour"
fields = ["det_D"]
)")
                          .scene;
  EXPECT_EQ(given.plane().axes, paper.plane().axes);
  EXPECT_EQ(given.plane().at, paper.plane().at);
  EXPECT_EQ(given.plane().size(), paper.plane().size());
}

TEST(SceneFile, AFreeFormDomainRefusesWhatItCannotMean) {
  const auto withPlane = [](std::string_view plane, std::string_view field = "det_D_omega") {
    return "manipulator = \"hexapod-general.toml\"\n[plane]\n" + std::string(plane) +
           "\n[[panels]]\nkind = \"contour\"\nfields = [\"" + std::string(field) + "\"]\n";
  };
  const std::string at = "at = { z = 420, theta1 = 0, theta2 = 0, theta3 = 0 }\n";
  const std::string ranges = "x = [-1, 1]\ny = [-1, 1]\n";
  const auto has = [](const std::string& message, std::string_view part) {
    return message.find(part) != std::string::npos;
  };
  // An unknown coordinate, listing the known ones.
  std::string e = freeFormError(withPlane("free = [\"x\", \"w\"]\n" + ranges + at));
  EXPECT_TRUE(has(e,
                  "plane.free[1]: 'w' is not a coordinate (the coordinates of a gough-stewart "
                  "design: x, y, z, theta1, theta2 or theta3)"))
      << e;
  // Named twice.
  e = freeFormError(withPlane("free = [\"x\", \"x\"]\n" + ranges + at));
  EXPECT_TRUE(has(e, "plane.free[1]: 'x' is named twice")) << e;
  // A coordinate missing from `at`.
  e = freeFormError(
      withPlane("free = [\"x\", \"y\"]\n" + ranges + "at = { z = 420, theta1 = 0, theta2 = 0 }\n"));
  EXPECT_TRUE(has(e, "plane.at: missing theta3")) << e;
  // A free coordinate given a value.
  e = freeFormError(withPlane("free = [\"x\", \"y\"]\n" + ranges +
                              "at = { x = 1, z = 420, theta1 = 0, theta2 = 0, theta3 = 0 }\n"));
  EXPECT_TRUE(has(e, "plane.at.x: x is free (named in `free`)")) << e;
  // A free coordinate without its range.
  e = freeFormError(withPlane("free = [\"x\", \"y\"]\nx = [-1, 1]\n" + at));
  EXPECT_TRUE(has(e, "missing key 'plane.y' (the range of the free coordinate y, in mm)")) << e;
  // The two forms mixed.
  e = freeFormError(withPlane("free = [\"x\", \"y\"]\nfixed = \"theta1\"\n" + ranges + at));
  EXPECT_TRUE(has(e, "plane.fixed: a [plane] that names its free coordinates")) << e;
  // The paper's form for another family.
  e = freeFormError(withPlane("fixed = \"theta1\"\nvalue = 0\n"));
  EXPECT_TRUE(has(e, "plane: a gough-stewart design's plane names its free coordinates")) << e;
  // One step for coordinates of two units.
  e =
      freeFormError(withPlane("free = [\"x\", \"theta1\"]\nx = [-1, 1]\ntheta1 = [0, 10]\n"
                              "step = 1\nat = { y = 0, z = 420, theta2 = 0, theta3 = 0 }\n"));
  EXPECT_TRUE(has(e,
                  "plane.step: the free coordinates' units differ (x in mm, theta1 in degrees): "
                  "give one step each, as a list of 2"))
      << e;
  // A field the design does not have.
  e = freeFormError(R"(
manipulator = "merlet-3rpr.toml"
[plane]
free = ["x", "y"]
x = [-1, 1]
y = [-1, 1]
at = { phi = 0 }
[[panels]]
kind = "contour"
fields = ["L4"]
)");
  EXPECT_TRUE(has(e,
                  "panels[0].fields[0]: a planar-3rpr design has no L4 (its fields: det_D, "
                  "det_D_omega, det_E, L1, L2, L3, det_D_omega_normalised, det_C)"))
      << e;
  // `free` of another type, and one step missing where the units differ.
  e = freeFormError(withPlane("free = \"x\"\n" + ranges + at));
  EXPECT_TRUE(has(e,
                  "plane.free: expected [string, ...] (the free coordinates' names), got "
                  "string"))
      << e;
  e =
      freeFormError(withPlane("free = [\"x\", \"theta1\"]\nx = [-1, 1]\ntheta1 = [0, 10]\n"
                              "at = { y = 0, z = 420, theta2 = 0, theta3 = 0 }\n"));
  EXPECT_TRUE(has(e, "missing key 'plane.step': the free coordinates' units differ")) << e;
  e = freeFormError(withPlane("free = [\"x\", \"y\"]\n" + ranges + at + "step = true\n"));
  EXPECT_TRUE(has(e, "plane.step: expected a number or a list of 2 numbers, got boolean")) << e;
  // The rotation vector's ball is the paper's family's alone.
  e = freeFormError("convention = \"rotvec\"\n" + withPlane("free = [\"x\", \"y\"]\n" + ranges +
                                                            "at = { z = 420, r1 = 0, r2 = 0, "
                                                            "r3 = 0 }\n"));
  EXPECT_TRUE(has(e,
                  "convention: rotvec (the ball |r| <= 180 degrees) is drawn for the paper's "
                  "family only, for now"))
      << e;
  // Marks of three coordinates on a pose of six; one of six off the plane.
  e = freeFormError(withPlane("free = [\"x\", \"y\"]\n" + ranges + at) + "marks = [[0, 0, 0]]\n");
  EXPECT_TRUE(has(e,
                  "panels[0].marks[0]: a pose of 6 coordinates (x y z theta1 theta2 theta3), got "
                  "3"))
      << e;
  e = freeFormError(withPlane("free = [\"x\", \"y\"]\n" + ranges + at) +
                    "marks = [[0, 0, 500, 0, 0, 0]]\n");
  EXPECT_TRUE(has(e, "panels[0].marks[0]: (0, 0, 500, 0, 0, 0): z = 500, not the plane's")) << e;
}

}  // namespace
}  // namespace loci
