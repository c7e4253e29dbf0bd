/// @file parametrisation.cpp
/// @brief The table of rotation parametrisations, and R, ∂R/∂q for each family.
#include "kinematics/parametrisation.hpp"

#include <cmath>

namespace loci {
namespace {

constexpr std::array<double, 3> kQ1{1, 0, 0};
constexpr std::array<double, 3> kQ2{0, 1, 0};
constexpr std::array<double, 3> kQ3{0, 0, 1};

constexpr std::array<double, 2> kFullTurn{0, 360};
constexpr std::array<Coordinate, 3> kEulerAngles{
    {{"theta1", "θ₁", kFullTurn}, {"theta2", "θ₂", kFullTurn}, {"theta3", "θ₃", kFullTurn}}};
// The rotation vector's ball |r| ≤ 180° fits the cube [−180°, 180°]³.
constexpr std::array<double, 2> kHalfTurns{-180, 180};
constexpr std::array<Coordinate, 3> kRotationVector{
    {{"r1", "r₁", kHalfTurns}, {"r2", "r₂", kHalfTurns}, {"r3", "r₃", kHalfTurns}}};

const AxisProduct kXyz{"xyz",
                       "R = Rx(θ1) Ry(θ2) Rz(θ3)  (XYZ Euler angles, paper eq. 4)",
                       kEulerAngles,
                       {{{Axis::X, kQ1}, {Axis::Y, kQ2}, {Axis::Z, kQ3}}}};
const AxisProduct kZyx{"zyx",
                       "R = Rz(θ3) Ry(θ2) Rx(θ1)  (roll, pitch, yaw, paper section 5)",
                       kEulerAngles,
                       {{{Axis::Z, kQ3}, {Axis::Y, kQ2}, {Axis::X, kQ1}}}};
const RotationVector kRotvec{"rotvec", "R = exp([r]×)  (the rotation vector r, degrees)",
                             kRotationVector};

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
  return s;
}

}  // namespace

Orientation AxisProduct::orientation(const Vec3& qRad) const {
  std::array<Mat3, 3> factor, factorDerivative;
  for (int k = 0; k < 3; ++k) {
    const RotationFactor& f = factors_[k];
    const double angle = f.weights[0] * qRad[0] + f.weights[1] * qRad[1] + f.weights[2] * qRad[2];
    const double c = std::cos(angle), s = std::sin(angle);
    factor[k] = basicRotation(f.axis, c, s);
    factorDerivative[k] = basicRotationDerivative(f.axis, c, s);
  }

  Orientation o;
  o.rotation = factor[0] * factor[1] * factor[2];
  const std::array<Mat3, 3> withDerivativeAt{factorDerivative[0] * factor[1] * factor[2],
                                             factor[0] * factorDerivative[1] * factor[2],
                                             factor[0] * factor[1] * factorDerivative[2]};
  for (int j = 0; j < 3; ++j) {
    o.derivative[j].setZero();
    for (int k = 0; k < 3; ++k)
      if (const double w = factors_[k].weights[j]; w != 0)
        o.derivative[j] += w * withDerivativeAt[k];
  }
  return o;
}

Orientation RotationVector::orientation(const Vec3& r) const {
  const double theta2 = r.squaredNorm(), theta = std::sqrt(theta2);
  const Mat3 k = skew(r);
  Orientation o;
  if (theta < 1e-4) {
    // Near r = 0 the closed forms lose digits (∂R/∂r_j divides by θ²: rounding ε/θ), so the
    // exponential series, R = Σ Kⁿ/n! with K = [r]×, to K⁴ (error θ⁵/120 < 1e-21), and its
    // derivative Σ_k K^k [e_j]× K^(n−1−k) / n! to n = 3 (error below θ³/24 < 1e-13).
    const Mat3 k2 = k * k;
    o.rotation = Mat3::Identity() + k + k2 / 2 + k2 * k / 6 + k2 * k2 / 24;
    for (int j = 0; j < 3; ++j) {
      const Mat3 e = skew(Vec3::Unit(j));
      o.derivative[j] = e + (e * k + k * e) / 2 + (e * k2 + k * e * k + k2 * e) / 6;
    }
    return o;
  }
  o.rotation =
      Mat3::Identity() + (std::sin(theta) / theta) * k + ((1 - std::cos(theta)) / theta2) * k * k;
  const Mat3 iMinusR = Mat3::Identity() - o.rotation;
  for (int j = 0; j < 3; ++j)
    o.derivative[j] = (r[j] * k + skew(r.cross(iMinusR.col(j)))) * o.rotation / theta2;
  return o;
}

const std::vector<std::reference_wrapper<const Parametrisation>>& parametrisations() {
  static const std::vector<std::reference_wrapper<const Parametrisation>> all{kXyz, kZyx, kRotvec};
  return all;
}

const Parametrisation* findParametrisation(std::string_view name) {
  for (const Parametrisation& p : parametrisations())
    if (p.name == name) return &p;
  return nullptr;
}

const Parametrisation& defaultParametrisation() {
  return kXyz;
}

std::string parametrisationNames() {
  std::string names;
  for (const Parametrisation& p : parametrisations())
    names += (names.empty() ? "" : ", ") + std::string(p.name);
  return names;
}

}  // namespace loci
