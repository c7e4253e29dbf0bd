/// @file test_contours.cpp
/// @brief The curves of every paper figure: each vertex on its curve (residuals recomputed
/// here from the vertex coordinates), no branch missing, no jump along a polyline.
#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "figure/panel_declarations.hpp"
#include "figure/titles.hpp"
#include "io/scene_file.hpp"
#include "kinematics/inverse_position.hpp"
#include "render/figure.hpp"
#include "render/panel_kinds.hpp"

namespace loci {
namespace {

class PaperFigureCurves : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    // A paper figure by name, or a scene of tests/data/scenes by its path there.
    const std::string name = GetParam();
    const std::string file = name.find('/') == std::string::npos
                                 ? std::string(LOCI_SCENES) + "/" + name + ".toml"
                                 : std::string(LOCI_TEST_DATA) + "/scenes/" + name + ".toml";
    scene_ = loadSceneFile(file, panelKinds()).scene;
    figure_ = computeFigure(scene_);
  }
  Scene scene_;
  Figure figure_;
};

double maxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// The renderer's kinds are the declared ones, one each, in the declarations' order; a scene
// read with them gets each panel's kind.
TEST(PanelKinds, OneKindForEachDeclarationInItsOrder) {
  ASSERT_EQ(panelKinds().size(), panelDeclarations().size());
  for (std::size_t k = 0; k < panelKinds().size(); ++k) {
    EXPECT_EQ(&panelKinds()[k]->declaration(), panelDeclarations()[k]);
    EXPECT_EQ(findPanelKind(panelDeclarations()[k]->name), panelKinds()[k]);
  }
  const Scene s = loadSceneFile(std::string(LOCI_SCENES) + "/fig02.toml", panelKinds()).scene;
  ASSERT_EQ(s.panels.size(), 2u);
  EXPECT_EQ(s.panels[1].kind, findPanelKind("contour"));
  EXPECT_EQ(s.panels[1].declaration, &contourDeclaration());
}

TEST_P(PaperFigureCurves, EveryVertexIsOnItsCurve) {
  vtkPolyData* curves = figure_.curves;
  ASSERT_GT(curves->GetNumberOfLines(), 0);
  auto* fields = vtkIntArray::SafeDownCast(curves->GetCellData()->GetArray("field"));
  auto* levels = vtkDoubleArray::SafeDownCast(curves->GetCellData()->GetArray("level"));
  ASSERT_NE(fields, nullptr);
  ASSERT_NE(levels, nullptr);
  double worstDet = 0, worstLength = 0;
  vtkNew<vtkIdList> ids;
  vtkIdType cell = curves->GetNumberOfVerts();  // the cells: vertices first, then lines
  vtkCellArray* lines = curves->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(ids); ++cell) {
    const Field f = static_cast<Field>(fields->GetValue(cell));
    const double level = levels->GetValue(cell);
    const double scale = describe(f).usesLengths ? 1.0 : maxAbs(figure_.plane()[f]);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      double x[3];
      curves->GetPoint(ids->GetId(k), x);
      EXPECT_EQ(x[2], 0.0);
      const Vec3 angles = scene_.plane().angles(x[0], x[1]);
      const double r =
          std::abs(evaluateField(f, scene_.manipulator, *scene_.parametrisation, angles) - level) /
          scale;
      (describe(f).usesLengths ? worstLength : worstDet) =
          std::max(describe(f).usesLengths ? worstLength : worstDet, r);
      // The joint-space arrays are the lengths at the vertex.
      const Vec3 l = actuatorLengths(
          scene_.manipulator, orientation(*scene_.parametrisation, radians(angles)).rotation);
      for (int i = 0; i < 3; ++i)
        EXPECT_DOUBLE_EQ(curves->GetPointData()
                             ->GetArray(("L" + std::to_string(i + 1)).c_str())
                             ->GetComponent(ids->GetId(k), 0),
                         l[i]);
    }
  }
  EXPECT_LE(worstDet, 1e-9);     // |det D| ≤ 1e-9 · max |det D| over the plane
  EXPECT_LE(worstLength, 1e-6);  // |L_i − level| ≤ 1e-6 mm
  std::printf("%s: %lld vertices, worst |det D|/max %.2e, worst |L − level| %.2e mm\n", GetParam(),
              static_cast<long long>(curves->GetNumberOfPoints()), worstDet, worstLength);
}

