/// @file inverse_position.hpp
/// @brief Inverse position: the actuator lengths L_i for a platform orientation R (eq. 1–5).
#pragma once

#include "kinematics/manipulator.hpp"
#include "kinematics/types.hpp"

namespace loci {

/// The actuator vector of leg i in frame A, L⃗_i = R B_i − A_i (eq. 1; eq. 6 gives R B_i).
inline Vec3 actuatorVector(const Manipulator& m, const Mat3& rotation, int leg) {
  return rotation * m.platform[leg] - m.base[leg];
}

/// L_i = |R B_i − A_i| in mm, i.e. L_i² = |A_i|² + |B_i|² − 2 A_iᵀ R B_i (eq. 2–5).
inline Vec3 actuatorLengths(const Manipulator& m, const Mat3& rotation) {
  return Vec3(actuatorVector(m, rotation, 0).norm(), actuatorVector(m, rotation, 1).norm(),
              actuatorVector(m, rotation, 2).norm());
}

}  // namespace loci
