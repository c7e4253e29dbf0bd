/// @file test_level_surface.cpp
/// @brief The surface det D_ω = 0 of a sampled volume: every vertex on the exact surface by the
/// per-pose functions, its normals the analytic gradient, its front towards det D_ω > 0, its
/// boundary on the domain's box faces and the rotation vector's sphere, and the same
/// singular rotations whatever the parametrisation.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "fields/sampling.hpp"
#include "io/scene_file.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/singularity.hpp"
#include "render/figure.hpp"
#include "render/level_surface.hpp"
#include "render/panel_kinds.hpp"

namespace loci {
namespace {

constexpr double kDegree = radians(1.0);

Vec3 pointOf(vtkPolyData* s, vtkIdType k) {
  Vec3 q;
  s->GetPoint(k, q.data());
  return q;
}

double detDOmegaAt(const Parametrisation& c, const Vec3& qDeg) {
  return jacobianDOmega(paperManipulator(), orientation(c, qDeg * kDegree).rotation).determinant();
}

/// The largest |det D_ω| over the volume's samples in its domain.
double maxAbsOf(const SampledVolume& s) {
  const Volume& v = s.volume;
  double m = 0;
  for (int k = 0; k < v.count(2); ++k)
    for (int j = 0; j < v.count(1); ++j)
      for (int i = 0; i < v.count(0); ++i) {
        const Vec3 q(v.coordinate(0, i), v.coordinate(1, j), v.coordinate(2, k));
        if (v.contains(q))
          m = std::max(m, std::abs(s[Field::DetDOmega][i + v.count(0) * (j + v.count(1) * k)]));
      }
  return m;
}

struct Surface {
  SampledVolume sampled;
  vtkSmartPointer<vtkPolyData> polys;
  LevelSurfaceReport report;
};

Surface surfaceOf(const Parametrisation& c, const Volume& v) {
  const std::array fields{Field::DetDOmega};
  Surface s{sampleVolume(paperManipulator(), c, v, fields), nullptr, {}};
  s.polys = levelSurface(s.sampled, *makeSpherical3Ups(paperManipulator()), c, 0.0, &s.report);
  return s;
}

// The angle cube of the paper's design at 6°: every vertex within 1e-9 of max |det D_ω| by the
// per-pose functions (not the sampler), its gradient array the analytic gradient, its
// quaternion its rotation, its lengths its inverse position.
TEST(LevelSurface, EveryVertexIsOnTheExactSurface) {
  Volume cube;
  cube.step.fill(6);
  const Parametrisation& xyz = defaultParametrisation();
  const Surface s = surfaceOf(xyz, cube);
  const vtkIdType n = s.polys->GetNumberOfPoints();
  ASSERT_GT(n, 10000);
  ASSERT_GT(s.polys->GetNumberOfPolys(), 1.8 * n);  // a surface: about 2 triangles a point
  const double maxAbs = maxAbsOf(s.sampled);
  EXPECT_EQ(s.report.maxAbs, maxAbs);
  EXPECT_EQ(s.report.unconverged, 0);
  double worst = 0;
  vtkDataArray* gradient = s.polys->GetPointData()->GetArray("gradient");
  vtkDataArray* quaternion = s.polys->GetPointData()->GetArray("quaternion");
  vtkDataArray* lengths = s.polys->GetPointData()->GetArray("lengths");
  ASSERT_TRUE(gradient && quaternion && lengths);
  for (vtkIdType k = 0; k < n; ++k) {
    const Vec3 q = pointOf(s.polys, k);
    worst = std::max(worst, std::abs(detDOmegaAt(xyz, q)) / maxAbs);
    if (k % 97) continue;
    const double h = 1e-4;  // degrees
    for (int j = 0; j < 3; ++j) {
      const Vec3 dq = Vec3::Unit(j) * h;
      EXPECT_NEAR(gradient->GetComponent(k, j),
                  (detDOmegaAt(xyz, q + dq) - detDOmegaAt(xyz, q - dq)) / (2 * h), 1e-6 * maxAbs);
    }
    const Mat3 r = orientation(xyz, q * kDegree).rotation;
    const Eigen::Quaterniond w(quaternion->GetComponent(k, 0), quaternion->GetComponent(k, 1),
                               quaternion->GetComponent(k, 2), quaternion->GetComponent(k, 3));
    EXPECT_GE(w.w(), 0);
    EXPECT_LT((w.toRotationMatrix() - r).norm(), 1e-12);
    const Vec3 l = actuatorLengths(paperManipulator(), r);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(lengths->GetComponent(k, i), l[i], 1e-9);
  }
  std::printf("%lld vertices, worst |det D_ω| = %.3g of its max over the cube\n",
              static_cast<long long>(n), worst);
  EXPECT_LE(worst, 1e-9);
}

// Each triangle's front (counter-clockwise) side faces det D_ω > 0: a small step off each of its
// vertices (on the exact surface) along its normal finds det D_ω > 0, the step back < 0.
TEST(LevelSurface, TrianglesFaceThePositiveSide) {
  Volume cube;
  cube.step.fill(8);
  const Surface s = surfaceOf(defaultParametrisation(), cube);
  vtkCellArray* polys = s.polys->GetPolys();
  vtkIdType n = 0;
  int wrong = 0, tested = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);) {
    const Vec3 a = pointOf(s.polys, ids[0]), b = pointOf(s.polys, ids[1]),
               c = pointOf(s.polys, ids[2]);
    const Vec3 normal = (b - a).cross(c - a);
    if (normal.norm() < 1e-6) continue;  // a sliver: no direction to test
    const Vec3 off = 1e-3 * normal.normalized();
    for (const Vec3& p : {a, b, c}) {
      ++tested;
      wrong += !(detDOmegaAt(defaultParametrisation(), p + off) > 0 &&
                 detDOmegaAt(defaultParametrisation(), p - off) < 0);
    }
  }
  EXPECT_GT(tested, 10000);
  // Unoriented, half would be wrong; oriented, only where an 8° triangle's normal is far from the
  // surface's (where sheets come close or curve hard): 0.12 % measured.
  EXPECT_LE(wrong, tested / 200) << wrong << " of " << tested;
}

