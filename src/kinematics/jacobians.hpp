/// @file jacobians.hpp
/// @brief The Jacobians of C L̇ = D θ̇ (eq. 8–9) and the intrinsic D_ω of C L̇ = D_ω ω.
///
/// Differentiating L_i² = |A_i|² + |B_i|² − 2 A_iᵀ R B_i (eq. 3) in time gives
/// 2 L_i L̇_i = Σ_j −2 A_iᵀ (∂R/∂θ_j) B_i θ̇_j, so C L̇ = D θ̇ and L̇ = C⁻¹ D θ̇. (The paper
/// writes C L̇ + D θ̇ = 0 with the same D: a sign slip; loci keeps the paper's D.)
#pragma once

#include "kinematics/manipulator.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/types.hpp"

namespace loci {

/// C = diag(2 L_1, 2 L_2, 2 L_3) (eq. 9), in mm.
inline Mat3 jacobianC(const Vec3& lengths) {
  return (2.0 * lengths).asDiagonal();
}

/// det C = 8 L_1 L_2 L_3 (section 5), in mm³.
inline double determinantC(const Vec3& lengths) {
  return 8.0 * lengths.prod();
}

/// D with d_ij = −2 A_iᵀ (∂R/∂θ_j) B_i (eq. 9; the paper's Q1…Q21 are the entries of ∂R/∂θ_j),
/// in mm² per radian.
inline Mat3 jacobianD(const Manipulator& m, const Orientation& o) {
  Mat3 d;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d(i, j) = -2.0 * m.base[i].dot(o.derivative[j] * m.platform[i]);
  return d;
}

/// D_ω, row i = 2 (A_i × R B_i)ᵀ, so that C L̇ = D_ω ω with ω in frame A (mm² per radian).
/// D = D_ω E(θ), hence det D = det E · det D_ω = cos θ2 · det D_ω for `xyz` and `zyx`;
/// det D_ω does not depend on the convention.
inline Mat3 jacobianDOmega(const Manipulator& m, const Mat3& rotation) {
  Mat3 d;
  for (int i = 0; i < 3; ++i) d.row(i) = 2.0 * m.base[i].cross(rotation * m.platform[i]);
  return d;
}

}  // namespace loci
