/// @file manipulator.hpp
/// @brief The geometry of a 3-DOF spherical parallel manipulator (paper section 2, Fig. 1).
#pragma once

#include <array>

#include "kinematics/types.hpp"

namespace loci {

/// Base and platform joined by a spherical joint at their common apex O; three prismatic
/// actuators run from base point A_i to platform point B_i.
///
/// All coordinates are in mm: A_i in the base frame A, B_i in the platform frame B, both frames
/// with origin at O. The model is a value: algorithms take it by const reference and never
/// change it.
struct Manipulator {
  std::array<Vec3, 3> base;      ///< A_1, A_2, A_3 in frame A (mm)
  std::array<Vec3, 3> platform;  ///< B_1, B_2, B_3 in frame B (mm)
};

/// The paper's geometry (section 5), loci's default.
inline Manipulator paperManipulator() {
  return Manipulator{
      .base = {Vec3(-30, -240, -360), Vec3(60, 210, -330), Vec3(-210, 30, 240)},
      .platform = {Vec3(180, 30, 300), Vec3(-240, -30, 240), Vec3(30, -210, 360)},
  };
}

}  // namespace loci
