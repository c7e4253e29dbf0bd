/// @file mechanism_path.cpp
#include "kinematics/mechanism_path.hpp"

#include "kinematics/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace loci {
namespace {

/// One linear piece of a path, and the bounds on det D_ω's rates over it.
struct Stretch {
  double t0, t1;
  PoseVector q0, qDot;  ///< mm and degrees, per unit t
  RateBound bound;
  PoseVector at(double t) const { return q0 + (t - t0) * qDot; }
};

Stretch stretchBetween(const Mechanism& m, const Parametrisation& p, const PoseRow& a,
                       const PoseRow& b) {
  Stretch s{a.t, b.t, a.coordinates, (b.coordinates - a.coordinates) / (b.t - a.t), {}};
  const int positions = m.positionColumns(), angles = m.dof() - positions;
  MotionBound motion;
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
  s.bound = detDOmegaRateBound(m, motion);
  return s;
}

/// det D_ω and its derivative in t along a stretch.
struct Value {
  double f, df;
};

Value valueAt(const Mechanism& m, const Parametrisation& p, const Stretch& s, double t) {
  const PoseAndRates pose = m.poseOf(p, s.at(t));
  const PoseKinematics k = m.kinematics(pose.pose);
  PoseVector rates = s.qDot;  // ċ in mm and radians per unit t
  for (int j = m.positionColumns(); j < m.dof(); ++j) rates[j] = radians(rates[j]);
  const PoseVector twist = pose.e * rates;
  return {k.detDOmega, detDOmegaRate(m, pose.pose, adjugateOf(k.dOmega), twist)};
}

bool positive(double f) {
  return f >= 0;
}

/// Appends the crossings within one stretch, in order of t (mechanism_path.hpp).
void findCrossings(const Mechanism& m, const Parametrisation& p, const Stretch& s,
                   std::vector<PoseCrossing>& out) {
  struct Piece {
    double a, b;
    Value va, vb;
  };
  const auto tolerance = [&](double t) { return crossingTimeTolerance(t, s.t1 - s.t0); };
  // |det D_ω| at rounding's level against its bound on the stretch (below: a piece whose ends
  // and middle are all there runs in the singular set).
  const double singular = 1e-12 * s.bound.value;
  std::vector<Piece> pending{{s.t0, s.t1, valueAt(m, p, s, s.t0), valueAt(m, p, s, s.t1)}};
  while (!pending.empty()) {
    const Piece piece = pending.back();
    pending.pop_back();
    const double width = piece.b - piece.a;
    const bool change = positive(piece.va.f) != positive(piece.vb.f);
    if (std::abs(piece.va.f) + std::abs(piece.vb.f) > s.bound.first * width) continue;
    if (!change && piece.va.f != 0 && piece.vb.f != 0 &&
        std::min(std::abs(piece.va.f), std::abs(piece.vb.f)) > s.bound.second * width * width / 8)
      continue;  // linear interpolation's error cannot reach zero
    const bool monotone =
        std::max(std::abs(piece.va.df), std::abs(piece.vb.df)) > s.bound.second * width;
    if (monotone && !change) continue;
    if (monotone) {  // exactly one zero: bisect it
      double a = piece.a, b = piece.b;
      const bool atA = positive(piece.va.f);
      while (b - a > tolerance(b)) {
        const double middle = 0.5 * (a + b);
        if (middle <= a || middle >= b) break;
        (positive(m.kinematics(m.poseOf(p, s.at(middle)).pose).detDOmega) == atA ? a : b) = middle;
      }
      const double t = 0.5 * (a + b);
      out.push_back({t, s.at(t), false});
      continue;
    }
    const double middle = 0.5 * (piece.a + piece.b);
    if (width <= tolerance(piece.b) || middle <= piece.a || middle >= piece.b) {
      out.push_back({middle, s.at(middle), !change});
      continue;
    }
    const Value vm = valueAt(m, p, s, middle);
    // Ends and middle at rounding's level: the path runs in the singular set here, one touch
    // (halving it would never end); singular ends with the middle clear of it are halved on.
    if (std::abs(piece.va.f) <= singular && std::abs(piece.vb.f) <= singular &&
        std::abs(vm.f) <= singular) {
      out.push_back({middle, s.at(middle), !change});
      continue;
    }
    pending.push_back({middle, piece.b, vm, piece.vb});
    pending.push_back({piece.a, middle, piece.va, vm});
  }
}

}  // namespace

std::vector<PoseCrossing> poseCrossings(const Mechanism& m, const Parametrisation& p,
                                        const std::vector<PoseRow>& rows) {
  if (rows.size() < 2) throw std::invalid_argument("a path needs two rows at least");
  for (std::size_t k = 0; k + 1 < rows.size(); ++k)
    if (!(rows[k + 1].t > rows[k].t)) throw std::invalid_argument("a path's t must increase");
  std::vector<PoseCrossing> found;
  for (std::size_t k = 0; k + 1 < rows.size(); ++k)
    findCrossings(m, p, stretchBetween(m, p, rows[k], rows[k + 1]), found);
  return mergedCrossings(found);
}

}  // namespace loci
