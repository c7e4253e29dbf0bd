/// @file test_families.cpp
/// @brief The loci of the other families against the published closed forms: at a fixed turn
/// the planar 3-RPR's are a conic in (x, y) (Sefrioui & Gosselin 1995), a Gough–Stewart
/// platform's at a fixed orientation a cubic surface in (x, y, z) (Mayer St-Onge & Gosselin
/// 2000), and with a planar base a conic in each plane z = const. The vertices are loci's own
/// (level curves and surfaces, refined onto the exact zero set); the fits are independent of it.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <Eigen/SVD>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "../unit/family_designs.hpp"
#include "fields/sampling.hpp"
#include "io/manipulator_file.hpp"
#include "kinematics/families/gough_stewart.hpp"
#include "kinematics/families/planar_3rpr.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/parametrisation.hpp"
#include "render/contours.hpp"
#include "render/level_surface.hpp"

namespace loci {
namespace {

using Monomials = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/// Every monomial of degree ≤ `degree` in the coordinates of a point (2 or 3 of them).
Eigen::VectorXd monomials(const Eigen::VectorXd& p, int degree) {
  std::vector<double> m;
  const int n = static_cast<int>(p.size());
  for (int a = 0; a <= degree; ++a)
    for (int b = 0; a + b <= degree; ++b)
      if (n == 2) {
        m.push_back(std::pow(p[0], a) * std::pow(p[1], b));
      } else {
        for (int c = 0; a + b + c <= degree; ++c)
          m.push_back(std::pow(p[0], a) * std::pow(p[1], b) * std::pow(p[2], c));
      }
  return Eigen::Map<Eigen::VectorXd>(m.data(), static_cast<Eigen::Index>(m.size()));
}

/// The algebraic set of degree `degree` nearest the points (the null vector of their monomials,
/// the points centred and scaled to the unit box), and the largest distance of a point from it,
/// as the first-order (Sampson) distance |f| / |∇f|, in units of the points' spread. Points
/// where the set is singular (|∇f| under 1e-6 of its largest, where two lines cross) are left
/// out.
struct Fit {
  Eigen::VectorXd coefficients;  ///< of the scaled points' monomials
  double worstDistance;          ///< over the spread
};

Fit fitAlgebraic(const std::vector<Eigen::VectorXd>& points, int degree) {
  const int n = static_cast<int>(points[0].size());
  Eigen::VectorXd lo = points[0], hi = points[0];
  for (const Eigen::VectorXd& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::VectorXd centre = 0.5 * (lo + hi);
  const double spread = (hi - lo).maxCoeff();
  const auto scaled = [&](const Eigen::VectorXd& p) {
    return Eigen::VectorXd((p - centre) / spread);
  };
  const Eigen::Index terms = monomials(scaled(points[0]), degree).size();
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(points.size()), terms);
  for (std::size_t k = 0; k < points.size(); ++k)
    rows.row(static_cast<Eigen::Index>(k)) = monomials(scaled(points[k]), degree).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(rows, Eigen::ComputeThinV);
  const Eigen::VectorXd c = svd.matrixV().col(terms - 1);
  const auto f = [&](const Eigen::VectorXd& x) { return monomials(x, degree).dot(c); };
  std::vector<double> gradients, values;
  for (const Eigen::VectorXd& p : points) {
    const Eigen::VectorXd x = scaled(p);
    Eigen::VectorXd g(n);
    for (int a = 0; a < n; ++a) {
      Eigen::VectorXd plus = x, minus = x;
      plus[a] += 1e-6;
      minus[a] -= 1e-6;
      g[a] = (f(plus) - f(minus)) / 2e-6;
    }
    gradients.push_back(g.norm());
    values.push_back(std::abs(f(x)));
  }
  const double largest = *std::max_element(gradients.begin(), gradients.end());
  double worst = 0;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (gradients[k] > 1e-6 * largest) worst = std::max(worst, values[k] / gradients[k]);
  return {c, worst};  // distances of the scaled points: already over the spread
}

/// The vertices of det D_ω = 0 on a plane of `m`, as loci draws them (refined level curves).
std::vector<Eigen::VectorXd> lociOnPlane(const Mechanism& m, const Plane& plane) {
  const Parametrisation& zyx = *findParametrisation("zyx");
  const SampledPlane sampled = samplePlane(m, zyx, plane);
  const vtkSmartPointer<vtkImageData> image = toImageData(sampled);
  const vtkSmartPointer<vtkPolyData> curves =
      levelCurves(sampled, image, m, zyx, Field::DetDOmega, {0.0});
  std::vector<Eigen::VectorXd> points;
  for (vtkIdType k = 0; k < curves->GetNumberOfPoints(); ++k) {
    double x[3];
    curves->GetPoint(k, x);
    points.push_back(Eigen::Vector2d(x[0], x[1]));
  }
  return points;
}

std::unique_ptr<Mechanism> planar(std::array<Vec3, 3> base, std::array<Vec3, 3> platform) {
  return makePlanar3Rpr({base, platform, 2.0});
}

Plane xyPlane(double phiDeg, double half) {
  Plane p;
  p.coordinateCount = 3;
  p.axes = {0, 1};
  p.at = {0, 0, phiDeg};
  p.uRange = {-half, half};
  p.vRange = {-half, half};
  p.step = half / 100;
  return p;
}

// Merlet's design (the ALIAS manual's) at φ = 30°: a proper conic, and no line fits it.
TEST(PlanarLoci, AtAFixedTurnTheyAreAConic) {
  const auto m = planar({Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(3, 10, 0)},
                        {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(2, 2, 0)});
  const std::vector<Eigen::VectorXd> points = lociOnPlane(*m, xyPlane(30, 20));
  ASSERT_GT(points.size(), 200u);
  EXPECT_LT(fitAlgebraic(points, 2).worstDistance, 1e-9);
  EXPECT_GT(fitAlgebraic(points, 1).worstDistance, 1e-3);
}

// At φ = 0 the same design's conic is degenerate: two lines (its figure shows them crossing).
TEST(PlanarLoci, ADegenerateConicIsAPairOfLines) {
  const auto m = planar({Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(3, 10, 0)},
                        {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(2, 2, 0)});
  const std::vector<Eigen::VectorXd> points = lociOnPlane(*m, xyPlane(0, 20));
  const Fit conic = fitAlgebraic(points, 2);
  EXPECT_LT(conic.worstDistance, 1e-9);
  // A x² + B xy + C y² + D x + E y + F: degenerate where the 3 × 3 matrix of the form is
  // singular, two real lines where moreover B² − 4AC > 0 (monomial order: 1, y, y², x, xy, x²).
  const Eigen::VectorXd& c = conic.coefficients;
  const double F = c[0], E = c[1], C = c[2], D = c[3], B = c[4], A = c[5];
  Eigen::Matrix3d form;
  form << A, B / 2, D / 2, B / 2, C, E / 2, D / 2, E / 2, F;
  EXPECT_LT(std::abs(form.determinant()), 1e-9 * std::pow(c.norm(), 3));
  EXPECT_GT(B * B - 4 * A * C, 1e-3 * c.squaredNorm());
}

// Equilateral base and platform, concentric and turned by φ = 30°: by symmetry a circle about
// the centre (A = C, B = 0, no linear terms).
TEST(PlanarLoci, ASymmetricDesignsConicIsACircle) {
  std::array<Vec3, 3> base, platform;
  for (int i = 0; i < 3; ++i) {
    const double a = radians(90.0 + 120.0 * i);
    base[i] = 10 * Vec3(std::cos(a), std::sin(a), 0);
    platform[i] = 4 * Vec3(std::cos(a), std::sin(a), 0);
  }
  const auto m = planar(base, platform);
  const std::vector<Eigen::VectorXd> points = lociOnPlane(*m, xyPlane(30, 20));
  ASSERT_GT(points.size(), 100u);
  const Fit conic = fitAlgebraic(points, 2);
  EXPECT_LT(conic.worstDistance, 1e-9);
  double radius = 0;
  for (const Eigen::VectorXd& p : points) radius += p.norm() / static_cast<double>(points.size());
  for (const Eigen::VectorXd& p : points) EXPECT_NEAR(p.norm(), radius, 1e-9 * radius);
}

using test::generalHexapod;

// At a fixed (tilted) orientation the loci of a general design, neither base nor platform
// planar, are a cubic surface in (x, y, z): 20 coefficients fit the surface's vertices, 10 (a
// quadric) do not.
TEST(HexapodLoci, AtAFixedOrientationTheyAreACubicSurface) {
  const auto m = generalHexapod();
  Volume v;
  v.coordinateCount = 6;
  v.axes = {0, 1, 2};
  v.at = {0, 0, 0, 10, -8, 15};
  v.ranges = {{{-300, 300}, {-300, 300}, {50, 650}}};
  v.step = {12, 12, 12};
  const Parametrisation& zyx = *findParametrisation("zyx");
  const std::array fields{Field::DetDOmega};
  const SampledVolume sampled = sampleVolume(*m, zyx, v, fields);
  LevelSurfaceReport report;
  const vtkSmartPointer<vtkPolyData> surface = levelSurface(sampled, *m, zyx, 0.0, &report);
  EXPECT_EQ(report.unconverged, 0);
  std::vector<Eigen::VectorXd> points;
  for (vtkIdType k = 0; k < surface->GetNumberOfPoints(); ++k) {
    double x[3];
    surface->GetPoint(k, x);
    points.push_back(Eigen::Vector3d(x[0], x[1], x[2]));
  }
  ASSERT_GT(points.size(), 1000u);
  EXPECT_LT(fitAlgebraic(points, 3).worstDistance, 1e-9);
  EXPECT_GT(fitAlgebraic(points, 2).worstDistance, 1e-3);
}

// With a planar base (every a_i at z = 0) and a tilted orientation, each plane z = const meets
// the loci in a conic.
TEST(HexapodLoci, WithAPlanarBaseAPlaneOfConstantHeightMeetsThemInAConic) {
  GoughStewartDesign d{};
  d.base = {Vec3(300, 40, 0),   Vec3(120, 280, 0),  Vec3(-170, 240, 0),
            Vec3(-290, -60, 0), Vec3(-90, -300, 0), Vec3(190, -220, 0)};
  d.platform = {Vec3(140, 60, 8),    Vec3(20, 150, -12),  Vec3(-110, 100, 5),
                Vec3(-150, -30, -9), Vec3(-30, -160, 14), Vec3(120, -90, -6)};
  d.characteristicLength = 120;
  const auto m = makeGoughStewart(d);
  Plane p;
  p.coordinateCount = 6;
  p.axes = {0, 1};
  p.at = {0, 0, 350, 10, -8, 15};
  p.uRange = {-300, 300};
  p.vRange = {-300, 300};
  p.step = 3;
  const std::vector<Eigen::VectorXd> points = lociOnPlane(*m, p);
  ASSERT_GT(points.size(), 200u);
  EXPECT_LT(fitAlgebraic(points, 2).worstDistance, 1e-9);
  EXPECT_GT(fitAlgebraic(points, 1).worstDistance, 1e-3);
}

}  // namespace
}  // namespace loci

