/// @file singularity.hpp
/// @brief Singularity classification (Gosselin & Angeles; paper section 3), scale-free.
#pragma once

#include <string_view>

#include "kinematics/manipulator.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/types.hpp"

namespace loci {

/// Type I: det C = 0 (an actuator at zero length; in practice at a stroke limit).
/// Type II: det D_ω = 0 (the platform gains freedom; stiffness is lost in some direction).
/// Type III: both.
enum class Singularity { None, TypeI, TypeII, TypeIII };

std::string_view toString(Singularity s);

/// Dimensionless tolerances, the same for every geometry and unit of length.
///
/// Type I when min_i L_i / (|A_i| + |B_i|) ≤ length, the actuator's length relative to the
/// longest it can be. Type II when |det D_ω| / Π_i 2 |A_i| |B_i| ≤ determinant: by Hadamard's
/// inequality the ratio lies in [−1, 1] (row i of D_ω is 2 A_i × R B_i). The paper's geometry
/// reaches about 0.2 in it; a pose 1e-6 rad off the locus is at about 1e-7.
/// The Euler-angle representation is singular when |det E| ≤ determinant (det E = cos θ2).
struct SingularityTolerance {
  double length = 1e-6;
  double determinant = 1e-6;
};

/// min_i L_i / (|A_i| + |B_i|): 0 at a type I singularity, at most 1.
double normalizedMinLength(const Manipulator& m, const Vec3& lengths);

/// Π_i 2 |A_i| |B_i| (mm⁶): by Hadamard's inequality |det D_ω| never exceeds it (row i of D_ω
/// is 2 A_i × R B_i, of length at most 2 |A_i| |B_i|).
double detDOmegaBound(const Manipulator& m);

/// det D_ω / Π_i 2 |A_i| |B_i|: 0 at a type II singularity, within [−1, 1] (0 when a point is at
/// the joint, where det D_ω ≡ 0).
double normalizedDetDOmega(const Manipulator& m, double detDOmega);

/// det D_ω and its gradient in the coordinates q of a parametrisation.
struct DetDOmegaAndGradient {
  double value;   ///< det D_ω (mm⁶)
  Vec3 gradient;  ///< ∂ det D_ω / ∂q_j (mm⁶ per radian)
};

/// det D_ω = r_0 · (r_1 × r_2) for the rows r_i = 2 A_i × R B_i of D_ω, and, since
/// ∂r_i/∂q_j = 2 A_i × (∂R/∂q_j) B_i,
///   ∂ det D_ω / ∂q_j = ∂r_0 · (r_1 × r_2) + r_0 · (∂r_1 × r_2) + r_0 · (r_1 × ∂r_2),
/// exact where D_ω is singular too (no inverse of D_ω is formed).
DetDOmegaAndGradient detDOmegaAndGradient(const Manipulator& m, const Orientation& o);

/// At an orientation R on det D_ω = 0, the unit normal, in joint space (L1, L2, L3), of the
/// surface of singular lengths at L(R): J = C⁻¹ D_ω (L̇ = J ω, eq. 8–9 with ω for θ̇) has rank 2
/// there, and the rows of adj(J), the cross products of J's columns, span its left null space,
/// the normal. It points to the side where the lengths of nearby orientations lie, the side on
/// which the two assembly modes that meet at R exist: the sign of n · ∂²L/∂s² along
/// R(s) = exp(s [k]×) R, k J's null direction (a fold; a central second difference). Intrinsic:
/// no parametrisation, so no blind spot where one is singular. Zero where J's rank is below 2
/// (to 1e-12 of |J|²).
Vec3 singularLengthsNormal(const Manipulator& m, const Mat3& rotation);

Singularity classifySingularity(const Manipulator& m, const Vec3& lengths, double detDOmega,
                                const SingularityTolerance& tolerance = {});

}  // namespace loci
