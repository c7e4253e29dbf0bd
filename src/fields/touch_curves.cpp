/// @file touch_curves.cpp
#include "fields/touch_curves.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <span>
#include <unordered_map>

#include "fields/parallel.hpp"
#include "fields/simplex.hpp"
#include "fields/touch_certificate.hpp"
#include "fields/touch_zeros.hpp"

namespace loci {
namespace {

/// The volume's certificate: its finest boxes' sides (of the ranges), its work limit, and how far
/// (in those boxes) from a curve found its boxes left are that curve's (certifyTouchCurves).
constexpr double kVolumeFinest = 1e-3;
constexpr long kVolumeWorkLimit = 4'000'000;
/// The Agile Eye's tubes reach 11 boxes from its curves over ZYX angles and 32 beside tilt and
/// torsion's face θ = 180°, where the chart degenerates: 40 leaves room.
constexpr double kTubeBoxes = 40;
/// How far from a zero where f changes sign its set's boxes are its (a quarter of a tube's).
constexpr double kSurfaceBoxes = 10;
constexpr int kMostVertices = 200000;  // a trace's, a guard against a search that never ends
constexpr double kLeastStep = 1e-4;    // cells: a trace ends where it cannot go on by this much

/// The volume's grid in cell units: x_a = (q_a − lo_a) / spacing_a, so that a step of 1 is a
/// cell along every axis whatever its unit.
struct Cells {
  Vec3 lo, spacing, top;  // top: count − 1 along each axis
  explicit Cells(const Volume& v) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = v.ranges[a][0];
      spacing[a] = v.spacing(a);
      top[a] = v.count(a) - 1;
    }
  }
  Vec3 q(const Vec3& x) const { return lo + x.cwiseProduct(spacing); }
  Vec3 x(const Vec3& q) const { return (q - lo).cwiseQuotient(spacing); }
};

/// A key for the cell a point lies in.
long long cellKey(const Vec3& x) {
  const auto c = [](double v) { return static_cast<long long>(std::floor(v)) + 4096; };
  return (c(x[0]) * 8192 + c(x[1])) * 8192 + c(x[2]);
}

/// Two unit vectors across `d` (a unit vector), with d a right-handed frame.
std::array<Vec3, 2> across(const Vec3& d) {
  int least = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(d[a]) < std::abs(d[least])) least = a;
  const Vec3 e1 = d.cross(Vec3::Unit(least)).normalized();
  return {e1, d.cross(e1)};
}

