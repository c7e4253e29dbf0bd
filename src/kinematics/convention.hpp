/// @file convention.hpp
/// @brief Orientation conventions: how three angles θ = (θ1, θ2, θ3) give the rotation R.
#pragma once

#include <array>
#include <span>
#include <string_view>

#include "kinematics/rotation.hpp"
#include "kinematics/types.hpp"

namespace loci {

/// One factor of a product of basic rotations: Rot(axis, weights · θ).
/// Euler sequences use unit weights; weights such as (−1, 0, 1) express the torsion factor of
/// tilt-and-torsion angles, Rz(σ − φ).
struct RotationFactor {
  Axis axis;
  std::array<double, 3> weights;
};

/// An orientation convention: R = Rot(factor 0) · Rot(factor 1) · Rot(factor 2).
/// Adding a convention is one entry in conventions() (convention.cpp).
struct Convention {
  std::string_view name;
  std::string_view formula;  ///< for help texts and figure titles
  std::array<RotationFactor, 3> factors;
};

/// Every convention loci knows, in the order help texts list them.
std::span<const Convention> conventions();

/// The convention called `name`, or nullptr.
const Convention* findConvention(std::string_view name);

/// The default convention, `xyz` (paper eq. 4).
const Convention& defaultConvention();

/// R and its partial derivatives ∂R/∂θ_j at one orientation.
struct Orientation {
  Mat3 rotation;                   ///< R: frame B relative to frame A
  std::array<Mat3, 3> derivative;  ///< ∂R/∂θ_j, j = 1, 2, 3 (per radian)
};

/// R(θ) and ∂R/∂θ_j for angles θ in radians.
Orientation orientation(const Convention& convention, const Vec3& anglesRad);

/// E(θ) with ω = E θ̇, ω the platform's angular velocity in frame A: column j is
/// vee(∂R/∂θ_j · Rᵀ), since [ω]× = Ṙ Rᵀ. det E = cos θ2 for `xyz` and `zyx`.
inline Mat3 angularVelocityMap(const Orientation& o) {
  Mat3 e;
  for (int j = 0; j < 3; ++j) e.col(j) = vee(o.derivative[j] * o.rotation.transpose());
  return e;
}

}  // namespace loci
