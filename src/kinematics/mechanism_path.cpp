/// @file mechanism_path.cpp
#include "kinematics/mechanism_path.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "kinematics/path.hpp"

namespace loci {
namespace {

/// One linear piece of a path, and how its orientation may turn.
struct Stretch {
  double t0, t1;
  PoseVector q0, qDot;  ///< mm and degrees, per unit t
  MotionBound motion;   ///< over all of it, for every orientation
  PoseVector at(double t) const { return q0 + (t - t0) * qDot; }
};

Stretch stretchBetween(const Mechanism& m, const Parametrisation& p, const PoseRow& a,
                       const PoseRow& b) {
  Stretch s{a.t, b.t, a.coordinates, (b.coordinates - a.coordinates) / (b.t - a.t), {}};
  const int positions = m.positionColumns(), angles = m.dof() - positions;
  MotionBound& motion = s.motion;
  for (int j = 0; j < positions; ++j) {
    motion.from[j] = a.coordinates[j];
    motion.to[j] = b.coordinates[j];
  }
  motion.speed = s.qDot.head(positions).norm();
  if (angles == 3) {
    const Vec3 qa = radians(Vec3(a.coordinates.tail<3>())),
               qb = radians(Vec3(b.coordinates.tail<3>()));
    const Parametrisation::TurnBounds turn =
        p.turnBounds(radians(Vec3(s.qDot.tail<3>())), std::max(qa.norm(), qb.norm()));
    motion.turnRate = turn.rate;
    motion.turnAcceleration = turn.acceleration;
  } else {  // a planar family's one angle, turning at its constant rate
    motion.turnRate = radians(s.qDot.tail(angles).norm());
  }
  return s;
}

/// The path's coordinates at t (its rows interpolated linearly, t within them).
PoseVector coordinatesAlong(const std::vector<PoseRow>& rows, double t) {
  std::size_t k = 0;
  while (k + 2 < rows.size() && rows[k + 1].t < t) ++k;
  const double f = (t - rows[k].t) / (rows[k + 1].t - rows[k].t);
  return rows[k].coordinates + f * (rows[k + 1].coordinates - rows[k].coordinates);
}

/// A function of t along a stretch and its derivative.
struct Value {
  double f, df;
};

/// The twist (mm and radians per unit t, base frame) along a stretch at a pose.
PoseVector twistAlong(const Mechanism& m, const Stretch& s, const PoseAndRates& pose) {
  PoseVector rates = s.qDot;  // ċ in mm and radians per unit t
  for (int j = m.positionColumns(); j < m.dof(); ++j) rates[j] = radians(rates[j]);
  return pose.e * rates;
}

bool positive(double f) {
  return f >= 0;
}

/// A zero of one function along a stretch.
struct Zero {
  double t;
  bool touch;
  bool unbounded = false;  ///< a piece the bounds could not decide (zerosOf)
};

/// The zeros of f over [a0, b0] ⊂ a stretch, in order of t (mechanism_path.hpp): `value` gives
/// f and f' at t, `bound` bounds |f'| and |f''| over a piece [a, b] (`first`, `second`), `sign`
/// f's sign at t; `singular` is rounding's level of |f|.
void zerosOf(double a0, double b0, double stretch, const std::function<Value(double)>& value,
             const std::function<RateBound(double, double)>& bound,
             const std::function<bool(double)>& sign, double singular, std::vector<Zero>& out) {
  struct Piece {
    double a, b;
    Value va, vb;
  };
  const auto tolerance = [&](double t) { return crossingTimeTolerance(t, stretch); };
  std::vector<Piece> pending{{a0, b0, value(a0), value(b0)}};
  while (!pending.empty()) {
    const Piece piece = pending.back();
    pending.pop_back();
    const double width = piece.b - piece.a;
    const RateBound rates = bound(piece.a, piece.b);
    const bool change = positive(piece.va.f) != positive(piece.vb.f);
    if (std::abs(piece.va.f) + std::abs(piece.vb.f) > rates.first * width) continue;
    if (!change && piece.va.f != 0 && piece.vb.f != 0 &&
        std::min(std::abs(piece.va.f), std::abs(piece.vb.f)) > rates.second * width * width / 8)
      continue;  // linear interpolation's error cannot reach zero
    const bool monotone =
        std::max(std::abs(piece.va.df), std::abs(piece.vb.df)) > rates.second * width;
    if (monotone && !change) continue;
    if (monotone) {  // exactly one zero: bisect it
      double a = piece.a, b = piece.b;
      const bool atA = positive(piece.va.f);
      while (b - a > tolerance(b)) {
        const double middle = 0.5 * (a + b);
        if (middle <= a || middle >= b) break;
        (sign(middle) == atA ? a : b) = middle;
      }
      out.push_back({0.5 * (a + b), false});
      continue;
    }
    const double middle = 0.5 * (piece.a + piece.b);
    if (width <= tolerance(piece.b) || middle <= piece.a || middle >= piece.b) {
      // As narrow as the tolerance and not cleared: a touch. But where the bounds are unknown
      // (infinite: the piece's orientations may reach a 3-RRR's boundary of reach) and f keeps
      // one sign above rounding's level at its ends and middle, nothing is known of a zero:
      // said as `unbounded`, for the caller to put to the type I event beside it.
      const bool unknown = !(std::isfinite(rates.first) && std::isfinite(rates.second));
      const bool clear = std::min({std::abs(piece.va.f), std::abs(piece.vb.f),
                                   std::abs(value(middle).f)}) > singular;
      out.push_back({middle, !change, !change && unknown && clear});
      continue;
    }
    const Value vm = value(middle);
    // Ends and middle at rounding's level: the path runs in the singular set here, one touch
    // (halving it would never end); singular ends with the middle clear of it are halved on.
    if (std::abs(piece.va.f) <= singular && std::abs(piece.vb.f) <= singular &&
        std::abs(vm.f) <= singular) {
      out.push_back({middle, !change});
      continue;
    }
    pending.push_back({middle, piece.b, vm, piece.vb});
    pending.push_back({piece.a, middle, piece.va, vm});
  }
}

/// Appends the crossings of det D_ω = 0 within [a, b] of a stretch, in order of t. The bounds
/// are the stretch's where they are finite (families whose bounds hold at every orientation);
/// else each piece's own, over the orientations within its turn of its middle's.
void detDOmegaZeros(const Mechanism& m, const Parametrisation& p, const Stretch& s, double a,
                    double b, std::vector<PoseCrossing>& out,
                    std::vector<PoseCrossing>& undecided) {
  const RateBound whole = typeIIDeterminantBound(m, s.motion);
  const bool global = std::isfinite(whole.first) && std::isfinite(whole.second);
  const auto value = [&](double t) {
    const PoseAndRates pose = m.poseOf(p, s.at(t));
    const SquareMatrix q = m.typeIIMatrix(pose.pose);
    return Value{q.determinant(),
                 typeIIDeterminantRate(m, pose.pose, adjugateOf(q), twistAlong(m, s, pose))};
  };
  const auto bound = [&](double from, double to) {
    if (global) return whole;
    MotionBound piece = s.motion;
    piece.around = m.poseOf(p, s.at(0.5 * (from + to))).pose.rotation;
    piece.spread = s.motion.turnRate * 0.5 * (to - from);
    return typeIIDeterminantBound(m, piece);
  };
  const auto sign = [&](double t) {
    return positive(m.typeIIMatrix(m.poseOf(p, s.at(t)).pose).determinant());
  };
  // |det D_ω| at rounding's level against its bound (a piece whose ends and middle are all there
  // runs in the singular set).
  const double singular = 1e-12 * whole.value;
  std::vector<Zero> zeros;
  zerosOf(a, b, s.t1 - s.t0, value, bound, sign, singular, zeros);
  for (const Zero& z : zeros) (z.unbounded ? undecided : out).push_back({z.t, s.at(z.t), z.touch});
}

/// Appends where leg `leg`'s margin of reach Δ_i is zero along a stretch (type I: the leg
/// stretched out or folded, at the boundary of the working mode's reach), in order of t.
void reachZeros(const Mechanism& m, const Parametrisation& p, const Stretch& s, int leg,
                std::vector<PoseCrossing>& out) {
  const RateBound rates = m.reachRateBound(leg, s.motion);
  const auto value = [&](double t) {
    const PoseAndRates pose = m.poseOf(p, s.at(t));
    const ReachRate r = m.reachRate(leg, pose.pose, twistAlong(m, s, pose).tail<3>());
    return Value{r.value, r.rate};
  };
  const auto sign = [&](double t) { return positive(value(t).f); };
  std::vector<Zero> zeros;
  zerosOf(
      s.t0, s.t1, s.t1 - s.t0, value, [&](double, double) { return rates; }, sign,
      m.reachRounding(leg), zeros);
  for (Zero z : zeros) {
    // A touch is a double zero: where Δ_i' changes sign beside it, bisected on that sign.
    if (z.touch) {
      const double reach = 8 * crossingTimeTolerance(z.t, s.t1 - s.t0);
      double a = std::max(s.t0, z.t - reach), b = std::min(s.t1, z.t + reach);
      const double slopeA = value(a).df, slopeB = value(b).df;
      const bool atA = positive(slopeA);
      // At a row the double zero may be where the bracket ends, its slope rounding's there (a
      // few units in the last place of the slope's bound).
      const double flat = 16 * std::numeric_limits<double>::epsilon() * rates.first;
      if (std::abs(slopeB) <= flat && b == s.t1)
        z.t = b;
      else if (std::abs(slopeA) <= flat && a == s.t0)
        z.t = a;
      else if (atA != positive(slopeB)) {
        for (int step = 0; step < 60 && b - a > 4 * std::numeric_limits<double>::epsilon() * b;
             ++step) {
          const double middle = 0.5 * (a + b);
          (positive(value(middle).df) == atA ? a : b) = middle;
        }
        z.t = 0.5 * (a + b);
      }
    }
    PoseCrossing c{z.t, s.at(z.t), z.touch};
    c.reachLeg = leg + 1;
    if (z.touch) {  // from which side: in reach (Δ_i ≥ 0 beside it) or out of it
      const double beside = 4 * crossingTimeTolerance(z.t, s.t1 - s.t0);
      const double t = z.t + beside <= s.t1 ? z.t + beside : z.t - beside;
      c.outside = value(t).f < 0;
    }
    out.push_back(c);
  }
}

}  // namespace

std::vector<PoseCrossing> poseCrossings(const Mechanism& m, const Parametrisation& p,
                                        const std::vector<PoseRow>& rows) {
  if (rows.size() < 2) throw std::invalid_argument("a path needs two rows at least");
  for (std::size_t k = 0; k + 1 < rows.size(); ++k)
    if (!(rows[k + 1].t > rows[k].t)) throw std::invalid_argument("a path's t must increase");
  const int legs = static_cast<int>(m.workingMode().size());
  // Type I first (a family with working modes): each leg's zeros of Δ_i, merged leg by leg.
  std::vector<PoseCrossing> typeI;
  for (int leg = 0; leg < legs; ++leg) {
    std::vector<PoseCrossing> found;
    // A path that starts or ends on the boundary (|Δ_i| at the family's rounding of reach) meets
    // it there, though nothing changes sign.
    const auto onBoundary = [&](const PoseRow& row) {
      const Pose pose = m.poseOf(p, row.coordinates).pose;
      return std::abs(m.reachRate(leg, pose, Vec3::Zero()).value) <= kReachRounding;
    };
    if (onBoundary(rows.front())) {
      PoseCrossing c{rows.front().t, rows.front().coordinates, true};
      c.reachLeg = leg + 1;
      found.push_back(c);
    }
    for (std::size_t k = 0; k + 1 < rows.size(); ++k)
      reachZeros(m, p, stretchBetween(m, p, rows[k], rows[k + 1]), leg, found);
    if (onBoundary(rows.back())) {
      PoseCrossing c{rows.back().t, rows.back().coordinates, true};
      c.reachLeg = leg + 1;
      found.push_back(c);
    }
    // Where another leg cannot reach the pose, the path is out of reach anyway: this leg's own
    // boundary there is no event.
    for (const PoseCrossing& c : mergedCrossings(found)) {
      const Pose pose = m.poseOf(p, c.coordinates).pose;
      bool othersReach = true;
      for (int other = 0; other < legs; ++other)
        if (other != leg && m.reachRate(other, pose, Vec3::Zero()).value < -kReachRounding)
          othersReach = false;
      if (othersReach) typeI.push_back(c);
    }
  }
  std::sort(typeI.begin(), typeI.end(),
            [](const PoseCrossing& a, const PoseCrossing& b) { return a.t < b.t; });
  // Type II within reach: between the type I events, a tolerance clear of them, where every leg
  // reaches the pose.
  std::vector<PoseCrossing> found, undecided;
  std::size_t next = 0;
  // A design proved to have no type II singularity away from type I (the Agile Eye) needs no
  // search: its every type I event is where det D_ω falls to zero too.
  if (m.typeIIOnlyAtTypeI()) {
    for (PoseCrossing& e : typeI) e.alsoTypeII = true;
    return typeI;
  }
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    const Stretch s = stretchBetween(m, p, rows[k], rows[k + 1]);
    const double gap = crossingTimeTolerance(s.t1, s.t1 - s.t0);
    std::vector<double> ends{s.t0};
    while (next < typeI.size() && typeI[next].t < s.t0) ++next;
    for (std::size_t e = next; e < typeI.size() && typeI[e].t <= s.t1; ++e)
      ends.push_back(typeI[e].t);
    ends.push_back(s.t1);
    for (std::size_t e = 0; e + 1 < ends.size(); ++e) {
      const double a = e == 0 ? ends[e] : ends[e] + gap;
      const double b = e + 2 == ends.size() ? ends[e + 1] : ends[e + 1] - gap;
      if (!(b > a)) continue;
      if (!m.kinematics(m.poseOf(p, s.at(0.5 * (a + b))).pose).reachable) continue;
      if (!m.kinematics(m.poseOf(p, s.at(a)).pose).reachable ||
          !m.kinematics(m.poseOf(p, s.at(b)).pose).reachable)
        continue;  // a row out of reach
      detDOmegaZeros(m, p, s, a, b, found, undecided);
    }
  }
  // Pieces the bounds could not decide are beside a boundary of reach (only there are they
  // unknown): within 1e-6 in t of a type I event, they are that event; any other is said as a
  // touch, not lost.
  for (const PoseCrossing& c : undecided)
    if (std::none_of(typeI.begin(), typeI.end(), [&](const PoseCrossing& e) {
          return std::abs(e.t - c.t) <= 1000 * crossingTimeTolerance(c.t, 1.0);
        }))
      found.push_back(c);
  std::sort(found.begin(), found.end(),
            [](const PoseCrossing& a, const PoseCrossing& b) { return a.t < b.t; });
  std::vector<PoseCrossing> typeII = mergedCrossings(found);
  if (typeI.empty()) return typeII;
  // det Q at the path's time t, and its level of rounding there (1e-12 of its bound).
  const auto coordinatesAt = [&](double t) { return coordinatesAlong(rows, t); };
  const auto detQ = [&](double t) {
    return m.typeIIMatrix(m.poseOf(p, coordinatesAt(t)).pose).determinant();
  };
  const auto roundingAt = [&](double t) {
    const Pose pose = m.poseOf(p, coordinatesAt(t)).pose;
    MotionBound still{pose.position, pose.position, 0, 0, 0, pose.rotation, 0};
    return 1e-12 * typeIIDeterminantBound(m, still).value;
  };
  // A type I event where det Q is at rounding's level beside it (within reach, a few tolerances
  // away) is where det D_ω falls to zero too: type I and II coincide (the Agile Eye's curves).
  for (PoseCrossing& e : typeI) {
    const double step = 4 * crossingTimeTolerance(e.t, 1.0);
    double least = std::numeric_limits<double>::infinity();
    for (const double t : {e.t - step, e.t + step})
      if (t >= rows.front().t && t <= rows.back().t && std::isfinite(detQ(t)))
        least = std::min(least, std::abs(detQ(t)));
    e.alsoTypeII = least <= roundingAt(e.t);
  }
  // A zero of det Q a few tolerances from a type I event, or one joined to it by det Q at
  // rounding's level all the way (where its sign is rounding's: a double zero is no sharper than
  // that), is that event.
  std::vector<PoseCrossing> all = typeI;
  for (const PoseCrossing& c : typeII) {
    const auto nearest =
        std::min_element(all.begin(), all.end(), [&](const auto& a, const auto& b) {
          return (a.reachLeg > 0 ? std::abs(a.t - c.t) : INFINITY) <
                 (b.reachLeg > 0 ? std::abs(b.t - c.t) : INFINITY);
        });
    bool same =
        nearest->reachLeg > 0 && std::abs(nearest->t - c.t) <= 8 * crossingTimeTolerance(c.t, 1.0);
    if (!same && nearest->reachLeg > 0 && nearest->alsoTypeII) {
      same = true;
      for (int k = 1; k < 16 && same; ++k) {
        const double t = c.t + (nearest->t - c.t) * k / 16.0;
        same = std::abs(detQ(t)) <= roundingAt(t);
      }
    }
    if (!same) all.push_back(c);
  }
  std::sort(all.begin(), all.end(),
            [](const PoseCrossing& a, const PoseCrossing& b) { return a.t < b.t; });
  return all;
}

std::vector<std::array<double, 2>> outOfReach(const Mechanism& m, const Parametrisation& p,
                                              const std::vector<PoseRow>& rows,
                                              const std::vector<PoseCrossing>& crossings) {
  std::vector<std::array<double, 2>> out;
  if (m.workingMode().empty() || rows.size() < 2) return out;
  // The path's reach changes only at the type I events that are not touches: each stretch of t
  // between them is in reach or not, as its middle is.
  std::vector<double> ends{rows.front().t};
  for (const PoseCrossing& c : crossings)
    if (c.reachLeg > 0 && !c.touch) ends.push_back(c.t);
  ends.push_back(rows.back().t);
  for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
    const double middle = 0.5 * (ends[k] + ends[k + 1]);
    if (m.kinematics(m.poseOf(p, coordinatesAlong(rows, middle)).pose).reachable) continue;
    if (!out.empty() && out.back()[1] == ends[k])
      out.back()[1] = ends[k + 1];
    else
      out.push_back({ends[k], ends[k + 1]});
  }
  return out;
}

}  // namespace loci