double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length = ab.squaredNorm();
  const double t = length > 0 ? std::clamp((p - a).dot(ab) / length, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

/// The search over one volume: the field's magnitude in cell units, and the traces.
class Tracer {
 public:
  Tracer(const SampledVolume& sampled, Field field, const Mechanism& mechanism,
         const Parametrisation& c, double largest, double chordTolerance)
      : volume_(sampled.volume),
        cells_(sampled.volume),
        field_(field),
        mechanism_(mechanism),
        c_(c),
        largest_(largest),
        tolerance_(1e-9 * largest),
        chord_(chordTolerance) {}

  int evaluations() const { return evaluations_; }

  Vec3 intoBox(const Vec3& x) const { return x.cwiseMax(Vec3::Zero()).cwiseMin(cells_.top); }

  /// f at cell point x; outside the domain, NaN, as out of reach.
  double value(const Vec3& x) const {
    ++evaluations_;
    // Within a millionth of a cell of the box, the point on it: a curve along a face of the box
    // must not be lost to rounding.
    constexpr double slack = 1e-6;
    for (int a = 0; a < 3; ++a)
      if (x[a] < -slack || x[a] > cells_.top[a] + slack)
        return std::numeric_limits<double>::quiet_NaN();
    const Vec3 q = cells_.q(intoBox(x));
    if (!volume_.contains(q) && !onSphere(q)) return std::numeric_limits<double>::quiet_NaN();
    const std::array<double, kMaxDof> all = volume_.coordinates(q);
    return evaluateField(field_, mechanism_, c_,
                         std::span<const double>(all.data(), volume_.coordinateCount));
  }

  /// f at cell point x, inside the domain or beyond it.
  double valueBeyond(const Vec3& x) const {
    ++evaluations_;
    const std::array<double, kMaxDof> all = volume_.coordinates(cells_.q(x));
    return evaluateField(field_, mechanism_, c_,
                         std::span<const double>(all.data(), volume_.coordinateCount));
  }

  /// |f| at cell point x; outside the domain or where f is not a number, more than anywhere.
  double magnitude(const Vec3& x) const {
    const double v = std::abs(value(x));
    return std::isfinite(v) ? v : 2 * largest_;
  }

  /// The least |f| over the chart (s, t) ↦ chart(s, t) about (0, 0), from a triangle of sides
  /// `size`; whether it is a zero, and the point in `at`. A zero that is to be a vertex (`place`)
  /// is placed by Newton's method on ∇f = 0 within a tenth of a cell (simplex.hpp: a double zero
  /// to about 1e-10 of a cell, where the simplex leaves it within √(1e-9) of the scale).
  template <typename Chart>
  bool zeroOn(const Chart& chart, double size, Vec3& at, bool place = false) const {
    double least = 0;
    int evaluations = 0;
    Vec2 best =
        simplexMinimum([&](const Vec2& st) { return magnitude(chart(st[0], st[1])); }, Vec2::Zero(),
                       Vec2(size, size), tolerance_, Vec2(1e-14, 1e-14), 800, least, evaluations);
    if (place && least <= tolerance_) best = placed(chart, best);
    at = intoBox(chart(best[0], best[1]));
    return least <= tolerance_;
  }

  /// A zero x, placed by Newton's method on ∇f = 0 in the plane through it across `d`.
  void placeAcross(Vec3& x, const Vec3& d) const {
    const std::array<Vec3, 2> e = across(d);
    const Vec3 from = x;
    const auto chart = [&](double s, double t) { return Vec3(from + s * e[0] + t * e[1]); };
    const Vec2 st = placed(chart, Vec2::Zero());
    x = intoBox(chart(st[0], st[1]));
  }

  /// The zero at `st` of the chart, placed by Newton's method on ∇f = 0 within a tenth of a cell:
  /// f beyond the domain too, for the stencils about a zero on its boundary, an iterate taken
  /// where it is in the domain (to a millionth of a cell).
  template <typename Chart>
  Vec2 placed(const Chart& chart, const Vec2& st) const {
    double value = this->value(chart(st[0], st[1]));
    if (!std::isfinite(value)) return st;
    int evaluations = 0;
    return newtonTouch([&](const Vec2& y) { return valueBeyond(chart(y[0], y[1])); },
                       [&](Vec2& y) { return this->value(chart(y[0], y[1])); }, st, value,
                       Vec2(1e-2, 1e-2), Vec2(0.1, 0.1), tolerance_, value, evaluations);
  }

  /// The zero nearest `p` in the plane through it across `d` (placed, as zeroOn says).
  bool zeroAcross(const Vec3& p, const Vec3& d, double size, Vec3& at, bool place = false) const {
    const std::array<Vec3, 2> e = across(d);
    return zeroOn([&](double s, double t) { return Vec3(p + s * e[0] + t * e[1]); }, size, at,
                  place);
  }

  /// The curve through `seed` followed along `direction` (cell units) to its end, its chords
  /// within `stray` of it (strayAt): its points after the seed; `closed` when it came back to the
  /// seed, `onSurface` when it ended where the zeros make a surface. A chord may stray from its
  /// curve by the tolerance asked, or by what the zeros' own places are uncertain by where that is
  /// more (a double zero's, |f| ~ d², is found to √(1e-9) of a cell's scale): this, for the curve
  /// through `seed` along `direction`.
  double strayAt(const Vec3& seed, const Vec3& direction) const {
    return std::max(chord_, 4 * uncertainty(seed, direction));
  }

  std::vector<Vec3> follow(const Vec3& seed, Vec3 direction, double stray, bool& closed,
                           bool& onSurface) const {
    std::vector<Vec3> points;
    closed = false;
    onSurface = false;
    Vec3 last = seed;
    double step = 0.25;
    while (points.size() < kMostVertices && step >= kLeastStep) {
      Vec3 predicted = last + step * direction;
      // Leaving the domain: the last point is where the curve meets its boundary. (A curve along
      // a face of the box, or on the ball's sphere, stays on it to rounding: it goes on.)
      int through = 0;
      const double room =
          leaves(predicted, std::max(1e-6, stray)) ? roomAlong(last, direction, through) : step;
      if (room < step) {
        if (room < 1e-9) break;
        Vec3 end;
        if (zeroOnBoundary(last + room * direction, through, 0.1 * room, end) &&
            (end - (last + room * direction)).norm() <= 0.5 * room &&
            strays(seed, points, end) <= stray) {
          points.push_back(end);
          break;
        }
        step = 0.5 * room;  // nearer the boundary first
        continue;
      }
      Vec3 next;
      if (!zeroAcross(predicted, direction, 0.1 * step, next) ||
          (next - predicted).norm() > 0.5 * step) {
        step *= 0.5;
        continue;
      }
      double sagitta = strays(seed, points, next);
      if (!(sagitta <= stray)) {
        step *= 0.5;
        continue;
      }
      // Placed, it must still pass both tests (it moves by about √1e-9 of a cell at a double
      // zero, nothing at a cone).
      placeAcross(next, direction);
      sagitta = strays(seed, points, next);
      if ((next - predicted).norm() > 0.5 * step || !(sagitta <= stray)) {
        step *= 0.5;
        continue;
      }
      const Vec3 chord = next - last;
      direction = chord.normalized();
      // Every eighth point: is the zero alone across the curve? Where the zeros make a surface
      // the trace would wander in it; it ends at the last point that was alone.
      if (points.size() % 8 == 7 && !aloneAcross(next, direction)) {
        points.resize(points.size() - std::min<std::size_t>(points.size(), 7));
        onSurface = true;
        break;
      }
      // On a face of the box to within the zeros' uncertainty: on it (a curve along a face),
      // where it is a zero there too.
      Vec3 onFace = next;
      for (int a = 0; a < 3; ++a) {
        if (std::abs(onFace[a]) <= stray) onFace[a] = 0;
        if (std::abs(onFace[a] - cells_.top[a]) <= stray) onFace[a] = cells_.top[a];
      }
      if (onFace != next && magnitude(onFace) <= tolerance_) next = onFace;
      direction = (next - last).normalized();
      points.push_back(next);
      last = next;
      if (sagitta < 0.1 * stray) step = std::min(1.5 * step, 1.0);
      // Back at the seed: a closed curve.
      if (points.size() >= 4 && (seed - last).norm() <= step && (seed - last).dot(direction) > 0) {
        closed = true;
        break;
      }
    }
    return points;
  }

  /// Whether the signed field takes both signs beyond the tolerance a tenth of a cell from x,
  /// along the axes and the cube's diagonals, within the domain.
  bool signChangesAround(const Vec3& x) const {
    bool above = false, below = false;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const int n = std::abs(dx) + std::abs(dy) + std::abs(dz);
          if (n != 1 && n != 3) continue;
          const Vec3 y = x + 0.1 * Vec3(dx, dy, dz).normalized();
          if (leaves(y)) continue;
          const Vec3 q = cells_.q(intoBox(y));
          const std::array<double, kMaxDof> all = volume_.coordinates(q);
          const double f = evaluateField(
              field_, mechanism_, c_, std::span<const double>(all.data(), volume_.coordinateCount));
          ++evaluations_;
          above = above || f > tolerance_;
          below = below || f < -tolerance_;
        }
    return above && below;
  }

  /// How far (cells) from the zero at x, across the curve along `d`, |f| stays within the
  /// tolerance: the uncertainty of its place. From |f| a tenth and a twentieth of a cell away,
  /// f ~ s^p with p between 1 (a cone) and 2 (a double zero).
  double uncertainty(const Vec3& x, const Vec3& d) const {
    double most = 0;
    const std::array<Vec3, 2> e2 = across(d);
    for (const Vec3& e : {e2[0], e2[1], Vec3(-e2[0]), Vec3(-e2[1])}) {  // one may leave the box
      const double far = magnitude(x + 0.1 * e), near = magnitude(x + 0.05 * e);
      if (!(far > tolerance_ && near > 0) || far >= 2 * largest_) continue;
      const double p = std::clamp(std::log2(far / near), 1.0, 2.0);
      most = std::max(most, 0.1 * std::pow(tolerance_ / far, 1 / p));
    }
    return most;
  }

  /// How far the chord from the trace's last point (`points`' last, or `seed`) to `next` strays
  /// from the curve: its sagitta κ |chord|² / 8 on the circle through the point before, the last
  /// and `next`; at the first step, its midpoint's distance to the nearest zero across it
  /// (infinite where there is none).
  double strays(const Vec3& seed, const std::vector<Vec3>& points, const Vec3& next) const {
    const Vec3 last = points.empty() ? seed : points.back();
    const Vec3 chord = next - last;
    if (points.empty()) {
      const Vec3 middle = last + 0.5 * chord;
      Vec3 onCurve;
      if (!zeroAcross(middle, chord.normalized(), 0.1 * chord.norm(), onCurve)) return 1e300;
      return (onCurve - middle).norm();
    }
    const Vec3 before = points.size() >= 2 ? points[points.size() - 2] : seed;
    const Vec3 a = last - before, across = next - before;
    const double curvature = 2 * a.cross(chord).norm() / (a.norm() * chord.norm() * across.norm());
    return curvature * chord.squaredNorm() / 8;
  }

  /// Whether the zero at x is on a curve of zeros along `d` rather than on a surface of them. A
  /// surface meets the plane across `d` through x in a line of zeros: a search from a tenth of a
  /// cell away, along one of the two directions across, ends a twentieth of a cell or more from x.
  /// So does one where another curve crosses this one at right angles; but a third of a cell
  /// along `d` that curve is gone and a surface is not: both planes must have a line.
  bool aloneAcross(const Vec3& x, const Vec3& d) const {
    const auto lineThrough = [&](const Vec3& y) {
      for (const Vec3& away : across(d)) {
        Vec3 at;
        if (zeroAcross(y + 0.1 * away, d, 0.02, at) && (at - y).norm() > 0.05) return true;
      }
      return false;
    };
    if (!lineThrough(x)) return true;
    Vec3 further;
    return !zeroAcross(x + 0.3 * d, d, 0.03, further) || !lineThrough(further);
  }

  /// The direction of the curve through `seed`, found in the plane a quarter cell across an axis
  /// from it: first `axis`, the seed's plane's, then the others (a curve at a small angle to one
  /// axis's planes meets the next one far off); false where no zero is near in any (a point
  /// alone).
  bool directionAt(const Vec3& seed, int axis, Vec3& direction) const {
    for (int turn = 0; turn < 3; ++turn) {
      const int across = (axis + turn) % 3;
      Vec3 offset = seed;
      offset[across] += offset[across] + 0.25 <= cells_.top[across] ? 0.25 : -0.25;
      const int a = across == 0 ? 1 : 0, b = across == 2 ? 1 : 2;
      Vec3 next;
      const bool found = zeroOn(
          [&](double s, double t) {
            Vec3 x = offset;
            x[a] += s;
            x[b] += t;
            return x;
          },
          0.05, next);
      if (found && (next - offset).norm() <= 0.5) {
        direction = (next - seed).normalized();
        return true;
      }
    }
    return false;
  }

 private:
  bool onSphere(const Vec3& q) const {
    const double r = volume_.ballRadiusDeg;
    return r > 0 && std::abs(q.norm() - r) <= 1e-12 * r;
  }

  /// Whether x is out of the domain by more than `slack` (cells).
  bool leaves(const Vec3& x, double slack = 1e-6) const {
    for (int a = 0; a < 3; ++a)
      if (x[a] < -slack || x[a] > cells_.top[a] + slack) return true;
    const double r = volume_.ballRadiusDeg;
    return r > 0 && cells_.q(x).norm() > r + slack * cells_.spacing.minCoeff();
  }

  /// How far (cell units) one may go from x along d before leaving the box or the ball, and
  /// through which: an axis whose face it crosses, or 3 for the sphere. Axes d barely moves along
  /// (a curve along their face) are not left.
  double roomAlong(const Vec3& x, const Vec3& d, int& through) const {
    double room = 1e300;
    through = 0;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(d[a]) < 1e-6) continue;
      const double to = d[a] > 0 ? (cells_.top[a] - x[a]) / d[a] : -x[a] / d[a];
      if (to < room) room = to, through = a;
    }
    if (const double r = volume_.ballRadiusDeg; r > 0) {
      // |q + λ e|² = r² with q and e in degrees: the positive root.
      const Vec3 q = cells_.q(x), e = d.cwiseProduct(cells_.spacing);
      const double b = q.dot(e), cc = q.squaredNorm() - r * r, a2 = e.squaredNorm();
      const double disc = b * b - a2 * cc;
      if (const double to = std::max(0.0, (-b + std::sqrt(std::max(0.0, disc))) / a2); to < room)
        room = to, through = 3;
    }
    return std::max(0.0, room);
  }

  /// The zero nearest x on the boundary `through` (as roomAlong says it): the box's face (the
  /// plane of the other two axes) or the ball's sphere (its tangent plane carried onto it).
  bool zeroOnBoundary(const Vec3& x, int through, double size, Vec3& at) const {
    if (through < 3) {
      const int a = through == 0 ? 1 : 0, b = through == 2 ? 1 : 2;
      return zeroOn(
          [&](double s, double t) {
            Vec3 y = x;
            y[a] += s;
            y[b] += t;
            return y;
          },
          size, at, true);
    }
    const double r = volume_.ballRadiusDeg;
    const Vec3 q = cells_.q(x);
    const std::array<Vec3, 2> e = across(q.normalized());
    return zeroOn(
        [&](double s, double t) {
          const Vec3 tangent = q + (s * e[0] + t * e[1]).cwiseProduct(cells_.spacing);
          return cells_.x(r * tangent.normalized());
        },
        size, at, true);
  }

  const Volume& volume_;
  Cells cells_;
  Field field_;
  const Mechanism& mechanism_;
  const Parametrisation& c_;
  double largest_, tolerance_, chord_;
  mutable int evaluations_ = 0;
};

