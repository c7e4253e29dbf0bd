/// @file touch_zeros.cpp
#include "fields/touch_zeros.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <span>

#include "fields/simplex.hpp"
#include "fields/touch_certificate.hpp"

namespace loci {

namespace {

constexpr double kBesideReachTurns = 16;  // touch_certificate.cpp's band beside the boundary

/// What kind of zero `at` is (|f| at most the tolerance there).
enum class ZeroKind {
  Touch,         ///< f has one sign about it: drawn only as a point
  OnDrawnCurve,  ///< the samples of the grid cell that holds it take both signs: marching squares
                 ///< draws a curve through that cell
  BesideReach,   ///< a sample of that cell is out of reach (NaN), where marching squares draws
                 ///< nothing, and f changes sign about it: a zero of an ordinary curve, not drawn
};

/// f at `count` points evenly round the ellipse of `radius` cells about `at`, in order.
std::vector<double> valuesAround(const SampledPlane& sampled, Field field,
                                 const Mechanism& mechanism, const Parametrisation& c,
                                 const Vec2& at, double radius, int count) {
  const Plane& p = sampled.plane;
  const Vec2 cell(p.uSpacing(), p.vSpacing());
  std::vector<double> values;
  for (int k = 0; k < count; ++k) {
    const double a = 2 * std::numbers::pi * k / count;
    const Vec2 around = at + radius * Vec2(cell[0] * std::cos(a), cell[1] * std::sin(a));
    const std::array<double, kMaxDof> q = p.coordinates(around[0], around[1]);
    values.push_back(
        evaluateField(field, mechanism, c, std::span<const double>(q.data(), p.coordinateCount)));
  }
  return values;
}

/// Whether f takes both signs beyond `tolerance` at eight points on the ellipse of `radius` cells
/// about `at`.
bool changesSignAbout(const SampledPlane& sampled, Field field, const Mechanism& mechanism,
                      const Parametrisation& c, const Vec2& at, double radius, double tolerance) {
  bool above = false, below = false;
  for (const double x : valuesAround(sampled, field, mechanism, c, at, radius, 8)) {
    above = above || x > tolerance;
    below = below || x < -tolerance;
  }
  return above && below;
}

/// The signs of a grid cell's four samples (the cell from sample (i, j) to (i + 1, j + 1)), and
/// whether one is out of reach.
struct CellSigns {
  bool positive = false, negative = false, outOfReach = false;
};

CellSigns cellSigns(const std::vector<double>& f, int nu, int i, int j) {
  CellSigns s;
  for (int b = j; b <= j + 1; ++b)
    for (int a = i; a <= i + 1; ++a) {
      const double x = f[static_cast<std::size_t>(a + b * nu)];
      s.positive = s.positive || x > 0;
      s.negative = s.negative || x < 0;
      s.outOfReach = s.outOfReach || std::isnan(x);
    }
  return s;
}

/// How many times f changes sign, beyond `tolerance`, going round 32 points of the ellipse of
/// `radius` cells about `at` (values within the tolerance are passed over).
int signAlternations(const SampledPlane& sampled, Field field, const Mechanism& mechanism,
                     const Parametrisation& c, const Vec2& at, double radius, double tolerance) {
  int first = 0, last = 0, changes = 0;
  for (const double x : valuesAround(sampled, field, mechanism, c, at, radius, 32)) {
    const int sign = x > tolerance ? 1 : x < -tolerance ? -1 : 0;
    if (sign == 0) continue;
    if (first == 0) first = sign;
    if (last != 0 && sign != last) ++changes;
    last = sign;
  }
  return changes + (first != 0 && last != first);
}

/// The cell's four samples decide, but where one is out of reach: then f's signs beyond the
/// tolerance on circles of a tenth, a hundredth and a thousandth of a cell about it (for the
/// reach, also a tenth of a cell where none is).
ZeroKind kindOfZero(const SampledPlane& sampled, Field field, const Mechanism& mechanism,
                    const Parametrisation& c, const Vec2& at, double tolerance) {
  const Plane& p = sampled.plane;
  const std::vector<double>& f = sampled[field];
  const int nu = p.uCount(), nv = p.vCount();
  const int i =
      std::clamp(static_cast<int>(std::floor((at[0] - p.uRange[0]) / p.uSpacing())), 0, nu - 2);
  const int j =
      std::clamp(static_cast<int>(std::floor((at[1] - p.vRange[0]) / p.vSpacing())), 0, nv - 2);
  const CellSigns cell = cellSigns(f, nu, i, j);
  const bool positive = cell.positive, negative = cell.negative, outOfReach = cell.outOfReach;
  // Where a sample is out of reach marching squares draws nothing in the cell (contours.cpp
  // cuts its curves there): the circles decide.
  if (positive && negative && !outOfReach) return ZeroKind::OnDrawnCurve;
  // Curves that cross at a zero near the cell's corner may leave its samples of one sign (and
  // those on a curve along a grid line zero to rounding): where f changes sign four times or
  // more about the zero, a tenth of a cell away, and a cell at the nearest sample's corner has
  // both signs, it is where those drawn curves cross. (A circle about a zero on a loop smaller
  // than a cell meets the loop twice: it is a point. So, wrongly, does one about curves that
  // cross at less than some 11°, the circle's 32 points too sparse to see them apart.)
  if (!outOfReach) {
    const int a0 =
        std::clamp(static_cast<int>(std::lround((at[0] - p.uRange[0]) / p.uSpacing())), 1, nu - 2);
    const int b0 =
        std::clamp(static_cast<int>(std::lround((at[1] - p.vRange[0]) / p.vSpacing())), 1, nv - 2);
    bool cellOfBoth = false;
    for (int cb = b0 - 1; cb <= b0 && !cellOfBoth; ++cb)
      for (int ca = a0 - 1; ca <= a0 && !cellOfBoth; ++ca) {
        const CellSigns corner = cellSigns(f, nu, ca, cb);
        cellOfBoth = corner.positive && corner.negative && !corner.outOfReach;
      }
    if (cellOfBoth && signAlternations(sampled, field, mechanism, c, at, 0.1, tolerance) >= 4)
      return ZeroKind::OnDrawnCurve;
  }
  // The reach's zeros are the boundary of reach, drawn: one where it changes sign a tenth of a
  // cell about it is on that boundary, where two legs' boundaries meet in a corner thinner than
  // the cell.
  if (!outOfReach && field != Field::Reach) return ZeroKind::Touch;
  for (const double radius : {0.1, 0.01, 0.001}) {
    if (!outOfReach && radius < 0.1) break;
    if (changesSignAbout(sampled, field, mechanism, c, at, radius, tolerance))
      return outOfReach ? ZeroKind::BesideReach : ZeroKind::OnDrawnCurve;
  }
  return ZeroKind::Touch;
}

/// `zero` into `found` unless one is within a hundredth of a cell of it.
void addZero(std::vector<Vec2>& found, const Vec2& zero, const Vec2& cell) {
  const bool known = std::any_of(found.begin(), found.end(), [&](const Vec2& other) {
    return ((other - zero).array() / cell.array()).abs().maxCoeff() < 0.01;
  });
  if (!known) found.push_back(zero);
}

/// max |f| over the finite samples.
double largestMagnitude(const std::vector<double>& f) {
  double largest = 0;
  for (const double x : f)
    if (std::isfinite(x)) largest = std::max(largest, std::abs(x));
  return largest;
}

/// f at a point of the plane; outside the domain (the box, a rotation vector's disc), NaN, as out
/// of reach.
double valueAt(const Plane& p, Field field, const Mechanism& mechanism, const Parametrisation& c,
               const Vec2& uv) {
  if (uv[0] < p.uRange[0] || uv[0] > p.uRange[1] || uv[1] < p.vRange[0] || uv[1] > p.vRange[1] ||
      !p.contains(uv[0], uv[1]))
    return std::numeric_limits<double>::quiet_NaN();
  const std::array<double, kMaxDof> q = p.coordinates(uv[0], uv[1]);
  return evaluateField(field, mechanism, c, std::span<const double>(q.data(), p.coordinateCount));
}

/// |f| at a point of the plane; outside the domain or out of reach, `outside`.
double magnitudeAt(const Plane& p, Field field, const Mechanism& mechanism,
                   const Parametrisation& c, const Vec2& uv, double outside) {
  const double value = std::abs(valueAt(p, field, mechanism, c, uv));
  return std::isfinite(value) ? value : outside;
}

/// A zero the simplex found (|f| = `value` there), placed by Newton's method on ∇f = 0
/// (simplex.hpp) within a tenth of a cell of it: a smooth double zero to about 1e-10 of a cell,
/// where the simplex leaves it within √(1e-9) of the plane's scale. Where f has a cone there the
/// simplex's point stays. `value` becomes |f| at the point returned; `tolerance` is the search's
/// (1e-9 max |f|).
Vec2 placeZero(const Plane& p, Field field, const Mechanism& mechanism, const Parametrisation& c,
               const Vec2& found, double tolerance, double& value, int& evaluations) {
  const Vec2 cell(p.uSpacing(), p.vSpacing());
  // f beyond the plane's ranges too, for the stencils about a zero on its edge.
  const auto f = [&](const Vec2& uv) {
    const std::array<double, kMaxDof> q = p.coordinates(uv[0], uv[1]);
    return evaluateField(field, mechanism, c, std::span<const double>(q.data(), p.coordinateCount));
  };
  // An iterate onto the plane's box (within rounding of its edge), f there.
  const auto placed = [&](Vec2& uv) {
    uv[0] = std::clamp(uv[0], p.uRange[0], p.uRange[1]);
    uv[1] = std::clamp(uv[1], p.vRange[0], p.vRange[1]);
    return valueAt(p, field, mechanism, c, uv);
  };
  double signedValue = valueAt(p, field, mechanism, c, found);
  ++evaluations;
  if (!std::isfinite(signedValue)) return found;
  const Vec2 zero = newtonTouch(f, placed, found, signedValue, 1e-2 * cell, 0.1 * cell, tolerance,
                                signedValue, evaluations);
  value = std::abs(signedValue);
  return zero;
}

}  // namespace

std::vector<Vec2> touchZeros(const SampledPlane& sampled, Field field, const Mechanism& mechanism,
                             const Parametrisation& c, TouchZeroReport* report) {
  const Plane& p = sampled.plane;
  const std::vector<double>& f = sampled[field];
  const std::vector<double>& reach = sampled[Field::DetC];
  const int nu = p.uCount(), nv = p.vCount();
  const double largest = largestMagnitude(f);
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
      Vec2 best = simplexMinimum(magnitude, start, 0.5 * cell, r.tolerance, 1e-13 * cell,
                                 r.evaluations + 600, value, r.evaluations);
      if (!(value <= r.tolerance)) continue;
      best = placeZero(p, field, mechanism, c, best, r.tolerance, value, r.evaluations);
      // A search that wandered more than a cell and a half from its sample found no zero of its
      // own.
      if (((best - start).array() / cell.array()).abs().maxCoeff() > 1.5) continue;
      if (kindOfZero(sampled, field, mechanism, c, best, r.tolerance) != ZeroKind::Touch) continue;
      addZero(found, best, cell);
    }
  return found;
}

