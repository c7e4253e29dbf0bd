/// @file plane.hpp
/// @brief A plane of pose coordinates: two sampled on a grid, the others fixed.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "kinematics/types.hpp"

namespace loci {

/// Grid points over `range` at about `step`: the range divided into whole steps, ends
/// included, at least two. The spacing is then range / (count − 1), which is `step` when the
/// step divides the range and the nearest spacing that does otherwise.
inline int samplesAlong(const std::array<double, 2>& range, double step) {
  return 1 + std::max(1, static_cast<int>(std::lround((range[1] - range[0]) / step)));
}

/// Two of a mechanism's pose coordinates sampled on a grid, (u, v), every other one held at its
/// value in `at`. Each coordinate is in its own unit (mm for positions, degrees for angles). The
/// paper's form fixes one of three angles (`fix`): the free ones are then the other two in
/// increasing index order (θ1 fixed → u = θ2, v = θ3).
struct Plane {
  std::array<int, 2> axes{1, 2};     ///< the coordinates u and v stand for, as indices in `at`
  std::array<double, kMaxDof> at{};  ///< every coordinate's value (u's and v's unused)
  int coordinateCount = 3;           ///< the mechanism's coordinates: 3 or 6
  std::array<double, 2> uRange{0, 360};
  std::array<double, 2> vRange{0, 360};
  double step = 1;   ///< the grid's step along u, and along v unless vStep is set
  double vStep = 0;  ///< v's own step, where it differs (a slice of a volume, other units); 0: step
  /// For a chart confined to a ball (the rotation vector's, |r| ≤ 180°): the radius of the disc
  /// u² + v² ≤ radius² in which the ball meets the plane, √(180² − fixed²); the plane's domain is
  /// its box within that disc. 0: the whole box.
  double discRadiusDeg = 0;

  /// The paper's form: of three coordinates, `axis` held at `value`, u and v the other two.
  void fix(int axis, double value) {
    coordinateCount = 3;
    axes = {axis == 0 ? 1 : 0, axis == 2 ? 1 : 2};
    at[axis] = value;
  }
  /// The index u, resp. v, stands for.
  int uAxis() const { return axes[0]; }
  int vAxis() const { return axes[1]; }
  /// Of three coordinates, the one held fixed, and its value.
  int fixedAxis() const { return 3 - axes[0] - axes[1]; }
  double fixedValue() const { return at[fixedAxis()]; }

  /// Grid points along u and v: the range divided into whole steps, ends included.
  int uCount() const { return samplesAlong(uRange, step); }
  int vCount() const { return samplesAlong(vRange, vStep > 0 ? vStep : step); }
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

  /// Every coordinate at plane point (u, v): `at` with u and v in their places.
  std::array<double, kMaxDof> coordinates(double u, double v) const {
    std::array<double, kMaxDof> q = at;
    q[axes[0]] = u;
    q[axes[1]] = v;
    return q;
  }
  /// The three coordinates (the paper's θ, degrees) at plane point (u, v).
  Vec3 angles(double u, double v) const {
    const std::array<double, kMaxDof> q = coordinates(u, v);
    return {q[0], q[1], q[2]};
  }
};

}  // namespace loci
