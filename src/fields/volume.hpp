/// @file volume.hpp
/// @brief A volume of pose coordinates: three sampled on a grid, the others fixed.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "fields/plane.hpp"

namespace loci {

/// Three of a mechanism's pose coordinates (q1, q2, q3) on a grid over three ranges, each at its
/// own step and in its own unit (mm, degrees), every other coordinate held at its value in `at`.
/// The paper's volume spans all three angles (axes 0, 1, 2). Sample (i, j, k) is at index
/// i + n1·(j + n2·k).
///
/// With `ballRadiusDeg` > 0 the domain is the part of the grid's box inside the ball
/// |q| ≤ ballRadiusDeg (the rotation vector's ball |r| ≤ 180°): samples outside it are sampled
/// all the same (their rotations are those of points inside), but lie outside the domain.
struct Volume {
  std::array<int, 3> axes{0, 1, 2};  ///< the coordinates q1, q2, q3 stand for, as indices in `at`
  std::array<double, kMaxDof> at{};  ///< every coordinate's value (the free ones' unused)
  int coordinateCount = 3;           ///< the mechanism's coordinates: 3 or 6
  std::array<std::array<double, 2>, 3> ranges{{{0, 360}, {0, 360}, {0, 360}}};
  std::array<double, 3> step{4, 4, 4};
  double ballRadiusDeg = 0;  ///< 0: the whole box

  int count(int axis) const { return samplesAlong(ranges[axis], step[axis]); }
  double spacing(int axis) const { return (ranges[axis][1] - ranges[axis][0]) / (count(axis) - 1); }
  double coordinate(int axis, int i) const { return ranges[axis][0] + i * spacing(axis); }
  std::size_t size() const { return static_cast<std::size_t>(count(0)) * count(1) * count(2); }

  /// Every coordinate at free coordinates q: `at` with q in its places.
  std::array<double, kMaxDof> coordinates(const Vec3& q) const {
    std::array<double, kMaxDof> all = at;
    for (int a = 0; a < 3; ++a) all[axes[a]] = q[a];
    return all;
  }

  /// Whether free coordinates q lie in the domain (the ball's boundary is in it).
  bool contains(const Vec3& q) const {
    return ballRadiusDeg <= 0 || q.squaredNorm() <= ballRadiusDeg * ballRadiusDeg;
  }

  /// Calls f(index, q) for every sample in the domain (inside the ball, when there is one), in
  /// index order.
  template <typename F>
  void forEachSampleInDomain(F f) const {
    const std::size_t n0 = count(0), n1 = count(1);
    for (int k = 0; k < count(2); ++k)
      for (int j = 0; j < count(1); ++j)
        for (int i = 0; i < count(0); ++i)
          if (const Vec3 q(coordinate(0, i), coordinate(1, j), coordinate(2, k)); contains(q))
            f(i + n0 * (j + n1 * k), q);
  }

  /// The plane q3 = coordinate(2, k): u = q1, v = q2, the same grid; a contiguous block of
  /// count(0)·count(1) samples of the volume.
  Plane slice(int k) const {
    Plane p;
    p.axes = {axes[0], axes[1]};
    p.at = at;
    p.at[axes[2]] = coordinate(2, k);
    p.coordinateCount = coordinateCount;
    p.uRange = ranges[0];
    p.vRange = ranges[1];
    p.step = step[0];
    p.vStep = step[1];
    return p;
  }

  /// The plane q_axis = coordinate(axis, k), as its domain meets it: u and v the other two free
  /// coordinates in order, on the volume's grid, the ball's disc √(R² − q_axis²) when there is a
  /// ball (a plane beyond it has a disc of no points but its centre's).
  Plane sliceAcross(int axis, int k) const {
    const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
    Plane p;
    p.axes = {axes[a], axes[b]};
    p.at = at;
    p.at[axes[axis]] = coordinate(axis, k);
    p.coordinateCount = coordinateCount;
    p.uRange = ranges[a];
    p.vRange = ranges[b];
    p.step = step[a];
    p.vStep = step[b];
    if (ballRadiusDeg > 0) {
      const double x = coordinate(axis, k);
      p.discRadiusDeg = std::sqrt(std::max(0.0, ballRadiusDeg * ballRadiusDeg - x * x));
      if (!(p.discRadiusDeg > 0)) p.discRadiusDeg = 1e-300;
    }
    return p;
  }
};

}  // namespace loci
