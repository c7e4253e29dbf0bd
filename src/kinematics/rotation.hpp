/// @file rotation.hpp
/// @brief Basic right-handed rotations about the coordinate axes and their derivatives.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "kinematics/types.hpp"

namespace loci {

enum class Axis { X, Y, Z };

/// Rotation by `angle` (radians) about `axis`, from its cosine and sine:
///   Rx = [1 0 0; 0 c −s; 0 s c], Ry = [c 0 s; 0 1 0; −s 0 c], Rz = [c −s 0; s c 0; 0 0 1].
inline Mat3 basicRotation(Axis axis, double c, double s) {
  Mat3 r;
  switch (axis) {
    case Axis::X:
      r << 1, 0, 0, 0, c, -s, 0, s, c;
      break;
    case Axis::Y:
      r << c, 0, s, 0, 1, 0, -s, 0, c;
      break;
    case Axis::Z:
      r << c, -s, 0, s, c, 0, 0, 0, 1;
      break;
  }
  return r;
}

/// d/dangle of basicRotation(axis, cos angle, sin angle): the same pattern with c → −s, s → c
/// and the fixed axis's 1 → 0.
inline Mat3 basicRotationDerivative(Axis axis, double c, double s) {
  Mat3 r;
  switch (axis) {
    case Axis::X:
      r << 0, 0, 0, 0, -s, -c, 0, c, -s;
      break;
    case Axis::Y:
      r << -s, 0, c, 0, 0, 0, -c, 0, -s;
      break;
    case Axis::Z:
      r << -s, -c, 0, c, -s, 0, 0, 0, 0;
      break;
  }
  return r;
}

inline Mat3 rotX(double angle) {
  return basicRotation(Axis::X, std::cos(angle), std::sin(angle));
}
inline Mat3 rotY(double angle) {
  return basicRotation(Axis::Y, std::cos(angle), std::sin(angle));
}
inline Mat3 rotZ(double angle) {
  return basicRotation(Axis::Z, std::cos(angle), std::sin(angle));
}

/// The vector ω of a skew-symmetric matrix [ω]×.
inline Vec3 vee(const Mat3& skew) {
  return Vec3(skew(2, 1), skew(0, 2), skew(1, 0));
}

/// exp([r]×): the rotation by |r| radians about r.
inline Mat3 rotationExp(const Vec3& r) {
  const double angle = r.norm();
  return angle > 0 ? Eigen::AngleAxisd(angle, r / angle).toRotationMatrix() : Mat3::Identity();
}

/// The left Jacobian of SO(3): exp([r + dr]×) = exp([J_l(r) dr]×) exp([r]×) to first order
/// (the clearances' gradients in the rotation vector).
inline Mat3 leftJacobian(const Vec3& r) {
  const double angle = r.norm();
  Mat3 skew;
  skew << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  if (angle < 1e-6) return Mat3::Identity() + 0.5 * skew + skew * skew / 6.0;
  const double a2 = angle * angle;
  return Mat3::Identity() + (1 - std::cos(angle)) / a2 * skew +
         (angle - std::sin(angle)) / (a2 * angle) * skew * skew;
}

/// R as a unit quaternion [w, x, y, z], w ≥ 0 (of q and −q, the one with w ≥ 0).
inline Eigen::Quaterniond unitQuaternion(const Mat3& rotation) {
  Eigen::Quaterniond q(rotation);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1;
  return q;
}

}  // namespace loci
