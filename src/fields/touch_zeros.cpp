/// @file touch_zeros.cpp
#include "fields/touch_zeros.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <span>

#include "fields/simplex.hpp"
#include "fields/touch_certificate.hpp"

namespace loci {

namespace {

/// Whether f takes both signs (beyond the tolerance) on the ellipse of radii `radius` about `at`.
bool changesSignAt(const Plane& p, Field field, const Mechanism& mechanism,
                   const Parametrisation& c, const Vec2& at, const Vec2& radius, double tolerance,
                   int& evaluations) {
  bool above = false, below = false;
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * 3.141592653589793 * k / 8;
    const Vec2 around = at + Vec2(radius[0] * std::cos(a), radius[1] * std::sin(a));
    if (around[0] < p.uRange[0] || around[0] > p.uRange[1] || around[1] < p.vRange[0] ||
        around[1] > p.vRange[1])
      continue;
    const std::array<double, kMaxDof> q = p.coordinates(around[0], around[1]);
    const double x =
        evaluateField(field, mechanism, c, std::span<const double>(q.data(), p.coordinateCount));
    above = above || x > tolerance;
    below = below || x < -tolerance;
  }
  evaluations += 8;
  return above && below;
}

/// Whether f takes both signs (beyond the tolerance) a tenth, a hundredth or a thousandth of a
/// cell about `at`: a zero on an ordinary curve, which marching squares draws (the smaller
/// circles where part of the larger is out of reach, beside the boundary of reach).
bool changesSign(const Plane& p, Field field, const Mechanism& mechanism, const Parametrisation& c,
                 const Vec2& at, double tolerance, int& evaluations) {
  const Vec2 cell(p.uSpacing(), p.vSpacing());
  for (const double radius : {0.1, 0.01, 0.001})
    if (changesSignAt(p, field, mechanism, c, at, radius * cell, tolerance, evaluations))
      return true;
  return false;
}

/// `zero` into `found` unless one is within a hundredth of a cell of it.
void addZero(std::vector<Vec2>& found, const Vec2& zero, const Vec2& cell) {
  const bool known = std::any_of(found.begin(), found.end(), [&](const Vec2& other) {
    return ((other - zero).array() / cell.array()).abs().maxCoeff() < 0.01;
  });
  if (!known) found.push_back(zero);
}

/// |f| at a point of the plane; outside the domain (the box, a rotation vector's disc) or out of
/// reach, `outside`.
double magnitudeAt(const Plane& p, Field field, const Mechanism& mechanism,
                   const Parametrisation& c, const Vec2& uv, double outside) {
  if (uv[0] < p.uRange[0] || uv[0] > p.uRange[1] || uv[1] < p.vRange[0] || uv[1] > p.vRange[1] ||
      !p.contains(uv[0], uv[1]))
    return outside;
  const std::array<double, kMaxDof> q = p.coordinates(uv[0], uv[1]);
  const double value = std::abs(
      evaluateField(field, mechanism, c, std::span<const double>(q.data(), p.coordinateCount)));
  return std::isfinite(value) ? value : outside;
}

}  // namespace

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
    return magnitudeAt(p, field, mechanism, c, uv, 2 * largest);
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
      // A search that wandered more than a cell and a half from its sample found no zero of its
      // own.
      if (((best - start).array() / cell.array()).abs().maxCoeff() > 1.5) continue;
      if (changesSign(p, field, mechanism, c, best, r.tolerance, r.evaluations)) continue;
      addZero(found, best, cell);
    }
  return found;
}

TouchCertificateReport certifyTouchZeros(const SampledPlane& sampled, Field field,
                                         const Mechanism& mechanism, const Parametrisation& c,
                                         std::vector<Vec2>& points, double tolerance) {
  const Plane& p = sampled.plane;
  TouchCertificateReport r;
  const PlaneCertificate certificate = certifyPlane(p, field, mechanism, c);
  r.bounded = certificate.bounded;
  r.boxes = certificate.boxes;
  r.finest = 2 * certificate.finest;
  r.complete = certificate.complete;
  if (!certificate.bounded || !certificate.complete) return r;
  const Vec2 cell(p.uSpacing(), p.vSpacing());
  const std::vector<double>& f = sampled[field];
  double largest = 0;
  for (const double x : f)
    if (std::isfinite(x)) largest = std::max(largest, std::abs(x));
  const auto magnitude = [&](const Vec2& uv) {
    return magnitudeAt(p, field, mechanism, c, uv, 2 * largest);
  };
  int evaluations = 0;
  for (const std::vector<int>& set : undecidedClusters(certificate, p)) {
    ++r.sets;
    Vec2 low = certificate.undecided[static_cast<std::size_t>(set[0])].centre, high = low;
    bool nearReach = true;
    for (const int k : set) {
      const PlaneBox& box = certificate.undecided[static_cast<std::size_t>(k)];
      low = low.cwiseMin(box.centre);
      high = high.cwiseMax(box.centre);
      nearReach = nearReach && box.nearReach;
    }
    // The set's boxes, and two more about them.
    const Vec2 margin = 4 * certificate.finest;
    low -= margin;
    high += margin;
    const auto within = [&](const Vec2& x) {
      return (x.array() >= low.array()).all() && (x.array() <= high.array()).all();
    };
    if (std::any_of(points.begin(), points.end(), within)) continue;  // a zero found there
    // A zero the candidates missed: from the box of least |f|, the simplex over the set.
    Vec2 start = certificate.undecided[static_cast<std::size_t>(set[0])].centre;
    double least = magnitude(start);
    for (const int k : set) {
      const Vec2& centre = certificate.undecided[static_cast<std::size_t>(k)].centre;
      if (const double value = magnitude(centre); value < least) {
        least = value;
        start = centre;
      }
    }
    double value = 0;
    const Vec2 size = (0.5 * (high - low)).cwiseMax(certificate.finest);
    const Vec2 best = simplexMinimum(magnitude, start, size, tolerance, 1e-13 * cell,
                                     evaluations + 600, value, evaluations);
    if (value <= tolerance && within(best)) {
      // A zero where f changes sign, its gradient zero too, is where curves of zeros cross
      // (which marching squares draws); one where it does not, a zero the candidates missed.
      if (changesSign(p, field, mechanism, c, best, tolerance, evaluations)) {
        ++r.crossings;
      } else {
        addZero(points, best, cell);
        ++r.foundBySets;
      }
      continue;
    }
    if (nearReach) {
      ++r.besideReach;
      continue;
    }
    if (r.unexplained++ == 0) {
      r.firstUnexplained = start;
      r.leastUnexplained = least;
    }
  }
  return r;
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
