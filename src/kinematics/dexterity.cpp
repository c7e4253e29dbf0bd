/// @file dexterity.cpp
#include "kinematics/dexterity.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <limits>

namespace loci {

double conditionNumber(const Vec3& lengths, const Mat3& dOmega) {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  if ((lengths.array() <= 0).any()) return infinity;
  const Mat3 j = (0.5 * lengths.cwiseInverse()).asDiagonal() * dOmega;  // C⁻¹ D_ω
  const Vec3 sigma = Eigen::JacobiSVD<Mat3>(j).singularValues();        // descending
  // σ_min at or below 2⁻⁵² σ_max is below the rounding of the SVD itself (its singular values
  // are accurate to about ε σ_max): J is singular to working precision, κ infinite.
  return sigma[2] > std::ldexp(sigma[0], -52) ? sigma[0] / sigma[2] : infinity;
}

}  // namespace loci