/// The values of `field` on the volume's plane across `axis` at index k, as a sampled plane
/// (with det C's, where the mechanism has them).
/// (into `s`, whose buffers are reused from one plane to the next).
void sliceOf(const SampledVolume& sampled, Field field, int axis, int k, SampledPlane& s) {
  const Volume& v = sampled.volume;
  s.plane = v.sliceAcross(axis, k);
  const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
  const std::array<int, 3> n{v.count(0), v.count(1), v.count(2)};
  for (Field f : {field, Field::DetC}) {
    const std::vector<double>& from = sampled[f];
    if (from.empty()) continue;
    std::vector<double>& to = s.values[static_cast<std::size_t>(f)];
    to.resize(static_cast<std::size_t>(n[a]) * n[b]);
    for (int j = 0; j < n[b]; ++j)
      for (int i = 0; i < n[a]; ++i) {
        std::array<int, 3> at{};
        at[axis] = k;
        at[a] = i;
        at[b] = j;
        to[static_cast<std::size_t>(i + j * n[a])] = from[static_cast<std::size_t>(
            at[0] + n[0] * (at[1] + static_cast<std::size_t>(n[1]) * at[2]))];
      }
  }
}

}  // namespace

TouchCurves touchCurves(const SampledVolume& sampled, Field field, const Mechanism& mechanism,
                        const Parametrisation& c, double chordTolerance, TouchCurveReport* report) {
  const Volume& v = sampled.volume;
  double largest = 0;
  for (const double x : sampled[field])
    if (std::isfinite(x)) largest = std::max(largest, std::abs(x));
  TouchCurveReport local;
  TouchCurveReport& r = report ? *report : local;
  r = {};
  r.tolerance = 1e-9 * largest;
  const Cells cells(v);
  r.chordTolerance = chordTolerance * cells.spacing.minCoeff();
  TouchCurves found;
  if (!(largest > 0)) return found;

  // The seeds: every plane across each axis, searched on its own (both cores), kept in order.
  struct Seed {
    Vec3 x;    // cell units
    int axis;  // of the plane it was found in
  };
  std::vector<std::array<int, 2>> planes;
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k < v.count(axis); ++k) planes.push_back({axis, k});
  std::vector<std::vector<Seed>> perPlane(planes.size());
  const auto slices = [&](int begin, int end) {
    SampledPlane slice;
    for (int n = begin; n < end; ++n) {
      const auto [axis, k] = planes[static_cast<std::size_t>(n)];
      const int planeAxis = axis;
      sliceOf(sampled, field, axis, k, slice);
      TouchZeroReport plane;
      const std::vector<Vec2> points = touchZeros(slice, field, mechanism, c, &plane);
      if (points.empty()) continue;
      // Every point a seed: where a curve lies in this plane, its points here are a line.
      const int a = planeAxis == 0 ? 1 : 0, b = planeAxis == 2 ? 1 : 2;
      for (const Vec2& uv : points) {
        Vec3 q;
        q[planeAxis] = v.coordinate(planeAxis, k);
        q[a] = uv[0];
        q[b] = uv[1];
        perPlane[static_cast<std::size_t>(n)].push_back({cells.x(q), planeAxis});
      }
    }
  };
  inParallel(static_cast<int>(planes.size()), slices);
  std::vector<Seed> seeds;
  std::unordered_map<long long, std::vector<std::size_t>> seedCells;
  for (std::size_t n = 0; n < planes.size(); ++n) {
    for (const Seed& s : perPlane[n]) {
      // One where the planes of two axes meet it at the same point.
      bool known = false;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz)
            if (const auto it = seedCells.find(cellKey(s.x + Vec3(dx, dy, dz)));
                it != seedCells.end())
              for (std::size_t other : it->second)
                known = known || (seeds[other].x - s.x).norm() < 0.01;
      if (known) continue;
      seedCells[cellKey(s.x)].push_back(seeds.size());
      seeds.push_back(s);
    }
  }
  r.seeds = static_cast<int>(seeds.size());

  // The traces, from each seed no curve has passed through yet.
  const Tracer tracer(sampled, field, mechanism, c, largest, chordTolerance);
  std::vector<bool> covered(seeds.size(), false);
  const auto cover = [&](const std::vector<Vec3>& curve, double within) {
    // Seeds within a hundredth of a cell of one of its pieces (or what its zeros' places are
    // uncertain by): each piece is shorter than a cell, so such a seed is in a cell next to one
    // of its ends.
    for (std::size_t m = 0; m + 1 < curve.size(); ++m)
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const auto it = seedCells.find(cellKey(curve[m] + Vec3(dx, dy, dz)));
            if (it == seedCells.end()) continue;
            for (std::size_t s : it->second)
              if (!covered[s] && segmentDistance(seeds[s].x, curve[m], curve[m + 1]) < within)
                covered[s] = true;
          }
  };
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    if (covered[s]) continue;
    covered[s] = true;
    // A seed where f changes sign within a tenth of a cell in the volume (a plane's search near
    // the box's faces can miss it) is on an ordinary surface, which marching cubes draws.
    if (tracer.signChangesAround(seeds[s].x)) continue;
    Vec3 direction;
    if (!tracer.directionAt(seeds[s].x, seeds[s].axis, direction)) {
      found.points.push_back(cells.q(seeds[s].x));
      continue;
    }
    if (!tracer.aloneAcross(seeds[s].x, direction)) {  // on a surface of zeros
      ++r.surfaceSeeds;
      continue;
    }
    bool closed = false, onSurface = false, backOnSurface = false;
    const double stray = tracer.strayAt(seeds[s].x, direction);
    std::vector<Vec3> ahead = tracer.follow(seeds[s].x, direction, stray, closed, onSurface);
    std::vector<Vec3> curve;
    if (!closed) {
      const std::vector<Vec3> behind =
          tracer.follow(seeds[s].x, -direction, stray, closed, backOnSurface);
      curve.assign(behind.rbegin(), behind.rend());
      closed = false;
    }
    if (onSurface || backOnSurface) ++r.surfaceSeeds;
    curve.push_back(seeds[s].x);
    curve.insert(curve.end(), ahead.begin(), ahead.end());
    if (closed) curve.push_back(seeds[s].x);
    if (curve.size() < 2) {
      found.points.push_back(cells.q(seeds[s].x));
      continue;
    }
    cover(curve, std::max(0.01, 2 * stray));
    for (Vec3& x : curve) x = cells.q(x);
    found.curves.push_back(std::move(curve));
  }
  // A seed near where curves cross may find no direction of its own: a point alone within a
  // cell of a curve is of it.
  std::erase_if(found.points, [&](const Vec3& q) {
    const Vec3 x = cells.x(q);
    for (const std::vector<Vec3>& curve : found.curves)
      for (std::size_t m = 0; m + 1 < curve.size(); ++m)
        if (segmentDistance(x, cells.x(curve[m]), cells.x(curve[m + 1])) < 1) return true;
    return false;
  });
  r.evaluations = tracer.evaluations();
  return found;
}

