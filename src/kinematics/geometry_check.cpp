/// @file geometry_check.cpp
#include "kinematics/geometry_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kinematics/jacobians.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/singularity.hpp"

namespace loci {

bool isArchitecturallySingular(const Manipulator& m) {
  // det D_ω at a spread of orientations: all zero means an architectural singularity.
  double largest = 0;
  for (int k = 0; k < 64; ++k) {
    const Vec3 angles(radians(37.0 * k + 11), radians(53.0 * k + 7), radians(71.0 * k + 3));
    const Mat3 r = orientation(defaultParametrisation(), angles).rotation;
    largest =
        std::max(largest, std::abs(normalizedDetDOmega(m, jacobianDOmega(m, r).determinant())));
  }
  return largest <= 1e-12;
}

std::vector<std::string> geometryWarnings(const Manipulator& m) {
  std::vector<std::string> warnings;
  double size = 0;
  for (int i = 0; i < 3; ++i) size = std::max({size, m.base[i].norm(), m.platform[i].norm()});
  const double tolerance = 1e-9 * std::max(size, 1e-300);
  char text[300];
  bool zeroVector = false;
  for (int i = 0; i < 3; ++i)
    for (const auto& [point, name] : {std::pair{&m.base[i], 'A'}, {&m.platform[i], 'B'}})
      if (point->norm() <= tolerance) {
        std::snprintf(
            text, sizeof text,
            "%c%d is at the joint O: actuator %d cannot turn the platform, so det D_omega "
            "is zero at every pose (the design is singular everywhere)",
            name, i + 1, i + 1);
        warnings.emplace_back(text);
        zeroVector = true;
      }
  if (!zeroVector && isArchitecturallySingular(m)) {
    warnings.emplace_back(
        "det D_omega is zero at every orientation tried: the design is architecturally "
        "singular (the platform can always move with the actuators locked)");
  }
  for (int i = 0; i < 3; ++i) {
    const double a = m.base[i].norm(), b = m.platform[i].norm();
    if (a > tolerance && std::abs(a - b) <= tolerance) {
      std::snprintf(text, sizeof text,
                    "|A%d| = |B%d| = %.6g mm, so actuator %d can reach zero length (where "
                    "R B%d = A%d): a type I (and III) singularity inside the workspace",
                    i + 1, i + 1, a, i + 1, i + 1, i + 1);
      warnings.emplace_back(text);
    }
  }
  // Lengths are in mm (loci's manipulator files, like the paper's design, are written in mm):
  // a design whose points all lie within 10 mm of O is most likely one written in metres, its
  // lengths a thousand times too short to be read as mm.
  if (size > 0 && size < kLargestPointOfAMetresFile) {
    std::snprintf(text, sizeof text,
                  "every |A_i| and |B_i| is under %g mm (the largest %.6g mm): lengths are in "
                  "mm, and a design written in metres gives lengths a thousand times too short",
                  kLargestPointOfAMetresFile, size);
    warnings.emplace_back(text);
  }
  return warnings;
}

}  // namespace loci
