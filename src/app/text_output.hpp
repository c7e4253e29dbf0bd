/// @file text_output.hpp
/// @brief How the subcommands write numbers, poses and rotations for people.
///
/// No number is written as a negative zero: fixed() and scientific() drop the sign of a number
/// that prints as zero ("-0.000000" for −1e-9 or −0 is written "0.000000"), and numbers() does
/// the same for the shortest form.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <string>

#include "io/text_lines.hpp"
#include "kinematics/clearance.hpp"
#include "kinematics/mechanism.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/rotation.hpp"

namespace loci {

/// `text` (a printed number) without its minus sign when every digit of its mantissa is zero.
inline std::string withoutNegativeZero(std::string text) {
  if (text.size() < 2 || text.front() != '-' || text[1] != '0') return text;  // not "-inf"
  for (std::size_t k = 1; k < text.size() && text[k] != 'e' && text[k] != 'E'; ++k)
    if (text[k] != '0' && text[k] != '.') return text;
  return text.substr(1);
}

inline std::string fixed(double x, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  return withoutNegativeZero(buffer);
}

inline std::string scientific(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6e", x);
  return withoutNegativeZero(buffer);
}

/// The shortest text that reads back as x ("0.5", "1e-07"); −0 as "0".
inline std::string shortest(double x) {
  std::string s;
  appendNumber(s, x);
  return s;
}

/// "(θ₁, θ₂, θ₃) = (30.000000, 130.000000, 230.000000) deg": the coordinates as given.
inline std::string coordinatesText(const Parametrisation& c, const Vec3& degrees) {
  return "(" + std::string(c.coordinates[0].label) + ", " + std::string(c.coordinates[1].label) +
         ", " + std::string(c.coordinates[2].label) + ") = (" + fixed(degrees[0], 6) + ", " +
         fixed(degrees[1], 6) + ", " + fixed(degrees[2], 6) + ") deg";
}

/// As coordinatesText, for coordinates loci found for a rotation: in the parametrisation's
/// documented range as printed (Parametrisation::inRangeDeg), 359.9999996° as 0.000000.
inline std::string rotationCoordinatesText(const Parametrisation& c, const Vec3& degrees) {
  return coordinatesText(c, c.inRangeDeg(degrees, 6));
}

/// "x = 10.000000 mm, y = …, θ_{1} = 5.000000°": a pose's coordinates with their labels and
/// units, in the mechanism's order.
inline std::string poseCoordinatesText(const std::vector<Quantity>& names,
                                       const PoseVector& values) {
  std::string text;
  for (std::size_t j = 0; j < names.size(); ++j)
    text += (j == 0 ? "" : ", ") + names[j].label + " = " +
            fixed(values[static_cast<Eigen::Index>(j)], 6) +
            (names[j].unit == Unit::Degree ? "°" : " mm");
  return text;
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

/// κ with four decimals, or "inf" (singular to working precision).
inline std::string conditionText(double kappa) {
  return std::isfinite(kappa) ? fixed(kappa, 4) : "inf";
}

}  // namespace loci