// A volume narrower than the angles' turn: the surface ends on its box's faces, exactly.
TEST(LevelSurface, TheSurfaceEndsOnTheBoxFaces) {
  Volume box;
  box.ranges = {{{20, 140}, {-60, 60}, {0, 360}}};
  box.step = {4, 3, 6};
  const Surface s = surfaceOf(defaultParametrisation(), box);
  int onFaces = 0;
  for (vtkIdType k = 0; k < s.polys->GetNumberOfPoints(); ++k) {
    const Vec3 q = pointOf(s.polys, k);
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(q[a], box.ranges[a][0]);
      EXPECT_LE(q[a], box.ranges[a][1]);
      onFaces += q[a] == box.ranges[a][0] || q[a] == box.ranges[a][1];
    }
  }
  EXPECT_GT(onFaces, 100);
  EXPECT_EQ(s.report.unconverged, 0);
}

// The rotation vector's ball: no vertex outside |r| ≤ 180°, and the surface's edge on the sphere.
TEST(LevelSurface, TheRotationVectorsSurfaceEndsOnItsSphere) {
  Volume ball;
  ball.ranges = {{{-180, 180}, {-180, 180}, {-180, 180}}};
  ball.step.fill(8);
  ball.ballRadiusDeg = 180;
  const Parametrisation& rotvec = *findParametrisation("rotvec");
  const Surface s = surfaceOf(rotvec, ball);
  int onSphere = 0;
  for (vtkIdType k = 0; k < s.polys->GetNumberOfPoints(); ++k) {
    const double r = pointOf(s.polys, k).norm();
    EXPECT_LE(r, 180 + 1e-9);
    onSphere += std::abs(r - 180) <= 1e-9;
  }
  EXPECT_GT(onSphere, 100);
  EXPECT_EQ(s.report.unconverged, 0);
}

