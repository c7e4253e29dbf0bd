/// @file convention.cpp
/// @brief The table of orientation conventions and the evaluation of R, ∂R/∂θ.
#include "kinematics/convention.hpp"

#include <cmath>

namespace loci {
namespace {

constexpr std::array<double, 3> kTheta1{1, 0, 0};
constexpr std::array<double, 3> kTheta2{0, 1, 0};
constexpr std::array<double, 3> kTheta3{0, 0, 1};

constexpr std::array kConventions{
    Convention{"xyz",
               "R = Rx(θ1) Ry(θ2) Rz(θ3)  (XYZ Euler angles, paper eq. 4)",
               {{{Axis::X, kTheta1}, {Axis::Y, kTheta2}, {Axis::Z, kTheta3}}}},
    Convention{"zyx",
               "R = Rz(θ3) Ry(θ2) Rx(θ1)  (roll, pitch, yaw, paper section 5)",
               {{{Axis::Z, kTheta3}, {Axis::Y, kTheta2}, {Axis::X, kTheta1}}}},
};

}  // namespace

std::span<const Convention> conventions() {
  return kConventions;
}

const Convention* findConvention(std::string_view name) {
  for (const Convention& c : kConventions)
    if (c.name == name) return &c;
  return nullptr;
}

const Convention& defaultConvention() {
  return kConventions[0];
}

Orientation orientation(const Convention& convention, const Vec3& anglesRad) {
  std::array<Mat3, 3> factor, factorDerivative;
  for (int k = 0; k < 3; ++k) {
    const RotationFactor& f = convention.factors[k];
    const double angle =
        f.weights[0] * anglesRad[0] + f.weights[1] * anglesRad[1] + f.weights[2] * anglesRad[2];
    const double c = std::cos(angle), s = std::sin(angle);
    factor[k] = basicRotation(f.axis, c, s);
    factorDerivative[k] = basicRotationDerivative(f.axis, c, s);
  }

  Orientation o;
  o.rotation = factor[0] * factor[1] * factor[2];
  // Product rule: ∂R/∂θ_j = Σ_k w_kj · F0 ⋯ F'_k ⋯ F2.
  std::array<Mat3, 3> withDerivativeAt{factorDerivative[0] * factor[1] * factor[2],
                                       factor[0] * factorDerivative[1] * factor[2],
                                       factor[0] * factor[1] * factorDerivative[2]};
  for (int j = 0; j < 3; ++j) {
    o.derivative[j].setZero();
    for (int k = 0; k < 3; ++k)
      if (const double w = convention.factors[k].weights[j]; w != 0)
        o.derivative[j] += w * withDerivativeAt[k];
  }
  return o;
}

}  // namespace loci