// Wherever the field crosses its level between two neighbouring samples, a curve passes
// within one cell of that grid edge: no branch is missing.
TEST_P(PaperFigureCurves, NoBranchIsMissing) {
  const Plane& p = scene_.plane();
  vtkPolyData* curves = figure_.curves;
  auto* fields = vtkIntArray::SafeDownCast(curves->GetCellData()->GetArray("field"));
  auto* levels = vtkDoubleArray::SafeDownCast(curves->GetCellData()->GetArray("level"));
  // Every (field, level) drawn, and a coarse occupancy grid of the curves' vertices.
  std::vector<std::pair<Field, double>> drawn;
  const vtkIdType verts = curves->GetNumberOfVerts();  // cells: vertices first, then lines
  for (vtkIdType c = verts; c < verts + curves->GetNumberOfLines(); ++c) {
    const std::pair<Field, double> key{static_cast<Field>(fields->GetValue(c)),
                                       levels->GetValue(c)};
    if (std::find(drawn.begin(), drawn.end(), key) == drawn.end()) drawn.push_back(key);
  }
  ASSERT_FALSE(drawn.empty());
  const int nu = p.uCount(), nv = p.vCount();
  for (const auto& [field, level] : drawn) {
    std::vector<char> near(static_cast<std::size_t>(nu) * nv, 0);
    vtkNew<vtkIdList> ids;
    vtkIdType c = 0;
    vtkCellArray* lines = curves->GetLines();
    for (lines->InitTraversal(); lines->GetNextCell(ids); ++c) {
      if (static_cast<Field>(fields->GetValue(c)) != field || levels->GetValue(c) != level)
        continue;
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
        double x[3];
        curves->GetPoint(ids->GetId(k), x);
        const int i = static_cast<int>(std::floor((x[0] - p.uRange[0]) / p.uSpacing()));
        const int j = static_cast<int>(std::floor((x[1] - p.vRange[0]) / p.vSpacing()));
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int a = std::clamp(i + di, 0, nu - 1), b = std::clamp(j + dj, 0, nv - 1);
            near[static_cast<std::size_t>(b) * nu + a] = 1;
          }
      }
    }
    const std::vector<double>& f = figure_.plane()[field];
    int crossings = 0, missed = 0;
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i + 1 < nu; ++i) {
        const std::size_t k = static_cast<std::size_t>(j) * nu + i;
        // Within the domain (a plane of rotation vectors: its disc in the ball) only.
        if (!p.contains(p.u(i), p.v(j)) || !p.contains(p.u(i + 1), p.v(j))) continue;
        if (((f[k] - level) < 0) != ((f[k + 1] - level) < 0) &&
            std::abs(f[k] - level) > 1e-6 * maxAbs(f) &&
            std::abs(f[k + 1] - level) > 1e-6 * maxAbs(f)) {
          ++crossings;
          missed += near[k] == 0;
        }
      }
    EXPECT_GT(crossings, 0);
    EXPECT_EQ(missed, 0) << fieldName(field) << " = " << level << ": " << missed << " of "
                         << crossings << " grid-edge crossings have no curve nearby";
  }
}

// Consecutive vertices of a polyline are neighbours: at most about one cell diagonal apart.
TEST_P(PaperFigureCurves, PolylinesHaveNoJumps) {
  vtkPolyData* curves = figure_.curves;
  const double cell = std::max(scene_.plane().uSpacing(), scene_.plane().vSpacing());
  vtkNew<vtkIdList> ids;
  vtkCellArray* lines = curves->GetLines();
  double longest = 0;
  for (lines->InitTraversal(); lines->GetNextCell(ids);)
    for (vtkIdType k = 1; k < ids->GetNumberOfIds(); ++k) {
      double a[3], b[3];
      curves->GetPoint(ids->GetId(k - 1), a);
      curves->GetPoint(ids->GetId(k), b);
      longest = std::max(longest, std::hypot(a[0] - b[0], a[1] - b[1]));
    }
  EXPECT_LE(longest, 1.5 * cell);
}