// A face of the box across the ball, off its centre (r3 ≤ 90°): vertices where the face meets
// the sphere stay on both, and none leaves the face, the sphere or the box.
TEST(LevelSurface, AFaceAcrossTheBallHoldsItsVerticesOnBoth) {
  Volume part;
  part.ranges = {{{-180, 180}, {-180, 180}, {-180, 90}}};
  part.step.fill(6);
  part.ballRadiusDeg = 180;
  const Surface s = surfaceOf(*findParametrisation("rotvec"), part);
  int onBoth = 0;
  for (vtkIdType k = 0; k < s.polys->GetNumberOfPoints(); ++k) {
    const Vec3 q = pointOf(s.polys, k);
    EXPECT_LE(q.norm(), 180 + 1e-9);
    EXPECT_LE(q[2], 90);
    onBoth += q[2] == 90 && std::abs(q.norm() - 180) <= 1e-9;
  }
  EXPECT_GT(onBoth, 2);
  EXPECT_EQ(s.report.unconverged, 0);
}

// A volume the surface does not meet: no triangle, no vertex, no failure.
TEST(LevelSurface, AVolumeWithoutTheSurfaceGivesAnEmptyOne) {
  Volume near;
  near.ranges = {{{28, 32}, {128, 132}, {228, 232}}};
  near.step.fill(1);
  const Surface s = surfaceOf(defaultParametrisation(), near);
  EXPECT_EQ(s.polys->GetNumberOfPoints(), 0);
  EXPECT_EQ(s.polys->GetNumberOfPolys(), 0);
  EXPECT_EQ(s.report.unconverged, 0);
}

// det D_ω is the manipulator's, whatever the coordinates: the rotations of every parametrisation's
// surface vertices are singular.
TEST(LevelSurface, VertexRotationsAreSingularWhateverTheParametrisation) {
  const double bound = detDOmegaBound(paperManipulator());
  for (const Parametrisation& c : parametrisations()) {
    Volume v;
    v.step.fill(15);
    if (c.ballRadiusDeg() > 0) {
      v.ranges = {{{-180, 180}, {-180, 180}, {-180, 180}}};
      v.ballRadiusDeg = 180;
    }
    const Surface s = surfaceOf(c, v);
    ASSERT_GT(s.polys->GetNumberOfPoints(), 100) << c.name;
    vtkDataArray* quaternion = s.polys->GetPointData()->GetArray("quaternion");
    double worst = 0;
    for (vtkIdType k = 0; k < s.polys->GetNumberOfPoints(); ++k) {
      const Eigen::Quaterniond w(quaternion->GetComponent(k, 0), quaternion->GetComponent(k, 1),
                                 quaternion->GetComponent(k, 2), quaternion->GetComponent(k, 3));
      worst = std::max(
          worst,
          std::abs(jacobianDOmega(paperManipulator(), w.toRotationMatrix()).determinant()) / bound);
    }
    EXPECT_LE(worst, 1e-9) << c.name << ": " << s.report.unconverged << " unconverged of "
                           << s.polys->GetNumberOfPoints() << ", worst residual "
                           << s.report.worstResidual / bound;
  }
}

using Vec2 = Eigen::Vector2d;
using Segment = std::pair<Vec2, Vec2>;