TouchCertificateReport certifyTouchZeros(const SampledPlane& sampled, Field field,
                                         const Mechanism& mechanism, const Parametrisation& c,
                                         std::vector<Vec2>& points, double tolerance) {
  const Plane& p = sampled.plane;
  TouchCertificateReport r;
  PlaneCertificate certificate = certifyPlane(p, field, mechanism, c);
  r.bounded = certificate.bounded;
  r.complete = certificate.complete;
  r.boxes = certificate.boxes;
  r.finest = 2 * certificate.finest;
  if (!certificate.bounded || !certificate.complete) return r;
  const Vec2 cell(p.uSpacing(), p.vSpacing());
  const std::vector<double>& f = sampled[field];
  const double largest = largestMagnitude(f);
  const auto magnitude = [&](const Vec2& uv) {
    return magnitudeAt(p, field, mechanism, c, uv, 2 * largest);
  };
  // Sets of the boxes beside the boundary of reach apart from the others', so that a band along
  // the boundary joins no sets far apart. (The reach's boxes are all beside it, its zeros being
  // that boundary: they are the others.)
  PlaneCertificate besides = certificate, others = certificate;
  besides.undecided.clear();
  others.undecided.clear();
  for (const PlaneBox& box : certificate.undecided)
    (box.nearReach && field != Field::Reach ? besides : others).undecided.push_back(box);
  int evaluations = 0;
  for (const bool beside : {false, true}) {
    const std::vector<PlaneBox>& boxes = (beside ? besides : others).undecided;
    for (const std::vector<int>& set : undecidedClusters(beside ? besides : others, p)) {
      ++r.sets;
      Vec2 start = boxes[static_cast<std::size_t>(set[0])].centre, low = start, high = start;
      double least = magnitude(start);
      for (const int k : set) {
        const Vec2& centre = boxes[static_cast<std::size_t>(k)].centre;
        low = low.cwiseMin(centre);
        high = high.cwiseMax(centre);
        if (const double value = magnitude(centre); value < least) {
          least = value;
          start = centre;
        }
      }
      // Beside the boundary of reach a point or a zero accounts for a set no more than a grid
      // cell across, when it is within two boxes of one of the set's boxes (a band along the
      // boundary is not accounted for by one zero); elsewhere for a set when it is within two boxes
      // of the set's bounding box (along curves that nearly cross, where the bounds are loose, a
      // set runs on for several cells: one zero on them accounts for it, which the docs say).
      const bool small =
          !beside || ((high - low + 2 * certificate.finest).array() <= cell.array()).all();
      const auto near = [&](const Vec2& z) {
        if (!beside)  // the boxes' edges are a half-width beyond their centres
          return ((z - low).array() >= -5 * certificate.finest.array()).all() &&
                 ((z - high).array() <= 5 * certificate.finest.array()).all();
        return std::any_of(set.begin(), set.end(), [&](int k) {
          const Vec2& centre = boxes[static_cast<std::size_t>(k)].centre;
          return ((z - centre).array().abs() <= 5 * certificate.finest.array()).all();
        });
      };
      ZeroKind kind = ZeroKind::Touch;
      bool cutByReach = false;  // the zero found is an ordinary one in a cell the boundary cuts
      bool accounted = small && std::any_of(points.begin(), points.end(), near);
      if (small && !accounted) {
        // From the box of least |f|, the simplex over the set and two boxes about it.
        double value = 0;
        const Vec2 size = (0.5 * (high - low)).cwiseMax(certificate.finest);
        Vec2 best = simplexMinimum(magnitude, start, size, tolerance, 1e-13 * cell,
                                   evaluations + 600, value, evaluations);
        if (value <= tolerance)
          best = placeZero(p, field, mechanism, c, best, tolerance, value, evaluations);
        if (value <= tolerance && near(best)) {
          kind = kindOfZero(sampled, field, mechanism, c, best, tolerance);
          if (kind == ZeroKind::Touch) {  // one the candidates missed
            addZero(points, best, cell);
            ++r.foundBySets;
          } else if (kind == ZeroKind::OnDrawnCurve) {  // curves crossing: their gradient is zero
            ++r.onDrawnCurves;
          }
          accounted = kind != ZeroKind::BesideReach;
          cutByReach = kind == ZeroKind::BesideReach;
        }
      }
      if (accounted) continue;
      if (beside || cutByReach) {
        // The band: within 16 turns (MotionBound::spread, h_u + h_v) of the boundary. A set apart
        // from the band whose zero is in a cell the boundary of reach cuts (where a
        // curve of det D_ω = 0 ends on it) is beside the boundary too, within a cell and its own
        // extent of it.
        ++r.besideReach;
        r.besideReachWithin =
            std::max(r.besideReachWithin, beside ? kBesideReachTurns * certificate.finest.sum()
                                                 : cell.maxCoeff() + (high - low).maxCoeff());
      } else if (r.unexplained++ == 0) {
        r.firstUnexplained = start;
        r.leastUnexplained = least;
      }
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
