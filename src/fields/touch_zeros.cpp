/// @file touch_zeros.cpp
#include "fields/touch_zeros.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <span>

#include "fields/simplex.hpp"

namespace loci {

std::vector<Vec2> touchZeros(const SampledPlane& sampled, Field field, const Mechanism& mechanism,
                             const Parametrisation& c, TouchZeroReport* report) {
  const Plane& p = sampled.plane;
  const std::vector<double>& f = sampled[field];
  const std::vector<double>& reach = sampled[Field::DetC];
  const int nu = p.uCount(), nv = p.vCount();
  double largest = 0;
  for (const double x : f)
    if (std::isfinite(x)) largest = std::max(largest, std::abs(x));
  TouchZeroReport local;
  TouchZeroReport& r = report ? *report : local;
  r = {};
  r.tolerance = 1e-9 * largest;
  std::vector<Vec2> found;
  if (!(largest > 0) || nu < 3 || nv < 3) return found;

  const Vec2 cell(p.uSpacing(), p.vSpacing());
  // |f| at a point of the plane; outside the domain (the box, a rotation vector's disc) or out of
  // reach, no better than the largest value.
  const auto magnitude = [&](const Vec2& uv) {
    if (uv[0] < p.uRange[0] || uv[0] > p.uRange[1] || uv[1] < p.vRange[0] || uv[1] > p.vRange[1] ||
        !p.contains(uv[0], uv[1]))
      return 2 * largest;
    const std::array<double, kMaxDof> q = p.coordinates(uv[0], uv[1]);
    const double value = std::abs(
        evaluateField(field, mechanism, c, std::span<const double>(q.data(), p.coordinateCount)));
    return std::isfinite(value) ? value : 2 * largest;
  };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double centre = f[static_cast<std::size_t>(i + j * nu)];
      if (!std::isfinite(centre) || !p.contains(p.u(i), p.v(j))) continue;
      // A local minimum of |f| among its neighbours, f of one sign among the nine.
      bool minimum = true, positive = false, negative = false;
      double rise = 0;  // the most |f| rises to a neighbour
      for (int dj = -1; dj <= 1 && minimum; ++dj)
        for (int di = -1; di <= 1 && minimum; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || a >= nu || b < 0 || b >= nv) continue;
          const std::size_t index = static_cast<std::size_t>(a + b * nu);
          // Beside a sample out of reach (det C NaN) |f| may fall only because the field ends
          // there (det C at a workspace's boundary): not a zero of its own. A sample where a leg
          // is free (det C = 0, det D_ω undetermined) is left out of the comparison.
          if (!reach.empty() && std::isnan(reach[index])) {
            minimum = false;
            break;
          }
          const double x = f[index];
          if (!std::isfinite(x)) continue;
          positive = positive || x > 0;
          negative = negative || x < 0;
          minimum = !(positive && negative) && std::abs(x) >= std::abs(centre);
          rise = std::max(rise, std::abs(x) - std::abs(centre));
        }
      // A zero within a cell of the sample leaves |f| there at most what it rises to a
      // neighbour beyond: d ≤ h from the zero (h/√2 but where the zero is on a sample left out,
      // a free leg's), |f| ≈ s·d against s·(d + h) for a cone, and a·d² against a·(d + h)²
      // for a double zero; twice that, for a cone's slope that differs with the direction. A
      // deeper minimum is not a zero.
      if (!minimum || std::abs(centre) > 2 * rise) continue;
      ++r.candidates;
      double value = 0;
      const Vec2 start(p.u(i), p.v(j));
      const Vec2 best = simplexMinimum(magnitude, start, 0.5 * cell, r.tolerance, 1e-13 * cell,
                                       r.evaluations + 600, value, r.evaluations);
      if (!(value <= r.tolerance)) continue;
      // A search that wandered more than a cell and a half from its sample, or ended where f
      // changes sign within a tenth of a cell (an ordinary curve, which marching squares draws),
      // found no zero of its own.
      if (((best - start).array() / cell.array()).abs().maxCoeff() > 1.5) continue;
      const auto signed_ = [&](const Vec2& uv) {
        const std::array<double, kMaxDof> q = p.coordinates(uv[0], uv[1]);
        return evaluateField(field, mechanism, c,
                             std::span<const double>(q.data(), p.coordinateCount));
      };
      bool crosses = false, above = false, below = false;
      for (int k = 0; k < 8; ++k) {
        const double a = 2 * 3.141592653589793 * k / 8;
        const Vec2 around = best + 0.1 * Vec2(cell[0] * std::cos(a), cell[1] * std::sin(a));
        if (around[0] < p.uRange[0] || around[0] > p.uRange[1] || around[1] < p.vRange[0] ||
            around[1] > p.vRange[1])
          continue;
        const double x = signed_(around);
        above = above || x > r.tolerance;
        below = below || x < -r.tolerance;
      }
      r.evaluations += 8;
      crosses = above && below;
      if (crosses) continue;
      const bool known = std::any_of(found.begin(), found.end(), [&](const Vec2& other) {
        return ((other - best).array() / cell.array()).abs().maxCoeff() < 0.01;
      });
      if (!known) found.push_back(best);
    }
  return found;
}

std::vector<std::vector<Vec2>> touchChains(const std::vector<Vec2>& points, const Plane& plane,
                                           const std::function<double(const Vec2&)>& magnitude,
                                           double tolerance) {
  const Vec2 cell(plane.uSpacing(), plane.vSpacing());
  // Two points are of one line when they are at most four cells apart and |f| is zero (to the
  // tolerance) halfway between them too: separate points are not.
  const auto near = [&](const Vec2& a, const Vec2& b) {
    return ((a - b).array() / cell.array()).abs().maxCoeff() <= 4.0 &&
           magnitude(0.5 * (a + b)) <= tolerance;
  };
  // Connected sets of the "near" graph.
  std::vector<int> set(points.size(), -1);
  int sets = 0;
  for (std::size_t seed = 0; seed < points.size(); ++seed) {
    if (set[seed] >= 0) continue;
    std::vector<std::size_t> stack{seed};
    set[seed] = sets;
    while (!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      for (std::size_t b = 0; b < points.size(); ++b)
        if (set[b] < 0 && near(points[a], points[b])) {
          set[b] = sets;
          stack.push_back(b);
        }
    }
    ++sets;
  }
  std::vector<std::vector<Vec2>> chains(static_cast<std::size_t>(sets));
  for (std::size_t k = 0; k < points.size(); ++k)
    chains[static_cast<std::size_t>(set[k])].push_back(points[k]);
  // Each in order along it: from the point farthest from the set's first, nearest next each time.
  for (std::vector<Vec2>& chain : chains) {
    if (chain.size() < 3) continue;
    std::size_t start = 0;
    for (std::size_t k = 1; k < chain.size(); ++k)
      if ((chain[k] - chain[0]).squaredNorm() > (chain[start] - chain[0]).squaredNorm()) start = k;
    std::swap(chain[0], chain[start]);
    for (std::size_t k = 1; k < chain.size(); ++k) {
      std::size_t next = k;
      for (std::size_t m = k + 1; m < chain.size(); ++m)
        if ((chain[m] - chain[k - 1]).squaredNorm() < (chain[next] - chain[k - 1]).squaredNorm())
          next = m;
      std::swap(chain[k], chain[next]);
    }
  }
  return chains;
}

}  // namespace loci
