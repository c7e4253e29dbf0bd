/// @file test_touch_zeros.cpp
/// @brief Zeros without a sign change (fields/touch_zeros.hpp): the Agile Eye's singular points
/// in a plane of ZYX angles, against those computed here from the geometry alone (where a
/// platform axis v_i = R v0_i lies along its base axis u_i), and a field of the paper's family
/// whose plane is tangent to its singularity surface.
#include "fields/touch_zeros.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include "family_designs.hpp"
#include "fields/sampling.hpp"
#include "fields/simplex.hpp"
#include "fields/touch_certificate.hpp"
#include "kinematics/families/spherical_3rrr.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/manipulator.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/singularity.hpp"

namespace loci {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

/// R = Rz(θ3) Ry(θ2) Rx(θ1), the ZYX convention, written out here.
Mat3 zyx(double t1, double t2, double t3) {
  return (Eigen::AngleAxisd(t3 * kDeg, Vec3::UnitZ()) *
          Eigen::AngleAxisd(t2 * kDeg, Vec3::UnitY()) * Eigen::AngleAxisd(t1 * kDeg, Vec3::UnitX()))
      .toRotationMatrix();
}

/// The points (θ1, θ3) of the plane θ2 = `t2` where some v_i = R v0_i is ±u_i (the leg's axes
/// in line, where its actuator is free), found by a dense search and Gauss–Newton on
/// R v0_i × u_i = 0, each to 1e-12.
std::vector<Vec2> singularPointsByGeometry(double t2, const Spherical3RrrDesign& d) {
  std::vector<Vec2> points;
  for (int leg = 0; leg < 3; ++leg) {
    const auto residual = [&](const Vec2& x) {
      return Vec3((zyx(x[0], t2, x[1]) * d.v0[leg]).cross(d.u[leg]));
    };
    for (double a = -180; a <= 180; a += 3)
      for (double b = -180; b <= 180; b += 3) {
        Vec2 q(a, b);
        if (residual(q).norm() > 0.1) continue;
        for (int k = 0; k < 40; ++k) {
          Eigen::Matrix<double, 3, 2> j;
          const double h = 1e-6;
          for (int c = 0; c < 2; ++c) {
            Vec2 up = q, down = q;
            up[c] += h;
            down[c] -= h;
            j.col(c) = (residual(up) - residual(down)) / (2 * h);
          }
          q -= j.colPivHouseholderQr().solve(residual(q));
        }
        if (residual(q).norm() > 1e-12) continue;
        for (double& x : q) {  // into [−180°, 180°], both ends kept: the plane's edges
          x = std::remainder(x, 360.0);
          if (std::abs(x + 180) < 1e-9) x = -180;
        }
        const auto add = [&](const Vec2& x) {
          bool known = false;
          for (const Vec2& p : points) known = known || (p - x).norm() < 1e-6;
          if (!known) points.push_back(x);
        };
        add(q);
        // A point on an edge of the square is on the opposite edge too.
        for (int c = 0; c < 2; ++c)
          if (q[c] == -180) {
            Vec2 other = q;
            other[c] = 180;
            add(other);
          }
        if (q[0] == -180 && q[1] == -180) add(Vec2(180, 180));
      }
  }
  return points;
}

// The Agile Eye in a plane of ZYX angles, θ2 fixed: det D_ω never changes sign there (it touches
// zero at the points where a leg's axes are in line), every point the search finds is singular by
// the closed form to 1e-9, and every point computed here from the geometry alone is found, to
// 1e-7°.
TEST(TouchZeros, TheAgileEyesSingularPointsInAPlaneOfZyxAngles) {
  const Parametrisation& c = *findParametrisation("zyx");
  for (const char* mode : {"+++", "-+-"}) {
    const auto m = makeSpherical3Rrr(agileEyeDesign())->inWorkingMode(mode);
    for (const double t2 : {30.0, -55.0}) {
      Plane p;
      p.axes = {0, 2};
      p.at[1] = t2;
      p.uRange = {-180, 180};
      p.vRange = {-180, 180};
      p.step = 2;
      const SampledPlane sampled = samplePlane(*m, c, p);
      TouchZeroReport report;
      const std::vector<Vec2> found = touchZeros(sampled, Field::DetDOmega, *m, c, &report);
      const std::vector<Vec2> expected = singularPointsByGeometry(t2, agileEyeDesign());
      ASSERT_GE(expected.size(), 8u);
      for (const Vec2& q : found) {
        const Mat3 r = zyx(q[0], t2, q[1]);
        EXPECT_LE(std::abs(r(0, 0) * r(1, 1) * r(2, 2) + r(0, 2) * r(1, 0) * r(2, 1)), 1e-9)
            << mode << " θ2 = " << t2 << " at " << q.transpose();
      }
      for (const Vec2& q : expected) {
        double nearest = 1e9;
        for (const Vec2& f : found) nearest = std::min(nearest, (f - q).norm());
        EXPECT_LE(nearest, 1e-7) << mode << " θ2 = " << t2 << ": missed " << q.transpose();
      }
      EXPECT_EQ(found.size(), expected.size()) << mode << " θ2 = " << t2;
    }
  }
}

/// A point θ* of the paper's design where the plane θ1 = θ1* is tangent to det D_ω = 0 at an
/// extremum of θ1 on the surface: Newton's method on (f, ∂f/∂θ2, ∂f/∂θ3) = 0 with the analytic
/// gradient and its central differences, from starts on a grid; the first that converges with
/// f's Hessian in (θ2, θ3) definite (a saddle would be two curves crossing, a sign change).
std::optional<Vec3> tangentPlanePoint(const Manipulator& m, const Parametrisation& c) {
  const double scale = detDOmegaBound(m);
  const auto g = [&](const Vec3& q) {
    const FieldValueAndGradient v = fieldValueAndGradient(Field::DetDOmega, m, c, q);
    return Vec3(v.value, v.gradient[1], v.gradient[2]);
  };
  const auto jacobian = [&](const Vec3& q) {
    Mat3 j;
    for (int col = 0; col < 3; ++col) {
      Vec3 up = q, down = q;
      up[col] += 1e-4;
      down[col] -= 1e-4;
      j.col(col) = (g(up) - g(down)) / 2e-4;
    }
    return j;
  };
  for (double a = 5; a < 360; a += 30)
    for (double b = 5; b < 360; b += 30)
      for (double z = 5; z < 360; z += 30) {
        Vec3 q(a, b, z);
        for (int k = 0; k < 50; ++k) {
          const Vec3 step = jacobian(q).colPivHouseholderQr().solve(g(q));
          q -= step;
          if (step.norm() < 1e-12) break;
        }
        for (double& x : q) x -= 360 * std::floor(x / 360);  // into [0°, 360°)
        const FieldValueAndGradient at = fieldValueAndGradient(Field::DetDOmega, m, c, q);
        if (!(std::abs(at.value) < 1e-13 * scale && at.gradient.tail<2>().norm() < 1e-13 * scale &&
              std::abs(at.gradient[0]) > 1e-4 * scale))
          continue;
        const Eigen::Matrix2d h = jacobian(q).block<2, 2>(1, 1);  // ∂(f_2, f_3)/∂(θ2, θ3)
        if (h.determinant() > 1e-2 * h.squaredNorm()) return q;
      }
  return std::nullopt;
}

// The paper's design in the plane θ1 = θ1* tangent to its singularity surface: det D_ω has a
// double zero there, which no sample's sign reveals, and the search finds it; one degree away,
// on either side, the plane cuts the surface in a loop (a sign change, drawn as a curve) or
// misses it, and no zero without a sign change is there.
TEST(TouchZeros, APlaneTangentToThePapersSingularitySurface) {
  const Manipulator m = paperManipulator();
  const auto mechanism = makeSpherical3Ups(m);
  const Parametrisation& c = *findParametrisation("xyz");
  const std::optional<Vec3> tangent = tangentPlanePoint(m, c);
  ASSERT_TRUE(tangent.has_value());
  const auto search = [&](double offset) {
    Plane p;
    p.fix(0, (*tangent)[0] + offset);
    p.uRange = {(*tangent)[1] - 20.3, (*tangent)[1] + 19.7};
    p.vRange = {(*tangent)[2] - 19.6, (*tangent)[2] + 20.4};
    p.step = 1;
    const SampledPlane sampled = samplePlane(*mechanism, c, p);
    TouchZeroReport report;
    std::vector<Vec2> points = touchZeros(sampled, Field::DetDOmega, *mechanism, c, &report);
    // The certificate: every box its bounds leave undecided is about the zero found.
    const TouchCertificateReport certificate =
        certifyTouchZeros(sampled, Field::DetDOmega, *mechanism, c, points, report.tolerance);
    EXPECT_TRUE(certificate.certified()) << "offset " << offset;
    EXPECT_EQ(certificate.sets, static_cast<int>(points.size())) << "offset " << offset;
    EXPECT_EQ(certificate.foundBySets, 0) << "offset " << offset;
    return points;
  };
  const std::vector<Vec2> found = search(0);
  ASSERT_EQ(found.size(), 1u) << "tangent at " << tangent->transpose();
  // A double zero, placed by Newton's method on ∇f = 0 (the simplex alone: to 1e-3°).
  EXPECT_LE((found[0] - tangent->tail<2>()).norm(), 1e-9) << found[0].transpose();
  EXPECT_LE(std::abs(evaluateField(Field::DetDOmega, m, c,
                                   Vec3((*tangent)[0], found[0][0], found[0][1]))),
            1e-9 * detDOmegaBound(m));
  EXPECT_TRUE(search(1).empty());
  EXPECT_TRUE(search(-1).empty());
}

// The certificate on its own: given none of the Agile Eye's points, the sets of boxes its bounds
// leave undecided each lead a search to one, and together to every one the candidates find; for
// the reach, the same twelve (the reach touches zero where det D_ω does).
TEST(TouchZeros, TheCertificateFindsTheAgileEyesPointsByItself) {
  const Parametrisation& c = *findParametrisation("zyx");
  const auto m = makeSpherical3Rrr(agileEyeDesign());
  Plane p;
  p.axes = {0, 2};
  p.at[1] = 30;
  p.uRange = {-180, 180};
  p.vRange = {-180, 180};
  p.step = 2;
  const SampledPlane sampled = samplePlane(*m, c, p);
  for (const Field field : {Field::DetDOmega, Field::Reach}) {
    TouchZeroReport report;
    const std::vector<Vec2> candidates = touchZeros(sampled, field, *m, c, &report);
    std::vector<Vec2> byItself;
    const TouchCertificateReport certificate =
        certifyTouchZeros(sampled, field, *m, c, byItself, report.tolerance);
    EXPECT_TRUE(certificate.certified());
    EXPECT_EQ(certificate.foundBySets, static_cast<int>(candidates.size()));
    ASSERT_EQ(byItself.size(), candidates.size());
    for (const Vec2& q : candidates) {
      double nearest = 1e9;
      for (const Vec2& f : byItself) nearest = std::min(nearest, (f - q).norm());
      // The reach, |u_i × v_i|², has double zeros, placed by Newton's method on ∇f = 0 (the
      // simplex alone, |f| ≤ 1e-9 max |f|, places them to √1e-9 rad, 0.002°); det D_ω has cones,
      // which |f| ≤ 1e-9 max |f| places to about 1e-9 rad.
      EXPECT_LE(nearest, field == Field::Reach ? 1e-10 : 1e-7)
          << fieldName(field) << " " << q.transpose();
    }
  }
}

// Planes of positions at a fixed orientation, where det D_ω is a polynomial of the position (the
// 3-RPR's a conic, the hexapod's a cubic) and its bounds over boxes exact: the 3-RPR's conic at
// φ = 0 (Merlet's design) is a pair of lines crossing on the grid line y = 0, where the gradient is
// zero: the one set of undecided boxes is there, accounted for by the curves drawn through that
// corner (no point is added), and the plane is certified; the hexapod's plane through its cubic
// (hexapod-plane.toml) is certified with no set at all.
TEST(TouchZeros, PlanesOfPositionsAreCertifiedByTheirPolynomials) {
  const Parametrisation& c = *findParametrisation("zyx");
  const auto rpr = test::merlet();
  Plane lines;
  lines.axes = {0, 1};
  lines.uRange = {-5, 15};
  lines.vRange = {-5, 15};
  lines.step = 0.05;
  const SampledPlane sampledLines = samplePlane(*rpr, c, lines);
  TouchZeroReport report;
  std::vector<Vec2> points = touchZeros(sampledLines, Field::DetDOmega, *rpr, c, &report);
  EXPECT_TRUE(points.empty());
  const TouchCertificateReport linesCertificate =
      certifyTouchZeros(sampledLines, Field::DetDOmega, *rpr, c, points, report.tolerance);
  EXPECT_TRUE(linesCertificate.certified());
  EXPECT_EQ(linesCertificate.sets, 1);
  EXPECT_EQ(linesCertificate.onDrawnCurves, 1);
  EXPECT_TRUE(points.empty()) << points.front().transpose();

  const auto gough = test::generalHexapod();
  Plane cubic;
  cubic.coordinateCount = 6;
  cubic.axes = {0, 1};
  cubic.at = {0, 0, 350, 10, -8, 15};
  cubic.uRange = {-300, 300};
  cubic.vRange = {-300, 300};
  cubic.step = 1;
  const SampledPlane sampledCubic = samplePlane(*gough, c, cubic);
  points = touchZeros(sampledCubic, Field::DetDOmega, *gough, c, &report);
  const TouchCertificateReport cubicCertificate =
      certifyTouchZeros(sampledCubic, Field::DetDOmega, *gough, c, points, report.tolerance);
  EXPECT_TRUE(cubicCertificate.certified());
  EXPECT_EQ(cubicCertificate.sets, 0);
  EXPECT_TRUE(points.empty());
  // The normalised det D_ω is no polynomial: no bounds.
  EXPECT_FALSE(certifyPlane(cubic, Field::DetDOmegaNormalised, *gough, c).bounded);
}

/// That `verdict` over `box` (free coordinates u and v, the third held) holds at the points in
/// it: where it says no zero, f has one sign at 64 points of the box; where it says every zero
/// changes sign (no touch, or no touching zero), f and its gradient are nowhere both zero: the
/// least of |f| + Σ_j |∂f/∂q_j| h_j (central differences) over the box, by the simplex from the
/// least of 64 points, stays above 1e-6 of its largest at them. Counts the boxes checked.
void expectVerdictHolds(BoxVerdict verdict, const CoordinateBox& box, int u, int v, Field field,
                        const Mechanism& m, const Parametrisation& c, std::mt19937& random,
                        int& noZero, int& noTouch) {
  if (verdict == BoxVerdict::Undecided) return;
  std::uniform_real_distribution<double> unit(-1, 1);
  const auto f = [&](const PoseVector& q) {
    return evaluateField(field, m, c, std::span<const double>(q.data(), 3));
  };
  const auto pointOf = [&](const Vec2& uv) {  // in the box's two free coordinates, within it
    PoseVector q = box.centre;
    q[u] += std::clamp(uv[0], -1.0, 1.0) * box.half[u];
    q[v] += std::clamp(uv[1], -1.0, 1.0) * box.half[v];
    return q;
  };
  const auto touching = [&](const Vec2& uv) {  // |f| + Σ_j |∂f/∂q_j| h_j
    const PoseVector q = pointOf(uv);
    double sum = std::abs(f(q));
    for (const int j : {u, v}) {
      PoseVector up = q, down = q;
      up[j] += 1e-6;
      down[j] -= 1e-6;
      sum += std::abs(f(up) - f(down)) / 2e-6 * box.half[j];
    }
    return std::isnan(sum) ? 1e300 : sum;
  };
  bool positive = false, negative = false;
  double least = 1e300, largest = 0;
  Vec2 start = Vec2::Zero();
  for (int k = 0; k < 64; ++k) {
    const Vec2 uv(unit(random), unit(random));
    const double value = f(pointOf(uv));
    if (std::isnan(value)) continue;  // out of reach
    positive = positive || value > 0;
    negative = negative || value < 0;
    if (verdict == BoxVerdict::NoZero) {
      EXPECT_NE(value, 0.0);
      continue;
    }
    const double t = touching(uv);
    largest = std::max(largest, t);
    if (t < least) {
      least = t;
      start = uv;
    }
  }
  if (verdict == BoxVerdict::NoZero) {
    ++noZero;
    EXPECT_FALSE(positive && negative) << fieldName(field) << " " << box.centre.transpose();
  } else if (largest > 0) {
    ++noTouch;
    double value = 0;
    int evaluations = 0;
    simplexMinimum(touching, start, Vec2(0.1, 0.1), 0, Vec2(1e-12, 1e-12), 600, value, evaluations);
    EXPECT_GT(std::min(value, least), 1e-6 * largest)
        << fieldName(field) << " " << box.centre.transpose() << " half " << box.half.transpose();
  }
}

// What a box's verdict claims holds at the points in it (expectVerdictHolds). For the paper's
// design, the Agile Eye and a general 3-RRR, boxes of 0.5° to 20° at 300 random centres each, over
// their motion bounds (boxVerdict).
TEST(TouchZeros, BoxVerdictsHoldAtThePointsOfTheirBoxes) {
  const Parametrisation& zyx = *findParametrisation("zyx");
  const auto paper = makeSpherical3Ups(paperManipulator());
  const auto eye = makeSpherical3Rrr(agileEyeDesign());
  const auto general = makeSpherical3Rrr(symmetricDesign(50, 70, 40, 55));
  std::mt19937 random(23);
  std::uniform_real_distribution<double> angle(-180, 180), size(0.25, 10);
  int noZero = 0, noTouch = 0;
  for (const Mechanism* m : {paper.get(), eye.get(), general.get()})
    for (const Field field : {Field::DetDOmega, Field::DetE, Field::Reach}) {
      if (!hasField(*m, field)) continue;
      for (int trial = 0; trial < 300; ++trial) {
        CoordinateBox box{PoseVector(3), PoseVector::Zero(3)};
        box.centre << angle(random), 0.5 * angle(random), angle(random);
        const int fixed = trial % 3;
        for (int k = 0; k < 3; ++k)
          if (k != fixed) box.half[k] = size(random);
        const int u = fixed == 0 ? 1 : 0, v = fixed == 2 ? 1 : 2;
        expectVerdictHolds(boxVerdict(field, *m, zyx, box), box, u, v, field, *m, zyx, random,
                           noZero, noTouch);
      }
    }
  EXPECT_GT(noZero, 500);
  EXPECT_GT(noTouch, 20);
}

// The series' verdicts (seriesVerdicts) hold as the motion bounds' do: for general 3-RRR designs
// (the symmetric one and two random ones, each in working modes +++ and -+-), det D_ω by the
// legs' square roots and the reach by the series of each Δ_i, in a plane of ZYX angles (θ2 held),
// boxes of 0.25° to 10° half-widths at 300 centres a plane, half of them beside the boundary of
// reach (the least |min_i Δ_i| of 40 random points).
TEST(TouchZeros, SeriesVerdictsHoldAtThePointsOfTheirBoxes) {
  const Parametrisation& zyx = *findParametrisation("zyx");
  std::mt19937 random(31);
  std::vector<Spherical3RrrDesign> designs{symmetricDesign(50, 70, 40, 55)};
  designs.push_back(test::randomSpherical3RrrDesign(random));
  designs.push_back(test::randomSpherical3RrrDesign(random));
  std::uniform_real_distribution<double> angle(-180, 180), size(0.25, 10);
  int noZero = 0, noTouch = 0, besideReach = 0;
  for (const Spherical3RrrDesign& d : designs)
    for (const std::array<int, 3>& signs : {std::array{1, 1, 1}, std::array{-1, 1, -1}}) {
      const auto m = makeSpherical3Rrr(d, signs);
      Plane plane;
      plane.fix(1, 0.3 * angle(random));
      plane.uRange = {-180, 180};
      plane.vRange = {-180, 180};
      plane.step = 2;
      const auto reach = [&](const Vec2& uv) {
        const std::array<double, kMaxDof> q = plane.coordinates(uv[0], uv[1]);
        return evaluateField(Field::Reach, *m, zyx, std::span<const double>(q.data(), 3));
      };
      std::vector<PlaneBox> boxes;
      for (int trial = 0; trial < 300; ++trial) {
        PlaneBox box{Vec2(angle(random), angle(random)), Vec2(size(random), size(random))};
        if (trial % 2 == 1) {
          for (int k = 0; k < 40; ++k)
            if (const Vec2 near(angle(random), angle(random));
                std::abs(reach(near)) < std::abs(reach(box.centre)))
              box.centre = near;
          besideReach += std::abs(reach(box.centre)) < 0.05;
        }
        boxes.push_back(box);
      }
      for (const Field field : {Field::DetDOmega, Field::Reach}) {
        const std::optional<std::vector<BoxVerdict>> verdicts =
            seriesVerdicts(plane, field, *m, zyx, boxes);
        ASSERT_TRUE(verdicts) << fieldName(field);
        for (std::size_t k = 0; k < boxes.size(); ++k) {
          CoordinateBox box{PoseVector(3), PoseVector::Zero(3)};
          box.centre << boxes[k].centre[0], plane.at[1], boxes[k].centre[1];
          box.half << boxes[k].half[0], 0, boxes[k].half[1];
          expectVerdictHolds((*verdicts)[k], box, 0, 2, field, *m, zyx, random, noZero, noTouch);
        }
      }
    }
  EXPECT_GT(besideReach, 600);
  EXPECT_GT(noZero, 1000);
  EXPECT_GT(noTouch, 200);
}

// The work limit counts every box whose bounds are computed, those split below the finest size
// beside the boundary of reach too: a general 3-RRR's plane (det D_ω by its legs' square roots)
// is complete at the limit of the boxes it took, and not one box below it.
TEST(TouchZeros, TheWorkLimitCountsEveryBox) {
  const Parametrisation& zyx = *findParametrisation("zyx");
  const auto m = makeSpherical3Rrr(symmetricDesign(50, 70, 40, 55), {-1, 1, -1});
  Plane plane;
  plane.fix(1, 20);
  plane.uRange = {-180, 180};
  plane.vRange = {-180, 180};
  plane.step = 1;
  const PlaneCertificate all = certifyPlane(plane, Field::DetDOmega, *m, zyx);
  ASSERT_TRUE(all.bounded && all.complete);
  EXPECT_TRUE(certifyPlane(plane, Field::DetDOmega, *m, zyx, 1e-4, all.boxes).complete);
  EXPECT_FALSE(certifyPlane(plane, Field::DetDOmega, *m, zyx, 1e-4, all.boxes - 1).complete);
}

}  // namespace
}  // namespace loci