namespace loci {
namespace {

// The paper's family over a volume whose free angles are named out of their order (θ3, θ1, θ2):
// every vertex of the surface, read in that order, lies on det D_ω = 0 to the paper's 1e-10.
TEST(PaperLoci, AVolumeOfAnglesInAnotherOrderIsRefinedInThatOrder) {
  const std::unique_ptr<Mechanism> m = makeSpherical3Ups(paperManipulator());
  const Parametrisation& xyz = defaultParametrisation();
  Volume v;
  v.axes = {2, 0, 1};
  v.ranges = {{{200, 260}, {0, 60}, {100, 160}}};
  v.step = {3, 3, 3};
  const std::array fields{Field::DetDOmega};
  const SampledVolume sampled = sampleVolume(*m, xyz, v, fields);
  LevelSurfaceReport report;
  const vtkSmartPointer<vtkPolyData> surface = levelSurface(sampled, *m, xyz, 0.0, &report);
  ASSERT_GT(surface->GetNumberOfPoints(), 50);
  EXPECT_EQ(report.unconverged, 0);
  for (vtkIdType k = 0; k < surface->GetNumberOfPoints(); ++k) {
    double x[3];
    surface->GetPoint(k, x);
    const std::array<double, kMaxDof> q = v.coordinates(Vec3(x[0], x[1], x[2]));
    EXPECT_LE(
        std::abs(evaluateField(Field::DetDOmega, *m, xyz, std::span<const double>(q.data(), 3))),
        1e-10 * report.maxAbs * (1 + 1e-9))
        << "vertex " << k;
  }
}

}  // namespace
}  // namespace loci

