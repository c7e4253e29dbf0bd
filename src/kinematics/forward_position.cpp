/// @file forward_position.cpp
#include "kinematics/forward_position.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/rotation.hpp"
#include "kinematics/rotation_equations.hpp"
#include "kinematics/singularity.hpp"

namespace loci {
namespace {

double angleOf(const Mat3& r) {
  return std::acos(std::clamp(0.5 * (r.trace() - 1), -1.0, 1.0));
}

/// Newton's method on SO(3) on L(R) − L = 0, whose Jacobian is C⁻¹ D_ω (L̇ = C⁻¹ D_ω ω;
/// polishRotation). Returns max_i |L_i(R) − L_i|.
double polish(const Manipulator& m, const Vec3& lengths, Mat3& r) {
  return polishRotation(
      {[&](const Mat3& at) { return Vec3(actuatorLengths(m, at) - lengths); },
       [&](const Mat3& at) {
         return Mat3(jacobianC(actuatorLengths(m, at)).inverse() * jacobianDOmega(m, at));
       }},
      r);
}

}  // namespace

std::vector<AssemblyMode> forwardPosition(const Manipulator& m, const Vec3& lengths) {
  // Each constraint |R B_i − A_i| = L_i as A_iᵀ R B_i = c_i (eq. 2–5).
  std::array<RotationEquation, 3> equations;
  for (int i = 0; i < 3; ++i) {
    const Vec3& a = m.base[i];
    const Vec3& b = m.platform[i];
    equations[i] = {a, b, 0.5 * (a.squaredNorm() + b.squaredNorm() - lengths[i] * lengths[i])};
  }
  const std::optional<std::vector<Mat3>> candidates = rotationsSolving(equations);
  if (!candidates)
    throw std::runtime_error(
        "forward position: the system is degenerate (a continuum of orientations, or lengths "
        "the method cannot separate)");

  // A real mode reaches the lengths to 1e-9 mm (and to 1e-13 of the design's size for designs
  // above 10⁴ mm, whose lengths' rounding alone is more).
  double size = 0;
  for (int i = 0; i < 3; ++i) size = std::max(size, m.base[i].norm() + m.platform[i].norm());
  const double tolerance = std::max(1e-9, 1e-13 * size);
  std::vector<AssemblyMode> modes;
  for (Mat3 r : *candidates) {
    const double residual = polish(m, lengths, r);
    if (!(residual <= tolerance)) continue;  // not a real solution after all
    // Candidates that polish to one rotation are one mode.
    if (std::any_of(modes.begin(), modes.end(), [&](const AssemblyMode& mode) {
          return angleOf(mode.rotation.transpose() * r) < 1e-5;
        }))
      continue;
    // Two modes meet where D_ω is singular (type II, the singularity tolerance's 1e-6).
    const bool merged =
        std::abs(normalizedDetDOmega(m, jacobianDOmega(m, r).determinant())) <= 1e-6;
    modes.push_back({r, residual, merged});
  }
  // Nearest the identity first; ties (symmetric designs) by the quaternion.
  const auto key = [](const AssemblyMode& mode) {
    const Eigen::Quaterniond q = unitQuaternion(mode.rotation);
    return std::array{angleOf(mode.rotation), q.x(), q.y(), q.z()};
  };
  std::sort(modes.begin(), modes.end(),
            [&](const AssemblyMode& a, const AssemblyMode& b) { return key(a) < key(b); });
  return modes;
}

}  // namespace loci
