/// @file dexterity.cpp
#include "kinematics/dexterity.hpp"

#include <Eigen/SVD>
#include <limits>

namespace loci {

double conditionNumber(const Vec3& lengths, const Mat3& dOmega) {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  if ((lengths.array() <= 0).any()) return infinity;
  const Mat3 j = (0.5 * lengths.cwiseInverse()).asDiagonal() * dOmega;  // C⁻¹ D_ω
  const Vec3 sigma = Eigen::JacobiSVD<Mat3>(j).singularValues();        // descending
  return sigma[2] > 0 ? sigma[0] / sigma[2] : infinity;
}

}  // namespace loci
