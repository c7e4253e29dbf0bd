/// @file prismatic_legs.hpp
/// @brief Legs of variable length between base points a_i and platform points b_i: the
/// inverse kinematics and Jacobians every prismatic family shares (mechanism.hpp's convention).
#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <string>

#include "kinematics/mechanism.hpp"
#include "kinematics/rotation.hpp"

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

/// dD_ω/dt as the platform moves with the twist (ṗ, ω): row i is 2 [ṡ_iᵀ, (ċ_i × s_i +
/// c_i × ṡ_i)ᵀ] with ċ_i = ω × c_i and ṡ_i = ṗ + ċ_i (prismaticKinematics' rows differentiated);
/// for a planar family the twist is (ẋ, ẏ, ω_z) and the rows' three entries as there.
inline SquareMatrix prismaticDOmegaRate(const Pose& pose, std::span<const Vec3> base,
                                        std::span<const Vec3> platform, bool planar,
                                        const PoseVector& twist) {
  const int n = static_cast<int>(base.size());
  const Vec3 velocity = planar ? Vec3(twist[0], twist[1], 0) : Vec3(twist.head<3>());
  const Vec3 omega = planar ? Vec3(0, 0, twist[2]) : Vec3(twist.tail<3>());
  SquareMatrix rate(n, n);
  for (int i = 0; i < n; ++i) {
    const Vec3 c = pose.rotation * platform[i];
    const Vec3 s = pose.position + c - base[i];
    const Vec3 cRate = omega.cross(c);
    const Vec3 sRate = velocity + cRate;
    const Vec3 momentRate = cRate.cross(s) + c.cross(sRate);
    if (planar)
      rate.row(i) << 2 * sRate[0], 2 * sRate[1], 2 * momentRate[2];
    else
      rate.row(i) << 2 * sRate[0], 2 * sRate[1], 2 * sRate[2], 2 * momentRate[0], 2 * momentRate[1],
          2 * momentRate[2];
  }
  return rate;
}

