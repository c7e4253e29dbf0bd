/// @file plane.hpp
/// @brief A plane of orientation angles: one angle fixed, the other two sampled on a grid.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "kinematics/types.hpp"

namespace loci {

/// Grid points over `range` at about `stepDeg`: the range divided into whole steps, ends
/// included, at least two. The spacing is then range / (count − 1), which is `stepDeg` when the
/// step divides the range and the nearest spacing that does otherwise.
inline int samplesAlong(const std::array<double, 2>& range, double stepDeg) {
  return 1 + std::max(1, static_cast<int>(std::lround((range[1] - range[0]) / stepDeg)));
}

/// One angle θ_fixed held at `fixedDeg`; the free angles (u, v) are the other two in
/// increasing index order (θ1 fixed → u = θ2, v = θ3). Degrees throughout.
struct Plane {
  int fixedAxis = 0;  ///< 0, 1, 2 for θ1, θ2, θ3
  double fixedDeg = 0;
  std::array<double, 2> uRange{0, 360};
  std::array<double, 2> vRange{0, 360};
  double stepDeg = 1;   ///< the grid's step along u, and along v unless vStepDeg is set
  double vStepDeg = 0;  ///< v's own step, where it differs (a slice of a volume); 0: stepDeg
  /// For a chart confined to a ball (the rotation vector's, |r| ≤ 180°): the radius of the disc
  /// u² + v² ≤ radius² in which the ball meets the plane, √(180² − fixed²); the plane's domain is
  /// its box within that disc. 0: the whole box.
  double discRadiusDeg = 0;

  /// The index (0, 1, 2) of the angle u, resp. v, stands for.
  int uAxis() const { return fixedAxis == 0 ? 1 : 0; }
  int vAxis() const { return fixedAxis == 2 ? 1 : 2; }

  /// Grid points along u and v: the range divided into whole steps, ends included.
  int uCount() const { return samplesAlong(uRange, stepDeg); }
  int vCount() const { return samplesAlong(vRange, vStepDeg > 0 ? vStepDeg : stepDeg); }
  std::size_t size() const { return static_cast<std::size_t>(uCount()) * vCount(); }

  /// Grid spacing: the range split evenly into (count − 1) steps, as close to the step as fits.
  double uSpacing() const { return (uRange[1] - uRange[0]) / (uCount() - 1); }
  double vSpacing() const { return (vRange[1] - vRange[0]) / (vCount() - 1); }

  double u(int i) const { return uRange[0] + i * uSpacing(); }
  double v(int j) const { return vRange[0] + j * vSpacing(); }

  /// Whether (u, v) lies in the domain (the disc's boundary is in it).
  bool contains(double u, double v) const {
    return discRadiusDeg <= 0 || u * u + v * v <= discRadiusDeg * discRadiusDeg;
  }

  /// θ (degrees) at plane coordinates (u, v).
  Vec3 angles(double u, double v) const {
    Vec3 t;
    t[fixedAxis] = fixedDeg;
    t[uAxis()] = u;
    t[vAxis()] = v;
    return t;
  }
};

}  // namespace loci
