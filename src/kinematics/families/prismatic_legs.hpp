/// @file prismatic_legs.hpp
/// @brief Legs of variable length between base points a_i and platform points b_i: the
/// inverse kinematics and Jacobians every prismatic family shares (mechanism.hpp's convention).
#pragma once

#include <cmath>
#include <span>

#include "kinematics/mechanism.hpp"

namespace loci {

/// The leg vectors s_i = p + R b_i − a_i (mm), in the base frame.
inline Vec3 legVector(const Pose& pose, const Vec3& base, const Vec3& platform) {
  return pose.position + pose.rotation * platform - base;
}

/// L_i = |s_i|, C = diag(2 L_i), and D_ω with rows 2 [s_iᵀ, (c_i × s_i)ᵀ], c_i = R b_i: from
/// d(L_i²)/dt = 2 s_i · (ṗ + ω × c_i) = 2 [s_iᵀ, (c_i × s_i)ᵀ] t. Six columns for a spatial
/// family; for a planar one (`planar`), the three (ẋ, ẏ, ω_z): 2 [s_x, s_y, c_x s_y − c_y s_x].
inline PoseKinematics prismaticKinematics(const Pose& pose, std::span<const Vec3> base,
                                          std::span<const Vec3> platform, bool planar) {
  const int n = static_cast<int>(base.size());
  PoseKinematics k;
  k.actuators.resize(n);
  k.c = SquareMatrix::Zero(n, n);
  k.dOmega.resize(n, n);
  for (int i = 0; i < n; ++i) {
    const Vec3 c = pose.rotation * platform[i];
    const Vec3 s = pose.position + c - base[i];
    k.actuators[i] = s.norm();
    k.c(i, i) = 2 * k.actuators[i];
    if (planar) {
      k.dOmega.row(i) << 2 * s[0], 2 * s[1], 2 * (c[0] * s[1] - c[1] * s[0]);
    } else {
      const Vec3 moment = c.cross(s);
      k.dOmega.row(i) << 2 * s[0], 2 * s[1], 2 * s[2], 2 * moment[0], 2 * moment[1], 2 * moment[2];
    }
  }
  k.detC = k.c.diagonal().prod();
  k.detDOmega = k.dOmega.determinant();
  return k;
}

/// det D_ω over Hadamard's bound of D_ω with its position columns scaled by `length` (the
/// design's characteristic length, mm): every entry then in mm², so the ratio is
/// dimensionless, in [−1, 1], and the same in any unit of length; 0 exactly where det D_ω is.
/// `positions` is the number of position columns (2 planar, 3 spatial).
inline double hadamardRatio(const SquareMatrix& dOmega, int positions, double length) {
  SquareMatrix scaled = dOmega;
  scaled.leftCols(positions) *= length;
  double bound = 1;
  for (int i = 0; i < scaled.rows(); ++i) bound *= scaled.row(i).norm();
  return bound > 0 ? scaled.determinant() / bound : 0.0;
}

}  // namespace loci