/// Mechanism::dOmegaRowBounds for prismatic legs. With c = R b (|c| = β = |b|), e = p − a
/// (s = c + e, and the moment m = c × s = c × e), row i of D_ω P is
/// 2 (sᵀ P_t + mᵀ P_b) = 2 (cᵀ G(e) + eᵀ P_t) with G(e) = P_t + [e]× P_b, P_t and P_b P's rows
/// of the position's and of the moment's components (a planar family's as 3 × n blocks: its
/// s_x, s_y rows and z zero, its m_z row as z). Over the motion (|e − e_mid| ≤ h, half the
/// segment; |ṗ| ≤ v, p̈ = 0; |ω| ≤ ρ, |ω̇| ≤ α, so |ċ| ≤ ρβ and |c̈| ≤ (α + ρ²) β), with
/// ‖G(e)‖ ≤ g = ‖G(e_mid)‖ + h ‖P_b‖ (spectral norms):
/// |row| ≤ 2 (β g + |e| ‖P_t‖), |row'| = 2 |ċᵀ G + vᵀ (P_t + [c]×ᵀ P_b)| ≤ 2 (ρβ g + v (‖P_t‖ +
/// β ‖P_b‖)), |row''| = 2 |c̈ᵀ G + 2 (ċ × v)ᵀ P_b| ≤ 2 ((α + ρ²) β g + 2ρβv ‖P_b‖). Keeping G
/// whole keeps what cancels between the parts (P = D_ω⁻¹ near a pose: the clearances).
inline RowBounds prismaticRowBounds(std::span<const Vec3> base, std::span<const Vec3> platform,
                                    int positions, const MotionBound& motion,
                                    const SquareMatrix& p) {
  const Eigen::Index n = static_cast<Eigen::Index>(base.size());
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDof> top = Eigen::MatrixXd::Zero(3, n),
                                                          bottom = Eigen::MatrixXd::Zero(3, n);
  if (positions == 2) {
    top.topRows(2) = p.topRows(2);
    bottom.row(2) = p.row(2);
  } else {
    top = p.topRows(3);
    bottom = p.bottomRows(3);
  }
  const auto norm = [](const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDof>& m) {
    return std::sqrt(std::max(
        0.0, (m * m.transpose()).eval().selfadjointView<Eigen::Lower>().eigenvalues().maxCoeff()));
  };
  const double topNorm = norm(top), bottomNorm = norm(bottom);
  const double rho = motion.turnRate, v = motion.speed;
  const double bend = motion.turnAcceleration + rho * rho;
  const double half = 0.5 * (motion.to - motion.from).norm();
  const Vec3 middle = 0.5 * (motion.from + motion.to);
  RowBounds r{PoseVector(n), PoseVector(n), PoseVector(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const double beta = platform[i].norm();
    const Vec3 e = middle - base[i];
    Mat3 cross;
    cross << 0, -e.z(), e.y(), e.z(), 0, -e.x(), -e.y(), e.x(), 0;
    const double g = norm(top + cross * bottom) + half * bottomNorm;
    r.size[i] = 2 * (beta * g + (e.norm() + half) * topNorm);
    r.rate[i] = 2 * (rho * beta * g + v * (topNorm + beta * bottomNorm));
    r.acceleration[i] = 2 * (bend * beta * g + 2 * rho * beta * v * bottomNorm);
  }
  return r;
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

/// Mechanism::evaluateRow for N prismatic legs, on fixed-size matrices: `poseOf(q)` is the
/// family's own (non-virtual) map from coordinates to a pose. A family's first `positions`
/// coordinates are the position's (x, y, z or x, y): along a row of one of them the orientation,
/// E and R b_i stay as they are, and only p moves. Along a row of an angle, `turning` (when the
/// parametrisation has one, rowRotation) gives R = before · Rot(u) · after, so that R b_i is
/// linear in (1, cos u, sin u) and no pose is formed (but for det E, when asked). Only what `out`
/// asks for is computed. The normalised determinant as hadamardRatio has it: det of D_ω with its
/// position columns scaled by `length` is length^positions det D_ω.
template <std::size_t N, typename PoseOf>
void prismaticRow(const std::array<Vec3, N>& base, const std::array<Vec3, N>& platform,
                  int positions, double length, const PoseVector& first, int axis,
                  std::span<const double> values, const PoseBatchOutputs& out, PoseOf poseOf,
                  const std::optional<RowRotation>& turning = std::nullopt) {
  constexpr int n = static_cast<int>(N);
  const bool planar = positions == 2;
  const bool turns = axis >= positions;
  bool anyLength = out.detC != nullptr;
  for (int i = 0; i < n; ++i) anyLength = anyLength || out.actuators[i] != nullptr;
  PoseVector q = first;
  PoseAndRates pose = poseOf(q);
  double detE = out.detE ? pose.e.determinant() : 1.0;
  std::array<Vec3, N> turned;  // c_i = R b_i
  for (int i = 0; i < n; ++i) turned[i] = pose.pose.rotation * platform[i];
  // Along a turning row: c_i = k0_i + cos u k1_i + sin u k2_i.
  std::array<std::array<Vec3, 3>, N> form;
  if (turns && turning) {
    const Mat3 p0 = basicRotation(turning->turning, 0, 0);
    const Mat3 p1 = basicRotation(turning->turning, 1, 0) - p0;
    const Mat3 p2 = basicRotation(turning->turning, 0, 1) - p0;
    for (int i = 0; i < n; ++i) {
      const Vec3 b = turning->after * platform[i];
      form[i] = {turning->before * (p0 * b), turning->before * (p1 * b),
                 turning->before * (p2 * b)};
    }
  }
  const double scale = std::pow(length, positions);
  Eigen::Matrix<double, n, n> d;
  for (std::size_t k = 0; k < values.size(); ++k) {
    q[axis] = values[k];
    if (turns && turning) {
      const double u = radians(values[k]), cu = std::cos(u), su = std::sin(u);
      for (int i = 0; i < n; ++i) turned[i] = form[i][0] + cu * form[i][1] + su * form[i][2];
      if (out.detE) detE = poseOf(q).e.determinant();
    } else if (turns) {
      pose = poseOf(q);
      if (out.detE) detE = pose.e.determinant();
      for (int i = 0; i < n; ++i) turned[i] = pose.pose.rotation * platform[i];
    } else {
      pose.pose.position[axis] = values[k];
    }
    double detC = 1, bound = 1;
    for (int i = 0; i < n; ++i) {
      const Vec3& c = turned[i];
      const Vec3 s = pose.pose.position + c - base[i];
      if (anyLength) {
        const double l = s.norm();
        detC *= 2 * l;
        if (out.actuators[i]) out.actuators[i][k] = l;
      }
      if (planar) {
        d.row(i).template head<2>() = 2 * s.template head<2>().transpose();
        d(i, 2) = 2 * (c[0] * s[1] - c[1] * s[0]);
        if (out.normalisedDetDOmega)
          bound *= std::sqrt(length * length * d.row(i).template head<2>().squaredNorm() +
                             d(i, 2) * d(i, 2));
      } else {
        d.row(i).template head<3>() = 2 * s.transpose();
        d.row(i).template tail<3>() = 2 * c.cross(s).transpose();
        if (out.normalisedDetDOmega)
          bound *= std::sqrt(length * length * d.row(i).template head<3>().squaredNorm() +
                             d.row(i).template tail<3>().squaredNorm());
      }
    }
    const double det = d.determinant();
    if (out.detDOmega) out.detDOmega[k] = det;
    if (out.normalisedDetDOmega) out.normalisedDetDOmega[k] = bound > 0 ? scale * det / bound : 0.0;
    if (out.detC) out.detC[k] = detC;
    if (out.detE) out.detE[k] = detE;
  }
}

/// The rows `base` and `platform` of a file's values into `base`, `platform` (N points each,
/// `dimension` coordinates: 3, or 2 for a planar family, whose z is 0); DesignError naming the
/// key that is missing or of another size.
template <std::size_t N>
void legPointsOf(const DesignInput& input, std::array<Vec3, N>& base, std::array<Vec3, N>& platform,
                 int dimension) {
  for (const auto& [key, points] : {std::pair{"base", &base}, {"platform", &platform}}) {
    const auto it = input.points.find(key);
    if (it == input.points.end()) throw DesignError(key, std::string("needs `") + key + "`");
    if (it->second.size() != N)
      throw DesignError(key, std::string("`") + key + "` has " + std::to_string(N) + " points of " +
                                 std::to_string(dimension) + " coordinates (mm)");
    for (std::size_t i = 0; i < N; ++i) {
      (*points)[i] = it->second[i];
      if (dimension == 2) (*points)[i][2] = 0;
    }
  }
}

/// The file's `characteristic_length`, or the mean |b_i|; DesignError unless > 0 mm.
inline double characteristicLengthOf(const DesignInput& input, std::span<const Vec3> platform) {
  double mean = 0;
  for (const Vec3& b : platform) mean += b.norm() / static_cast<double>(platform.size());
  const auto given = input.numbers.find("characteristic_length");
  const double length = given != input.numbers.end() ? given->second : mean;
  if (!(length > 0))
    throw DesignError("characteristic_length",
                      given != input.numbers.end()
                          ? "must be a length > 0 mm"
                          : "by default the mean |b_i|, which is 0 here: give a length > 0 mm");
  return length;
}

/// A prismatic design as its manipulator file's keys give it (Mechanism::design).
template <std::size_t N>
DesignInput prismaticDesignInput(const std::array<Vec3, N>& base,
                                 const std::array<Vec3, N>& platform, double length) {
  return {{{"base", {base.begin(), base.end()}}, {"platform", {platform.begin(), platform.end()}}},
          {{"characteristic_length", length}},
          {}};
}

/// The prismatic families' key `characteristic_length`, as manipulator files read it.
inline DesignKey characteristicLengthKey() {
  return {"characteristic_length",
          0,
          0,
          false,
          "the length (mm) that makes positions and turns commensurate in "
          "det_D_omega_normalised; by default the mean |b_i|",
          "mm",
          {}};
}

}  // namespace loci
