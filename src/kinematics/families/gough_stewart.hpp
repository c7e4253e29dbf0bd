/// @file gough_stewart.hpp
/// @brief The family `gough-stewart` (6-UPS): a platform held by six legs of variable length
/// from base points a_i (base frame) to platform points b_i (platform frame). Its pose is the
/// platform frame's origin (x, y, z in mm) and orientation (the parametrisation's three angles).
#pragma once

#include <array>
#include <memory>

#include "kinematics/mechanism.hpp"

namespace loci {

struct GoughStewartDesign {
  std::array<Vec3, 6> base;      ///< a_i in the base frame (mm)
  std::array<Vec3, 6> platform;  ///< b_i in the platform frame (mm)
  double characteristicLength;   ///< mm, for normalisedDetDOmega (default: the mean |b_i|)
};

std::unique_ptr<Mechanism> makeGoughStewart(const GoughStewartDesign& design);
MechanismFamily goughStewartFamily();

}  // namespace loci
