/// @file pose.hpp
/// @brief Everything loci knows about one pose, computed in one call.
#pragma once

#include "kinematics/manipulator.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/singularity.hpp"
#include "kinematics/types.hpp"

namespace loci {

/// The kinematics of one pose. Lengths in mm, D and D_ω in mm² per radian.
struct PoseAnalysis {
  Vec3 anglesDeg;               ///< θ in degrees, as given
  Orientation orientation;      ///< R and ∂R/∂θ_j
  Vec3 lengths;                 ///< L_i (eq. 1–5)
  Mat3 c;                       ///< C = diag(2 L_i) (eq. 9)
  Mat3 d;                       ///< D, d_ij = −2 A_iᵀ ∂R/∂θ_j B_i (eq. 9)
  Mat3 dOmega;                  ///< D_ω, row i = 2 (A_i × R B_i)ᵀ
  Mat3 e;                       ///< E with ω = E θ̇
  double detC;                  ///< 8 L1 L2 L3 (mm³)
  double detD;                  ///< det D = det E · det D_ω (mm⁶ per rad³)
  double detDOmega;             ///< det D_ω (mm⁶ per rad³); det D = det E · det D_ω
  double detE;                  ///< cos θ2 for xyz and zyx
  double conditionNumber;       ///< κ(C⁻¹ D_ω), +∞ when singular (to working precision)
  Singularity singularity;      ///< of the manipulator, from det C and det D_ω
  bool representationSingular;  ///< the angles are singular (|det E| ≤ tolerance)
};

PoseAnalysis analysePose(const Manipulator& m, const Parametrisation& convention,
                         const Vec3& anglesDeg, const SingularityTolerance& tolerance = {});

}  // namespace loci