double distanceTo(const Vec2& p, const Segment& s) {
  const Vec2 d = s.second - s.first;
  const double t =
      d.squaredNorm() > 0 ? std::clamp((p - s.first).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (s.first + t * d - p).norm();
}

double distanceTo(const Vec2& p, const std::vector<Segment>& segments) {
  double d = 1e300;
  for (const Segment& s : segments) d = std::min(d, distanceTo(p, s));
  return d;
}

// A plane's loci are the surface cut by that plane: fig02's curves of det D_ω = 0 (θ₁ = 60°,
// sampled at 1° and refined in the plane) and the section of the volume-xyz scene's surface
// (sampled at 4° over the cube and refined in 3D) by the plane θ₁ = 60°. Every vertex of fig02's
// curves is on the volume's surface to its refinement tolerance (1e-9 of the volume's max
// |det D_ω|); the two drawings are within the 4° mesh's chord of each other, both ways (0.32°
// and 0.27° measured).
TEST(LevelSurface, APlanesLociAreTheSurfaceCutByThePlane) {
  const Scene plane = loadSceneFile(std::string(LOCI_SCENES) + "/fig02.toml", panelKinds()).scene;
  const Scene volume =
      loadSceneFile(std::string(LOCI_SCENES) + "/volume-xyz.toml", panelKinds()).scene;
  const Figure curves = computeFigure(plane), surface = computeFigure(volume);
  const double maxAbs = maxAbsOf(surface.volume());
  const Parametrisation& xyz = *volume.parametrisation;

  // fig02's curves of det D_ω (representation 0: the manipulator's own), as segments in (θ₂, θ₃).
  std::vector<Segment> loci;
  std::vector<Vec2> lociPoints;
  vtkDataArray* representation = curves.curves->GetCellData()->GetArray("representation");
  vtkCellArray* lines = curves.curves->GetLines();
  vtkIdType n = 0, cell = 0;
  const vtkIdType* ids = nullptr;
  double worstResidual = 0;
  for (lines->InitTraversal(); lines->GetNextCell(n, ids); ++cell) {
    if (representation->GetComponent(cell, 0) != 0) continue;
    for (vtkIdType k = 0; k < n; ++k) {
      double p[3];
      curves.curves->GetPoint(ids[k], p);
      lociPoints.emplace_back(p[0], p[1]);
      worstResidual =
          std::max(worstResidual, std::abs(detDOmegaAt(xyz, Vec3(60, p[0], p[1]))) / maxAbs);
      if (k > 0) loci.emplace_back(lociPoints[lociPoints.size() - 2], lociPoints.back());
    }
  }
  ASSERT_GT(lociPoints.size(), 500u);
  EXPECT_LE(worstResidual, 1e-9);

  // The section of the surface's triangles by θ₁ = 60°.
  std::vector<Segment> section;
  vtkCellArray* polys = surface.curves->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);) {
    std::vector<Vec2> crossing;
    for (int e = 0; e < 3; ++e) {
      const Vec3 a = pointOf(surface.curves, ids[e]), b = pointOf(surface.curves, ids[(e + 1) % 3]);
      if ((a[0] - 60) * (b[0] - 60) < 0 || (a[0] == 60 && b[0] != 60)) {
        const double t = (60 - a[0]) / (b[0] - a[0]);
        crossing.emplace_back(a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]));
      }
    }
    if (crossing.size() == 2) section.emplace_back(crossing[0], crossing[1]);
  }
  ASSERT_GT(section.size(), 200u);

  double lociToSection = 0, sectionToLoci = 0;
  for (const Vec2& p : lociPoints) lociToSection = std::max(lociToSection, distanceTo(p, section));
  for (const Segment& s : section)
    for (const Vec2& p : {s.first, s.second})
      sectionToLoci = std::max(sectionToLoci, distanceTo(p, loci));
  std::printf(
      "fig02's loci to the section of volume-xyz's surface: %.3g°; back: %.3g°; fig02's "
      "vertices on the surface to %.2g of max |det D_ω|\n",
      lociToSection, sectionToLoci, worstResidual);
  EXPECT_LT(lociToSection, 0.5);
  EXPECT_LT(sectionToLoci, 0.5);
}

}  // namespace
}  // namespace loci