namespace loci {
namespace {

// A spherical 3-RRR of no symmetry over ZYX angles in working mode +++ (29 % of the volume out
// of its reach): every vertex of its type II surface is singular to 1e-9 of Hadamard's bound
// (det D_ω / sin³ α2), those where it meets the boundary of reach too, and within reach; and the
// surface reach = 0 (type I) has every vertex on it to 1e-12 of max |reach|.
TEST(WorkingModeVolume, TheGeneral3RrrsTypeIIAndTypeISurfaces) {
  const auto design =
      loadDesignFile(std::string(LOCI_TEST_DATA) + "/manipulators/spherical-3rrr-general.toml");
  const auto m = design.mechanism->inWorkingMode("+++");
  const Parametrisation& c = *findParametrisation("zyx");
  Volume v;
  v.axes = {0, 1, 2};
  v.ranges = {{{-180, 180}, {-81, 81}, {-180, 180}}};
  v.step = {6, 6, 6};
  const std::vector<Field> fields{Field::DetDOmega, Field::DetC, Field::Reach};
  const SampledVolume sampled = sampleVolume(*m, c, v, fields);
  const auto at = [&](Field f, const double* q) {
    const std::array<double, kMaxDof> all = v.coordinates(Vec3(q[0], q[1], q[2]));
    return evaluateField(f, *m, c, std::span<const double>(all.data(), 3));
  };
  LevelSurfaceReport report;
  const vtkSmartPointer<vtkPolyData> typeII = levelSurface(sampled, *m, c, 0, &report);
  ASSERT_GT(typeII->GetNumberOfPoints(), 1000);
  ASSERT_NE(typeII->GetPointData()->GetArray("reach"), nullptr);
  // Every point of a triangle (points left out with theirs are in none).
  std::vector<char> used(static_cast<std::size_t>(typeII->GetNumberOfPoints()), 0);
  vtkNew<vtkIdList> ids;
  for (typeII->GetPolys()->InitTraversal(); typeII->GetPolys()->GetNextCell(ids);)
    for (vtkIdType n = 0; n < ids->GetNumberOfIds(); ++n) used[ids->GetId(n)] = 1;
  for (vtkIdType k = 0; k < typeII->GetNumberOfPoints(); ++k) {
    if (!used[k]) continue;
    double q[3];
    typeII->GetPoint(k, q);
    ASSERT_FALSE(std::isnan(at(Field::DetC, q)))
        << "out of reach at " << q[0] << " " << q[1] << " " << q[2];
    EXPECT_LE(std::abs(at(Field::DetDOmegaNormalised, q)), 1e-9)
        << q[0] << " " << q[1] << " " << q[2];
  }
  // Where it meets the boundary of reach: most of the cut's vertices moved along the boundary
  // onto the surface, the others left out with their triangles (a tenth of the surface's points
  // at most, at this 6° step).
  EXPECT_GT(report.settledOnBoundary, report.onReachBoundary / 2);
  EXPECT_LE(report.leftOut, 0.1 * typeII->GetNumberOfPoints());
  RecordProperty("left_out", report.leftOut);
  RecordProperty("settled_on_boundary", report.settledOnBoundary);
  const vtkSmartPointer<vtkPolyData> typeI = levelSurface(sampled, *m, c, 0, &report, Field::Reach);
  ASSERT_GT(typeI->GetNumberOfPoints(), 1000);
  EXPECT_EQ(report.unconverged, 0);
  for (vtkIdType k = 0; k < typeI->GetNumberOfPoints(); ++k) {
    double q[3];
    typeI->GetPoint(k, q);
    EXPECT_LE(std::abs(at(Field::Reach, q) + kReachRounding), 1e-12 * report.maxAbs);
  }
}

}  // namespace
}  // namespace loci
