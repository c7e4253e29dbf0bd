/// @file simplex.hpp
/// @brief The Nelder–Mead simplex over two variables: the local search for the least |f| that the
/// searches for zeros without a sign change (touch_zeros.hpp, touch_curves.hpp) run, where f may
/// have a cone (|f| ~ d) and no derivative to follow.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <utility>

#include "kinematics/types.hpp"

namespace loci {

using Vec2 = Eigen::Vector2d;  // as fields/refine.hpp has it

/// The Nelder–Mead simplex (reflection 1, expansion 2, contraction ½, shrink ½) minimising
/// `g` over the plane from a triangle about `start` of sides `size`; it stops when the least
/// value is at most `enough`, when the triangle is smaller than `smallest`, or after `budget`
/// evaluations. Returns the best vertex; `value` its g.
template <typename G>
inline Vec2 simplexMinimum(const G& g, const Vec2& start, const Vec2& size, double enough,
                           const Vec2& smallest, int budget, double& value, int& evaluations) {
  std::array<Vec2, 3> x{start, start + Vec2(size[0], 0), start + Vec2(0, size[1])};
  std::array<double, 3> f{g(x[0]), g(x[1]), g(x[2])};
  evaluations += 3;
  const auto order = [&] {
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2 - a; ++b)
        if (f[b + 1] < f[b]) {
          std::swap(f[b], f[b + 1]);
          std::swap(x[b], x[b + 1]);
        }
  };
  order();
  while (f[0] > enough && evaluations < budget) {
    const Vec2 extent = (x[1] - x[0]).cwiseAbs().cwiseMax((x[2] - x[0]).cwiseAbs());
    if (extent[0] < smallest[0] && extent[1] < smallest[1]) break;
    const Vec2 centre = 0.5 * (x[0] + x[1]);
    const Vec2 reflected = centre + (centre - x[2]);
    const double fr = g(reflected);
    ++evaluations;
    if (fr < f[0]) {
      const Vec2 expanded = centre + 2 * (centre - x[2]);
      const double fe = g(expanded);
      ++evaluations;
      if (fe < fr) {
        x[2] = expanded;
        f[2] = fe;
      } else {
        x[2] = reflected;
        f[2] = fr;
      }
    } else if (fr < f[1]) {
      x[2] = reflected;
      f[2] = fr;
    } else {
      const Vec2 contracted =
          fr < f[2] ? centre + 0.5 * (reflected - centre) : centre + 0.5 * (x[2] - centre);
      const double fc = g(contracted);
      ++evaluations;
      if (fc < std::min(fr, f[2])) {
        x[2] = contracted;
        f[2] = fc;
      } else {  // shrink towards the best
        for (int k = 1; k < 3; ++k) {
          x[k] = x[0] + 0.5 * (x[k] - x[0]);
          f[k] = g(x[k]);
        }
        evaluations += 2;
      }
    }
    order();
  }
  value = f[0];
  return x[0];
}

}  // namespace loci
