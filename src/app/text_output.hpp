/// @file text_output.hpp
/// @brief How the subcommands write numbers, poses and rotations for people.
#pragma once

#include <Eigen/Geometry>
#include <cstdio>
#include <string>

#include "kinematics/clearance.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/rotation.hpp"

namespace loci {

inline std::string fixed(double x, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  return buffer;
}

inline std::string scientific(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6e", x);
  return buffer;
}

/// "(θ₁, θ₂, θ₃) = (30.000000, 130.000000, 230.000000) deg"
inline std::string coordinatesText(const Parametrisation& c, const Vec3& degrees) {
  return "(" + std::string(c.coordinates[0].label) + ", " + std::string(c.coordinates[1].label) +
         ", " + std::string(c.coordinates[2].label) + ") = (" + fixed(degrees[0], 6) + ", " +
         fixed(degrees[1], 6) + ", " + fixed(degrees[2], 6) + ") deg";
}

/// "(0.123456789, …)": the rotation's unit quaternion (w, x, y, z), w ≥ 0.
inline std::string quaternionText(const Mat3& rotation) {
  const Eigen::Quaterniond q = unitQuaternion(rotation);
  return "(" + fixed(q.w(), 9) + ", " + fixed(q.x(), 9) + ", " + fixed(q.y(), 9) + ", " +
         fixed(q.z(), 9) + ")";
}

/// "7.286757°", or "none (no orientation is singular)".
inline std::string clearanceText(const Clearance& c) {
  return c.found ? fixed(degrees(c.angle), 6) + "°" : "none (no orientation is singular)";
}

}  // namespace loci