// Whole curves: every polyline either closes on itself (its last point is its first) or ends,
// at both ends, on the plane's boundary; and every vertex lies inside the plane's range.
TEST_P(PaperFigureCurves, EveryCurveIsWholeAndInsideThePlane) {
  const Plane& p = scene_.plane();
  vtkPolyData* curves = figure_.curves;
  // The boundary: the range's edges, and for a plane of rotation vectors the circle in which it
  // meets the ball |r| = 180° (to the rounding of the circle's cosine and sine).
  const auto onBoundary = [&](const double x[3]) {
    return x[0] == p.uRange[0] || x[0] == p.uRange[1] || x[1] == p.vRange[0] ||
           x[1] == p.vRange[1] ||
           (p.discRadiusDeg > 0 &&
            std::abs(std::hypot(x[0], x[1]) - p.discRadiusDeg) <= 1e-12 * p.discRadiusDeg);
  };
  int onCircle = 0;
  vtkNew<vtkIdList> ids;
  vtkCellArray* lines = curves->GetLines();
  int closed = 0, open = 0, outside = 0;
  for (lines->InitTraversal(); lines->GetNextCell(ids);) {
    ASSERT_GE(ids->GetNumberOfIds(), 2);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      double x[3];
      curves->GetPoint(ids->GetId(k), x);
      outside += x[0] < p.uRange[0] || x[0] > p.uRange[1] || x[1] < p.vRange[0] ||
                 x[1] > p.vRange[1] ||
                 (p.discRadiusDeg > 0 && std::hypot(x[0], x[1]) > p.discRadiusDeg * (1 + 1e-12));
      onCircle += p.discRadiusDeg > 0 &&
                  std::abs(std::hypot(x[0], x[1]) - p.discRadiusDeg) <= 1e-12 * p.discRadiusDeg;
    }
    double first[3], last[3];
    curves->GetPoint(ids->GetId(0), first);
    curves->GetPoint(ids->GetId(ids->GetNumberOfIds() - 1), last);
    if (ids->GetId(0) == ids->GetId(ids->GetNumberOfIds() - 1)) {
      ++closed;
    } else {
      ++open;
      EXPECT_TRUE(onBoundary(first) && onBoundary(last))
          << "a polyline ends inside the plane, at (" << first[0] << ", " << first[1] << ") or ("
          << last[0] << ", " << last[1] << ")";
    }
  }
  EXPECT_EQ(outside, 0) << "vertices outside the plane's domain";
  // The rotation vector's plane at r3 = 30°: its curves end on the disc of radius √(180² − 30²).
  if (p.discRadiusDeg > 0) {
    EXPECT_NEAR(p.discRadiusDeg, std::sqrt(180.0 * 180 - 30 * 30), 1e-12);
    EXPECT_GE(onCircle, 10) << "curves that run out of the disc end on its circle";
  }
  std::printf("%s: %d closed curves, %d ending on the boundary\n", GetParam(), closed, open);
}

INSTANTIATE_TEST_SUITE_P(Scenes, PaperFigureCurves,
                         ::testing::Values("fig02", "fig03", "fig04", "fig08", "fig09", "fig10",
                                           "fig11", "fig12", "fig13", "referee/several_levels",
                                           "referee/four_panels_odd_ranges",
                                           "referee/normalised_rotvec"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '/', '_');
                           return name;
                         });

// The default title names every panel's fields, the plane and the parametrisation.
TEST(DefaultTitle, NamesEveryPanelsFields) {
  const Scene s = loadSceneFile(std::string(LOCI_TEST_DATA) + "/scenes/referee/untitled_mixed.toml",
                                panelKinds())
                      .scene;
  // No-break spaces in "θ₂ = 130°": a title wraps between coordinates, never inside one.
  EXPECT_EQ(defaultTitle(s),
            "L_{1}, L_{2} and L_{3}, the singularity loci det D = 0 and level curves L_{1} = "
            "400.1622 mm over (θ₁, θ₃) at θ₂\u00a0=\u00a0130°, xyz");
  EXPECT_EQ(levelsText(*s.mechanism, Field::DetDOmega, {-1e15, 0, 2.5e15}),
            "det D_{ω} = −1, 0, 2.5 ×10^{15} mm⁶");
  // Distinct levels never read the same.
  EXPECT_EQ(levelsText(*s.mechanism, Field::DetD, {1.2e15, 1.2004e15}),
            "det D = 1.2, 1.2004 ×10^{15} mm⁶");
}

TEST(ImageData, HoldsEveryFieldAsANamedPointArray) {
  Scene scene;
  scene.domain = Plane{.step = 30};
  const Figure figure = computeFigure(scene);
  for (Field f : kAllFields) {
    vtkDataArray* a = figure.fields->GetPointData()->GetArray(std::string(fieldName(f)).c_str());
    if (!hasField(*scene.mechanism, f)) {  // three legs, and no working modes
      EXPECT_EQ(a, nullptr) << fieldName(f);
      continue;
    }
    ASSERT_NE(a, nullptr) << fieldName(f);
    EXPECT_EQ(a->GetNumberOfTuples(), 13 * 13);
    EXPECT_EQ(a->GetComponent(13 * 2 + 3, 0), figure.plane()[f][13 * 2 + 3]);
  }
  double origin[3], spacing[3];
  figure.fields->GetOrigin(origin);
  figure.fields->GetSpacing(spacing);
  EXPECT_EQ(origin[0], 0);
  EXPECT_EQ(spacing[1], 30);
}

}  // namespace
}  // namespace loci
