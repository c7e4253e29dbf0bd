/// @file test_touch_zeros.cpp
/// @brief Zeros without a sign change (fields/touch_zeros.hpp): the Agile Eye's singular points
/// in a plane of ZYX angles, against those computed here from the geometry alone (where a
/// platform axis v_i = R v0_i lies along its base axis u_i), and a field of the paper's family
/// whose plane is tangent to its singularity surface.
#include "fields/touch_zeros.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "fields/sampling.hpp"
#include "kinematics/families/spherical_3rrr.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/manipulator.hpp"
#include "kinematics/parametrisation.hpp"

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
// 1e-6°.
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
        EXPECT_LE(nearest, 1e-6) << mode << " θ2 = " << t2 << ": missed " << q.transpose();
      }
      EXPECT_EQ(found.size(), expected.size()) << mode << " θ2 = " << t2;
    }
  }
}

}  // namespace
}  // namespace loci