namespace {

/// Whether the segment from a to b meets the box [low, high] (the slabs' method).
bool segmentMeetsBox(const Vec3& a, const Vec3& b, const Vec3& low, const Vec3& high) {
  double enter = 0, leave = 1;
  for (int k = 0; k < 3; ++k) {
    const double d = b[k] - a[k];
    if (d == 0) {
      if (a[k] < low[k] || a[k] > high[k]) return false;
      continue;
    }
    double t0 = (low[k] - a[k]) / d, t1 = (high[k] - a[k]) / d;
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    if (enter > leave) return false;
  }
  return true;
}

/// Boxes of the volume's certificate within kTubeBoxes of a curve or point found (in the finest
/// boxes' sides along each axis), by a hash of the pieces on a grid of that size.
class Tubes {
 public:
  Tubes(const TouchCurves& found, const Vec3& side) : unit_(side) {
    for (const std::vector<Vec3>& curve : found.curves)
      for (std::size_t m = 0; m + 1 < curve.size(); ++m)
        add(scaled(curve[m]), scaled(curve[m + 1]));
    for (const Vec3& p : found.points) add(scaled(p), scaled(p));
  }
  bool near(const Vec3& q) const {
    const Vec3 x = scaled(q);
    const auto it = cells_.find(key(x));
    if (it == cells_.end()) return false;
    return std::any_of(it->second.begin(), it->second.end(), [&](const std::size_t k) {
      return segmentDistance(x, pieces_[k][0], pieces_[k][1]) <= kTubeBoxes;
    });
  }

