/// @file dexterity.hpp
/// @brief Dexterity: the condition number of J = C⁻¹ D_ω, which maps ω to L̇.
#pragma once

#include "kinematics/types.hpp"

namespace loci {

/// κ(J) = σ_max / σ_min of J = C⁻¹ D_ω (2-norm), in [1, ∞]; +∞ at a singularity (an actuator
/// of zero length or a rank-deficient D_ω), and wherever σ_min ≤ 2⁻⁵² σ_max, J singular to
/// working precision (κ beyond 4.5e15, where the SVD's rounding decides σ_min). Dimensionless:
/// the rows of J are in mm per radian.
double conditionNumber(const Vec3& lengths, const Mat3& dOmega);

}  // namespace loci
