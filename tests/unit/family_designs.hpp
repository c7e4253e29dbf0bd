/// @file family_designs.hpp
/// @brief The designs of the other families that the tests share: Merlet's planar 3-RPR (the
/// ALIAS manual's example), a general Gough–Stewart platform (neither base nor platform planar,
/// no symmetry; tests/data/manipulators/hexapod-general.toml) and Fichter's semi-regular one,
/// as manipulator files' values (DesignInput) and as designs; random spherical 3-RRR designs and
/// rotations from a seeded generator.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <random>
#include <vector>

#include "kinematics/families/gough_stewart.hpp"
#include "kinematics/families/planar_3rpr.hpp"
#include "kinematics/families/spherical_3rrr.hpp"
#include "kinematics/mechanism.hpp"

namespace loci::test {

/// Base (0, 0), (10, 0), (3, 10); platform (0, 0), (4, 0), (2, 2) (mm).
inline DesignInput merletInput() {
  DesignInput in;
  in.points["base"] = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(3, 10, 0)};
  in.points["platform"] = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(2, 2, 0)};
  return in;
}

/// Merlet's design with a characteristic length of 2 mm.
inline std::unique_ptr<Mechanism> merlet() {
  return makePlanar3Rpr({{Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(3, 10, 0)},
                         {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(2, 2, 0)},
                         2.0});
}

inline DesignInput generalHexapodInput() {
  DesignInput in;
  in.points["base"] = {Vec3(300, 40, 10),   Vec3(120, 280, -15), Vec3(-170, 240, 20),
                       Vec3(-290, -60, -5), Vec3(-90, -300, 12), Vec3(190, -220, -18)};
  in.points["platform"] = {Vec3(140, 60, 8),    Vec3(20, 150, -12),  Vec3(-110, 100, 5),
                           Vec3(-150, -30, -9), Vec3(-30, -160, 14), Vec3(120, -90, -6)};
  return in;
}

/// The general hexapod with a characteristic length of 120 mm.
inline std::unique_ptr<Mechanism> generalHexapod() {
  DesignInput in = generalHexapodInput();
  in.numbers["characteristic_length"] = 120;
  return findMechanismFamily("gough-stewart")->make(in);
}

/// Points on a circle of `radius` at `anglesDeg` (degrees), at height `z`.
inline std::vector<Vec3> onCircle(double radius, const std::vector<double>& anglesDeg,
                                  double z = 0) {
  std::vector<Vec3> points;
  for (double a : anglesDeg)
    points.emplace_back(radius * std::cos(radians(a)), radius * std::sin(radians(a)), z);
  return points;
}

/// The semi-regular hexapod (Fichter 1986): base joints in pairs about 0°, 120°, 240° (±52°
/// from the pair's middle at 60° + 120° k), platform joints in pairs about 60°, 180°, 300°.
inline DesignInput semiRegularInput() {
  DesignInput in;
  std::vector<double> base, platform;
  for (int k = 0; k < 3; ++k) {
    base.insert(base.end(), {120.0 * k + 8, 120.0 * k + 120 - 8});
    platform.insert(platform.end(), {120.0 * k + 60 - 12, 120.0 * k + 60 + 12});
  }
  in.points["base"] = onCircle(300, base);
  in.points["platform"] = onCircle(180, platform);
  return in;
}

inline PoseVector vectorOf(std::initializer_list<double> values) {
  PoseVector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index k = 0;
  for (double x : values) v[k++] = x;
  return v;
}

/// A rotation uniform over SO(3) (a normalised Gaussian quaternion).
inline Mat3 randomRotationFrom(std::mt19937& random) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(random), normal(random), normal(random), normal(random));
  return q.normalized().toRotationMatrix();
}

/// A direction uniform over the sphere.
inline Vec3 randomUnitFrom(std::mt19937& random) {
  std::normal_distribution<double> normal;
  return Vec3(normal(random), normal(random), normal(random)).normalized();
}

/// A spherical 3-RRR with no symmetry: random axes, α2 in [30°, 150°].
inline Spherical3RrrDesign randomSpherical3RrrDesign(std::mt19937& random) {
  std::uniform_real_distribution<double> arc(30, 150);
  Spherical3RrrDesign d;
  for (int i = 0; i < 3; ++i) {
    d.u[i] = randomUnitFrom(random);
    d.w0[i] = randomUnitFrom(random);
    d.v0[i] = randomUnitFrom(random);
  }
  d.alpha2Deg = arc(random);
  return d;
}

}  // namespace loci::test