 private:
  Vec3 scaled(const Vec3& q) const { return q.cwiseQuotient(unit_); }
  static long long key(const Vec3& x) { return cellKey(x / kTubeBoxes); }
  void add(const Vec3& a, const Vec3& b) {
    pieces_.push_back({a, b});
    // Every grid cell (kTubeBoxes a side) that the piece's box widened by kTubeBoxes meets.
    const Vec3 low = (a.cwiseMin(b).array() - kTubeBoxes).matrix() / kTubeBoxes;
    const Vec3 high = (a.cwiseMax(b).array() + kTubeBoxes).matrix() / kTubeBoxes;
    for (double i = std::floor(low[0]); i <= high[0]; ++i)
      for (double j = std::floor(low[1]); j <= high[1]; ++j)
        for (double k = std::floor(low[2]); k <= high[2]; ++k)
          cells_[cellKey(Vec3(i, j, k))].push_back(pieces_.size() - 1);
  }
  Vec3 unit_;
  std::vector<std::array<Vec3, 2>> pieces_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

}  // namespace

TouchCurveCertificate certifyTouchCurves(const SampledVolume& sampled, Field field,
                                         const Mechanism& mechanism, const Parametrisation& c,
                                         TouchCurves& found) {
  const Volume& v = sampled.volume;
  TouchCurveCertificate r;
  const VolumeCertificate certificate =
      certifyVolume(v, field, mechanism, c, kVolumeFinest, kVolumeWorkLimit);
  r.bounded = certificate.bounded;
  r.complete = certificate.complete;
  r.boxes = certificate.boxes;
  r.finest = 2 * certificate.finest;
  if (!certificate.bounded || !certificate.complete) return r;
  double largest = 0;
  for (const double x : sampled[field])
    if (std::isfinite(x)) largest = std::max(largest, std::abs(x));
  if (!(largest > 0)) return r;
  const double tolerance = 1e-9 * largest;
  const Cells cells(v);
  const Tracer tracer(sampled, field, mechanism, c, largest, 1e-5);
  // (certifyVolume's bounds, det Q's series and the reach's, leave no box beside the boundary of
  // reach.)
  const std::vector<VolumeBox>& boxes = certificate.undecided;
  const Vec3 side = 2 * certificate.finest;
  const Vec3 widen = 5 * certificate.finest;  // two boxes beyond a box's centre's half-width
  const Tubes tubes(found, side);
  const auto within = [&](const Vec3& a, const Vec3& b, double count) {
    return (a - b).cwiseQuotient(side).norm() <= count;
  };
  for (const std::vector<int>& set : undecidedClusters(certificate, v)) {
    ++r.sets;
    Vec3 low = boxes[static_cast<std::size_t>(set[0])].centre, high = low;
    for (const int k : set) {
      low = low.cwiseMin(boxes[static_cast<std::size_t>(k)].centre);
      high = high.cwiseMax(boxes[static_cast<std::size_t>(k)].centre);
    }
    const auto inWidened = [&](const Vec3& z) {
      return (z.array() >= (low - widen).array()).all() &&
             (z.array() <= (high + widen).array()).all();
    };
    // By the curves and points found: one within two boxes of the set's bounding box, and every
    // box of the set within kTubeBoxes of one (a tube about them); a curve not found makes a
    // tube of its own farther off, which a point does not account for.
    bool near = std::any_of(found.points.begin(), found.points.end(), inWidened);
    for (std::size_t n = 0; !near && n < found.curves.size(); ++n) {
      const std::vector<Vec3>& curve = found.curves[n];
      for (std::size_t m = 0; !near && m + 1 < curve.size(); ++m)
        near = segmentMeetsBox(curve[m], curve[m + 1], low - widen, high + widen);
    }
    std::vector<int> left = set;
    if (near)
      std::erase_if(left,
                    [&](int k) { return tubes.near(boxes[static_cast<std::size_t>(k)].centre); });
    // Else, or for the boxes left, by zeros the simplex over the volume finds from the box of
    // least |f| of those left (over the set and two boxes about it, in cells), each within two
    // boxes of the set. One where f changes sign (a surface drawn: sheets passing near each
    // other, a cone of the surface) accounts for the boxes within kSurfaceBoxes of it, and up to
    // 64 may share a set (near a chart's degenerate edge, tilt and torsion's θ = 180°, a set runs
    // along it); one where f touches zero is added as a point alone, and accounts for a set
    // alone, every box within kTubeBoxes of it.
    const Vec3 size =
        (0.5 * (high - low)).cwiseMax(certificate.finest).cwiseQuotient(cells.spacing);
    // Once a search from the set's size meets no zero among the boxes left (it slid along the
    // surface to one beside them), the next start from a box's own size.
    const Vec3 boxSize = (2 * certificate.finest).cwiseQuotient(cells.spacing);
    bool local = false, failed = false;
    int zeros = 0;  // found from the set and accepted
    for (int search = 0; search < 64 && !left.empty() && !failed; ++search) {
      Vec3 from = boxes[static_cast<std::size_t>(left[0])].centre;
      double fromValue = tracer.magnitude(cells.x(from));
      for (const int k : left)
        if (const Vec3& centre = boxes[static_cast<std::size_t>(k)].centre;
            tracer.magnitude(cells.x(centre)) < fromValue) {
          from = centre;
          fromValue = tracer.magnitude(cells.x(centre));
        }
      double value = 0;
      int evaluations = 0;
      const Vec3 best = cells.q(simplexMinimumOf<3>(
          [&](const Vec3& x) { return tracer.magnitude(x); }, cells.x(from), local ? boxSize : size,
          tolerance, Vec3::Constant(1e-13), 900, value, evaluations));
      if (!(value <= tolerance) || !inWidened(best)) {
        if (local) break;
        local = true;
        continue;
      }
      if (tracer.signChangesAround(cells.x(best))) {
        ++r.onDrawnSurfaces;
        const std::size_t before = left.size();
        std::erase_if(left, [&](int k) {
          return within(boxes[static_cast<std::size_t>(k)].centre, best, kSurfaceBoxes);
        });
        if (left.size() == before) {  // the zero is beside the boxes left, not among them
          failed = local;
          local = true;
        } else {
          ++zeros;
        }
      } else {
        found.points.push_back(best);
        ++r.foundBySets;
        failed = near || zeros > 0 || !std::all_of(left.begin(), left.end(), [&](int k) {
                   return within(boxes[static_cast<std::size_t>(k)].centre, best, kTubeBoxes);
                 });
        if (!failed) left.clear();
      }
    }
    if (!left.empty() && r.unexplained++ == 0)
      r.firstUnexplained = boxes[static_cast<std::size_t>(left[0])].centre;
  }
  return r;
}

}  // namespace loci
