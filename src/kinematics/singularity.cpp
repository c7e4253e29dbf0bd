/// @file singularity.cpp
#include "kinematics/singularity.hpp"

#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace loci {

std::string_view toString(Singularity s) {
  switch (s) {
    case Singularity::None:
      return "none";
    case Singularity::TypeI:
      return "type I";
    case Singularity::TypeII:
      return "type II";
    case Singularity::TypeIII:
      return "type III";
  }
  return "none";
}

double normalizedMinLength(const Manipulator& m, const Vec3& lengths) {
  double smallest = 1.0;
  for (int i = 0; i < 3; ++i) {
    const double longest = m.base[i].norm() + m.platform[i].norm();
    smallest = std::min(smallest, longest > 0 ? lengths[i] / longest : 0.0);
  }
  return smallest;
}

double detDOmegaBound(const Manipulator& m) {
  double bound = 1.0;
  for (int i = 0; i < 3; ++i) bound *= 2.0 * m.base[i].norm() * m.platform[i].norm();
  return bound;
}

double normalizedDetDOmega(const Manipulator& m, double detDOmega) {
  const double bound = detDOmegaBound(m);
  return bound > 0 ? detDOmega / bound : 0.0;
}

DetDOmegaAndGradient detDOmegaAndGradient(const Manipulator& m, const Orientation& o) {
  std::array<Vec3, 3> row;
  for (int i = 0; i < 3; ++i) row[i] = 2.0 * m.base[i].cross(o.rotation * m.platform[i]);
  DetDOmegaAndGradient d{row[0].dot(row[1].cross(row[2])), Vec3::Zero()};
  for (int j = 0; j < 3; ++j) {
    std::array<Vec3, 3> dRow;
    for (int i = 0; i < 3; ++i) dRow[i] = 2.0 * m.base[i].cross(o.derivative[j] * m.platform[i]);
    d.gradient[j] = dRow[0].dot(row[1].cross(row[2])) + row[0].dot(dRow[1].cross(row[2])) +
                    row[0].dot(row[1].cross(dRow[2]));
  }
  return d;
}

namespace {

/// The largest of a, b, c.
Vec3 longestOf(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3& ab = a.squaredNorm() >= b.squaredNorm() ? a : b;
  return ab.squaredNorm() >= c.squaredNorm() ? ab : c;
}

}  // namespace

Vec3 singularLengthsNormal(const Manipulator& m, const Mat3& rotation) {
  const Vec3 lengths = actuatorLengths(m, rotation);
  const Mat3 j = jacobianC(lengths).inverse() * jacobianDOmega(m, rotation);  // L̇ = J ω
  const Vec3 normal =
      longestOf(j.col(1).cross(j.col(2)), j.col(2).cross(j.col(0)), j.col(0).cross(j.col(1)));
  const Vec3 null =
      longestOf(j.row(1).cross(j.row(2)), j.row(2).cross(j.row(0)), j.row(0).cross(j.row(1)));
  const double rank2 = 1e-12 * j.squaredNorm();
  if (!(normal.norm() > rank2) || !(null.norm() > rank2)) return Vec3::Zero();
  const double h = 1e-3;  // radians about the null direction
  const Eigen::AngleAxisd turn(h, null.normalized());
  const Vec3 bend = actuatorLengths(m, turn.toRotationMatrix() * rotation) +
                    actuatorLengths(m, turn.inverse().toRotationMatrix() * rotation) - 2 * lengths;
  return (normal.dot(bend) < 0 ? -1.0 : 1.0) * normal.normalized();
}

Singularity classifySingularity(const Manipulator& m, const Vec3& lengths, double detDOmega,
                                const SingularityTolerance& tolerance) {
  const bool typeI = normalizedMinLength(m, lengths) <= tolerance.length;
  const bool typeII = std::abs(normalizedDetDOmega(m, detDOmega)) <= tolerance.determinant;
  if (typeI && typeII) return Singularity::TypeIII;
  if (typeI) return Singularity::TypeI;
  if (typeII) return Singularity::TypeII;
  return Singularity::None;
}

}  // namespace loci
