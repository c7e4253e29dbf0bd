/// @file types.hpp
/// @brief Fixed-size Eigen aliases used throughout loci, and degree/radian conversion.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <Eigen/LU>        // determinants
#include <numbers>

namespace loci {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// The most degrees of freedom a mechanism family has (the Gough–Stewart platform's six), and so
/// the most pose coordinates and actuators.
inline constexpr int kMaxDof = 6;

/// Degrees to radians; every interface of loci speaks degrees, the mathematics radians.
constexpr double radians(double degrees) {
  return degrees * (std::numbers::pi / 180.0);
}
constexpr double degrees(double radians) {
  return radians * (180.0 / std::numbers::pi);
}

inline Vec3 radians(const Vec3& degrees) {
  return degrees * (std::numbers::pi / 180.0);
}
inline Vec3 degrees(const Vec3& radians) {
  return radians * (180.0 / std::numbers::pi);
}

}  // namespace loci
