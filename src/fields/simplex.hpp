/// @file simplex.hpp
/// @brief The local searches over two variables that the searches for zeros without a sign change
/// (touch_zeros.hpp, touch_curves.hpp) run: the Nelder–Mead simplex for the least |f| (over a
/// plane, or a volume for the certificate's sets), where f may
/// have a cone (|f| ~ d) and no derivative to follow, and Newton's method on ∇f = 0, which places
/// a smooth double zero (|f| ~ d²) that the simplex finds only to √(its tolerance).
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "kinematics/types.hpp"

namespace loci {

using Vec2 = Eigen::Vector2d;  // as fields/refine.hpp has it

/// The Nelder–Mead simplex (reflection 1, expansion 2, contraction ½, shrink ½) minimising
/// `g` over N variables from a simplex about `start` of sides `size` along the axes; it stops when
/// the least value is at most `enough`, when the simplex is smaller than `smallest`, or after
/// `budget` evaluations. Returns the best vertex; `value` its g.
template <int N, typename G>
inline Eigen::Matrix<double, N, 1> simplexMinimumOf(const G& g,
                                                    const Eigen::Matrix<double, N, 1>& start,
                                                    const Eigen::Matrix<double, N, 1>& size,
                                                    double enough,
                                                    const Eigen::Matrix<double, N, 1>& smallest,
                                                    int budget, double& value, int& evaluations) {
  using Point = Eigen::Matrix<double, N, 1>;
  std::array<Point, N + 1> x;
  std::array<double, N + 1> f;
  x[0] = start;
  for (int k = 0; k < N; ++k) x[k + 1] = start + size[k] * Point::Unit(k);
  for (int k = 0; k <= N; ++k) f[k] = g(x[k]);
  evaluations += N + 1;
  const auto order = [&] {  // a bubble sort: stable, and the simplex is small
    for (int a = 0; a < N; ++a)
      for (int b = 0; b < N - a; ++b)
        if (f[b + 1] < f[b]) {
          std::swap(f[b], f[b + 1]);
          std::swap(x[b], x[b + 1]);
        }
  };
  order();
  while (f[0] > enough && evaluations < budget) {
    Point extent = Point::Zero();
    for (int k = 1; k <= N; ++k) extent = extent.cwiseMax((x[k] - x[0]).cwiseAbs());
    if ((extent.array() < smallest.array()).all()) break;
    Point centre = Point::Zero();
    for (int k = 0; k < N; ++k) centre += x[k];
    centre /= N;
    const Point reflected = centre + (centre - x[N]);
    const double fr = g(reflected);
    ++evaluations;
    if (fr < f[0]) {
      const Point expanded = centre + 2 * (centre - x[N]);
      const double fe = g(expanded);
      ++evaluations;
      if (fe < fr) {
        x[N] = expanded;
        f[N] = fe;
      } else {
        x[N] = reflected;
        f[N] = fr;
      }
    } else if (fr < f[N - 1]) {
      x[N] = reflected;
      f[N] = fr;
    } else {
      const Point contracted =
          fr < f[N] ? centre + 0.5 * (reflected - centre) : centre + 0.5 * (x[N] - centre);
      const double fc = g(contracted);
      ++evaluations;
      if (fc < std::min(fr, f[N])) {
        x[N] = contracted;
        f[N] = fc;
      } else {  // shrink towards the best
        for (int k = 1; k <= N; ++k) {
          x[k] = x[0] + 0.5 * (x[k] - x[0]);
          f[k] = g(x[k]);
        }
        evaluations += N;
      }
    }
    order();
  }
  value = f[0];
  return x[0];
}

/// The simplex over the plane (a triangle).
template <typename G>
inline Vec2 simplexMinimum(const G& g, const Vec2& start, const Vec2& size, double enough,
                           const Vec2& smallest, int budget, double& value, int& evaluations) {
  return simplexMinimumOf<2>(g, start, size, enough, smallest, budget, value, evaluations);
}

/// Newton's method on ∇f = 0 from `start`, a point where |f| is small, for a zero where f touches
/// zero without changing sign: there f = 0 and ∇f = 0 together, and near it f ≈ ½ dᵀ H d. The
/// gradient (central differences of the fourth order, ±1 and ±2 `step` along each axis, so that
/// f's third derivatives do not move its zero) and the Hessian H (of the second order, on a 3 × 3
/// stencil `step` apart) come from f about each iterate. The step is H's least-squares solution,
/// its eigenvalues below 1e-8 of the largest taken as zero (along a curve of zeros H is singular,
/// and Newton moves only across it). At most `iterations` steps, none taking it further than
/// `within` (per axis) from `start`; it stops where a step is below 1e-12 of `step` or a stencil
/// value is not a number (out of reach), or where a step does not lower |f|, but for one at most
/// half the last that keeps |f| at most `zero` (where |f| is f's rounding, which places nothing,
/// and ∇f still places the zero). The stencils may reach beyond the domain, where f is still
/// defined (a zero on the plane's edge is placed too); `placed(x)` moves an iterate x into the
/// domain (onto its edge, to rounding) and returns f there, NaN where there is none. Returns the
/// last iterate taken, or `start` where none is (where f has a cone and no Hessian, |f| ~ d, or is
/// not smooth); `value` is f there (f(start) given as `startValue`).
template <typename F, typename Placed>
inline Vec2 newtonTouch(const F& f, const Placed& placed, const Vec2& start, double startValue,
                        const Vec2& step, const Vec2& within, double zero, double& value,
                        int& evaluations, int iterations = 6) {
  Vec2 x = start, best = start;
  double lastMove = 0;  // in steps
  value = startValue;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    std::array<double, 9> s;  // s[(a + 1) + 3 (b + 1)] = f(x + (a step_u, b step_v))
    for (int b = -1; b <= 1; ++b)
      for (int a = -1; a <= 1; ++a)
        s[static_cast<std::size_t>(a + 1 + 3 * (b + 1))] =
            f(Vec2(x + Vec2(a * step[0], b * step[1])));
    // Two steps out along each axis, for the gradient of the fourth order.
    const std::array<double, 4> far{
        f(Vec2(x - Vec2(2 * step[0], 0))), f(Vec2(x + Vec2(2 * step[0], 0))),
        f(Vec2(x - Vec2(0, 2 * step[1]))), f(Vec2(x + Vec2(0, 2 * step[1])))};
    evaluations += 13;
    if (!std::all_of(s.begin(), s.end(), [](double y) { return std::isfinite(y); }) ||
        !std::all_of(far.begin(), far.end(), [](double y) { return std::isfinite(y); }))
      break;
    // In the stencil's units (one step = 1 along each axis).
    const Vec2 gradient((far[0] - 8 * s[3] + 8 * s[5] - far[1]) / 12,
                        (far[2] - 8 * s[1] + 8 * s[7] - far[3]) / 12);
    Eigen::Matrix2d hessian;
    hessian(0, 0) = s[5] - 2 * s[4] + s[3];
    hessian(1, 1) = s[7] - 2 * s[4] + s[1];
    hessian(0, 1) = hessian(1, 0) = 0.25 * (s[8] - s[6] - s[2] + s[0]);
    // H's pseudo-inverse from its eigenpairs (H is symmetric).
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen;
    eigen.computeDirect(hessian);
    const Vec2 lambda = eigen.eigenvalues();
    const double largest = lambda.cwiseAbs().maxCoeff();
    if (!(largest > 0)) break;
    Vec2 solution = Vec2::Zero();
    for (int k = 0; k < 2; ++k)
      if (std::abs(lambda[k]) > 1e-8 * largest)
        solution +=
            eigen.eigenvectors().col(k).dot(gradient) / lambda[k] * eigen.eigenvectors().col(k);
    const Vec2 move = -solution.cwiseProduct(step);
    if (!move.allFinite() || ((x + move - start).cwiseAbs().array() > within.array()).any()) break;
    x += move;
    Vec2 inDomain = x;
    const double fx = placed(inDomain);
    ++evaluations;
    // A step that does not lower |f| ends it (at a cone, where Newton has no Hessian to follow),
    // but for one at most half the last that keeps |f| a zero's: there |f| is f's rounding, which
    // places nothing, and ∇f still places the zero.
    const bool converging =
        iteration > 0 && std::abs(fx) <= zero && move.cwiseQuotient(step).norm() <= 0.5 * lastMove;
    if (!(std::isfinite(fx) && (std::abs(fx) < std::abs(value) || converging))) break;
    lastMove = move.cwiseQuotient(step).norm();
    value = fx;
    best = inDomain;
    if ((move.cwiseAbs().array() <= 1e-12 * step.array()).all()) break;
  }
  return best;
}

}  // namespace loci
