/// @file json_output.hpp
/// @brief How the subcommands write matrices, vectors, rotations and numbers in JSON.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "kinematics/clearance.hpp"
#include "kinematics/mechanism.hpp"
#include "kinematics/rotation.hpp"
#include "kinematics/types.hpp"

namespace loci {

/// Row-major nested arrays.
inline nlohmann::json matrixJson(const Mat3& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}

inline nlohmann::json vectorJson(const Vec3& v) {
  return {v[0], v[1], v[2]};
}

/// {name: value} of a pose's coordinates, in the mechanism's order (mm and degrees).
inline nlohmann::json coordinatesJson(const std::vector<Quantity>& names,
                                      const PoseVector& values) {
  nlohmann::json object = nlohmann::json::object();
  for (std::size_t j = 0; j < names.size(); ++j)
    object[names[j].name] = values[static_cast<Eigen::Index>(j)];
  return object;
}

/// Non-finite numbers have no JSON form: +∞ (a singular condition number) becomes null.
inline nlohmann::json numberJson(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nullptr;
}

/// The rotation as a unit quaternion [w, x, y, z], w ≥ 0.
inline nlohmann::json quaternionJson(const Mat3& rotation) {
  const Eigen::Quaterniond q = unitQuaternion(rotation);
  return {q.w(), q.x(), q.y(), q.z()};
}

/// `j` with every −0 made +0, recursively: JSON of loci's never has a negative zero.
inline void clearNegativeZeros(nlohmann::json& j) {
  if (j.is_number_float()) {
    j = j.get<double>() + 0.0;
  } else if (j.is_structured()) {
    for (nlohmann::json& element : j) clearNegativeZeros(element);
  }
}

/// The text of `j` (compact, as dump() writes it), without a negative zero: every command writes
/// its JSON through this.
inline std::string jsonText(nlohmann::json j) {
  clearNegativeZeros(j);
  return j.dump();
}

/// The clearance in degrees; null when no orientation is singular.
inline nlohmann::json clearanceJson(const Clearance& c) {
  return c.found ? nlohmann::json(degrees(c.angle)) : nullptr;
}

}  // namespace loci
