/// @file touch_certificate.cpp
#include "fields/touch_certificate.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "fields/parallel.hpp"

namespace loci {
namespace {

constexpr double kDegree = std::numbers::pi / 180;
/// An undecided box within this many of its turns (MotionBound::spread) of the boundary of reach
/// is beside it (boxVerdict).
constexpr double kBesideReach = 16;

/// The lines from a box's centre to its points, q(t) = c + t Δq, |Δq_k| ≤ h_k: the pose at the
/// centre, the half-widths in mm and radians, and a MotionBound over every such line anywhere in
/// the box (any start within it, any Δq within the half-widths).
struct BoxMotion {
  PoseAndRates centre;
  PoseVector half;  ///< mm and radians
  MotionBound motion;
};

BoxMotion boxMotion(const Mechanism& m, const Parametrisation& c, const CoordinateBox& box) {
  const int n = m.dof(), positions = m.positionColumns(), turns = n - positions;
  BoxMotion b{m.poseOf(c, box.centre), box.half, {}};
  for (int k = positions; k < n; ++k) b.half[k] *= kDegree;
  const double travel = b.half.head(positions).norm();
  double rate = 0, acceleration = 0;
  if (turns == 1) {
    rate = b.half[positions];  // a turn about z: ω = φ̇, no acceleration
  } else if (turns == 3) {
    const Vec3 h = b.half.tail<3>();
    Vec3 centre;
    for (int k = 0; k < 3; ++k) centre[k] = box.centre[positions + k] * kDegree;
    // turnBounds is convex in q̇: its largest over the box of q̇ is at a corner (± one, as
    // a corner's opposite gives the same).
    for (int corner = 0; corner < 4; ++corner) {
      const Vec3 qDot(h[0], corner & 1 ? -h[1] : h[1], corner & 2 ? -h[2] : h[2]);
      const Parametrisation::TurnBounds t = c.turnBounds(qDot, centre.norm() + h.norm());
      rate = std::max(rate, t.rate);
      acceleration = std::max(acceleration, t.acceleration);
    }
  }
  const Vec3 p = b.centre.pose.position;
  b.motion = MotionBound{
      p - travel * Vec3::UnitX(), p + travel * Vec3::UnitX(),      travel, rate, acceleration,
      b.centre.pose.rotation,     std::min(rate, std::numbers::pi)};
  return b;
}

/// The twist of the line along coordinate k at its half-width (mm and radians per unit t).
PoseVector stepTwist(const BoxMotion& b, int k) {
  return b.centre.e.col(k) * b.half[k];
}

/// The two tests (touch_certificate.hpp) from f's value, its slope g and its bend K.
BoxVerdict verdictOf(double value, double slope, double bend) {
  if (std::abs(value) > slope + 0.5 * bend) return BoxVerdict::NoZero;
  if (slope > 2 * bend) return BoxVerdict::NoTouch;
  return BoxVerdict::Undecided;
}

/// Each leg's margin of reach over the box: +1 positive throughout, −1 negative throughout, 0
/// neither (then `noTouch` says whether its gradient is nowhere zero).
struct LegReach {
  int sign = 0;
  bool noTouch = false;
};

std::vector<LegReach> legsReach(const Mechanism& m, const BoxMotion& b) {
  const int legs = static_cast<int>(m.workingMode().size());
  const int n = m.dof(), positions = m.positionColumns();
  std::vector<LegReach> reach(static_cast<std::size_t>(legs));
  for (int i = 0; i < legs; ++i) {
    const double value = m.reachRate(i, b.centre.pose, Vec3::Zero()).value;
    double slope = 0;
    for (int k = 0; k < n; ++k)
      if (b.half[k] > 0) {
        const Vec3 omega = stepTwist(b, k).segment<3>(positions);  // a spatial family's turn
        slope += std::abs(m.reachRate(i, b.centre.pose, omega).rate);
      }
    const double bend = m.reachRateBound(i, b.motion).second;
    const BoxVerdict v = verdictOf(value, slope, bend);
    LegReach& r = reach[static_cast<std::size_t>(i)];
    r.sign = v == BoxVerdict::NoZero ? (value > 0 ? 1 : -1) : 0;
    r.noTouch = v == BoxVerdict::NoTouch;
  }
  return reach;
}

BoxVerdict typeIIVerdict(const Mechanism& m, const BoxMotion& b, bool* nearReach) {
  const SquareMatrix q = m.typeIIMatrix(b.centre.pose);
  if (!q.allFinite()) {  // out of reach at the centre (the box is not, throughout), or a free leg
    if (nearReach) *nearReach = hasField(m, Field::Reach);
    return BoxVerdict::Undecided;
  }
  // Rows with no bound (the 3-RRR's, where the box's turns reach the boundary of reach) bound
  // nothing: no need for the rest.
  if (!m.typeIIRowBounds(b.motion, SquareMatrix::Identity(m.dof(), m.dof())).rate.allFinite()) {
    if (nearReach) *nearReach = true;
    return BoxVerdict::Undecided;
  }
  const TypeIIMotionTest test = typeIIMotionTest(m, q, b.motion, 1, false);
  if (test.nonsingular) return BoxVerdict::NoZero;
  const SquareMatrix adjugate = adjugateOf(q);
  double slope = 0;
  for (int k = 0; k < m.dof(); ++k)
    if (b.half[k] > 0)
      slope += std::abs(typeIIDeterminantRate(m, b.centre.pose, adjugate, stepTwist(b, k)));
  return verdictOf(q.determinant(), slope, test.bend);
}

BoxVerdict detEVerdict(const Mechanism& m, const Parametrisation& c, const CoordinateBox& box,
                       const BoxMotion& b) {
  const int n = m.dof(), positions = m.positionColumns();
  if (n - positions != 3) return BoxVerdict::NoZero;  // E = I: det E = 1
  Vec3 centre, h = b.half.tail<3>();
  for (int k = 0; k < 3; ++k) centre[k] = box.centre[positions + k] * kDegree;
  const Parametrisation::DetEAndGradient e = c.detEAndGradient(centre);
  double bend = 0;
  for (int corner = 0; corner < 4; ++corner) {
    const Vec3 qDot(h[0], corner & 1 ? -h[1] : h[1], corner & 2 ? -h[2] : h[2]);
    bend = std::max(bend, c.detEBend(qDot, centre.norm() + h.norm()));
  }
  return verdictOf(e.value, e.gradient.cwiseAbs().dot(h), bend);
}

}  // namespace

bool hasBoxBounds(Field field, const Mechanism& m) {
  switch (field) {
    case Field::DetDOmega:
    case Field::DetDOmegaNormalised:
      // Families whose pose has a position (the hexapod's, the 3-RPR's): their bounds over boxes
      // that move it are too loose to certify a plane in the time a figure has.
      return m.capabilities().clearance && m.positionColumns() == 0;
    case Field::DetE:
      return true;
    case Field::Reach:
      return hasField(m, Field::Reach);
    default:
      return false;
  }
}

BoxVerdict boxVerdict(Field field, const Mechanism& m, const Parametrisation& c,
                      const CoordinateBox& box, bool* nearReach) {
  const BoxMotion b = boxMotion(m, c, box);
  if (nearReach) *nearReach = false;
  if (field == Field::DetE) return detEVerdict(m, c, box, b);
  if (hasField(m, Field::Reach)) {
    const std::vector<LegReach> legs = legsReach(m, b);
    int undecided = 0;
    bool noTouch = true;
    for (const LegReach& leg : legs) {
      if (leg.sign < 0) return BoxVerdict::NoZero;  // out of reach throughout: no value
      if (leg.sign == 0) {
        ++undecided;
        noTouch = noTouch && leg.noTouch;
      }
    }
    if (nearReach) *nearReach = undecided > 0;
    if (field == Field::Reach) {
      // reach = min_i Δ_i: no zero where every leg's margin is positive; where one alone is
      // undecided, the reach's zeros there are its zeros.
      if (undecided == 0) return BoxVerdict::NoZero;
      return undecided == 1 && noTouch ? BoxVerdict::NoTouch : BoxVerdict::Undecided;
    }
  }
  const BoxVerdict verdict = typeIIVerdict(m, b, nearReach);
  // Within 16 of its turns of the boundary of reach (closed form) the bounds, which grow as
  // 1/|C_ii| there, leave the box beside it.
  if (verdict == BoxVerdict::Undecided && nearReach && !*nearReach)
    if (const std::optional<ReachBoundary> boundary = m.nearestReachBoundary(b.centre.pose))
      *nearReach = boundary->angle <= kBesideReach * b.motion.spread;
  return verdict;
}

PlaneCertificate certifyPlane(const Plane& plane, Field field, const Mechanism& m,
                              const Parametrisation& c, double finestFraction, long workLimit) {
  PlaneCertificate certificate;
  certificate.bounded = hasBoxBounds(field, m);
  if (!certificate.bounded) return certificate;
  const int nu = plane.uCount(), nv = plane.vCount();
  constexpr int kBlock = 8;  // grid cells a block's side
  const int bu = (nu - 1 + kBlock - 1) / kBlock, bv = (nv - 1 + kBlock - 1) / kBlock;
  const Vec2 low(plane.uRange[0], plane.vRange[0]);
  const Vec2 extent(plane.uRange[1] - plane.uRange[0], plane.vRange[1] - plane.vRange[0]);
  const Vec2 block(extent[0] / bu, extent[1] / bv);
  // Halvings from a block's side to at most finestFraction of the range.
  const auto halvings = [&](int axis) {
    int k = 0;
    while (block[axis] / std::ldexp(1.0, k) > finestFraction * extent[axis]) ++k;
    return k;
  };
  const int depth = std::max(halvings(0), halvings(1));
  certificate.finest = 0.5 * block / std::ldexp(1.0, depth);

  const auto inDomain = [&](const PlaneBox& box) {
    if (plane.discRadiusDeg <= 0) return true;
    // The box's nearest point to the disc's centre is this far from it along each axis.
    const Vec2 gap = (box.centre.cwiseAbs() - box.half).cwiseMax(0.0);
    return gap.squaredNorm() <= plane.discRadiusDeg * plane.discRadiusDeg;
  };
  const int blocks = bu * bv;
  std::vector<std::vector<PlaneBox>> left(static_cast<std::size_t>(blocks));
  std::vector<long> counted(static_cast<std::size_t>(blocks), 0);
  // Blocks handed out one at a time: their work differs by orders of magnitude.
  std::atomic<int> next = 0;
  std::atomic<long> work = 0;
  std::atomic<bool> stopped = false;
  inParallel(samplingThreads(), [&](int, int) {
    for (int b = next++; b < blocks && !stopped; b = next++) {
      const int i = b % bu, j = b / bu;
      std::vector<std::pair<PlaneBox, int>> stack{
          {PlaneBox{low + Vec2((i + 0.5) * block[0], (j + 0.5) * block[1]), 0.5 * block}, 0}};
      while (!stack.empty()) {
        const auto [box, level] = stack.back();
        stack.pop_back();
        if (!inDomain(box)) continue;
        CoordinateBox coordinates{PoseVector::Zero(plane.coordinateCount),
                                  PoseVector::Zero(plane.coordinateCount)};
        const std::array<double, kMaxDof> q = plane.coordinates(box.centre[0], box.centre[1]);
        for (int k = 0; k < plane.coordinateCount; ++k) coordinates.centre[k] = q[k];
        coordinates.half[plane.uAxis()] = box.half[0];
        coordinates.half[plane.vAxis()] = box.half[1];
        if (++work > workLimit) {
          stopped = true;
          break;
        }
        bool nearReach = false;
        ++counted[static_cast<std::size_t>(b)];
        if (boxVerdict(field, m, c, coordinates, &nearReach) != BoxVerdict::Undecided) continue;
        if (level == depth) {
          PlaneBox undecided = box;
          undecided.nearReach = nearReach;
          left[static_cast<std::size_t>(b)].push_back(undecided);
          continue;
        }
        const Vec2 half = 0.5 * box.half;
        for (int k = 0; k < 4; ++k) {
          const Vec2 offset(k & 1 ? half[0] : -half[0], k & 2 ? half[1] : -half[1]);
          stack.push_back({PlaneBox{box.centre + offset, half}, level + 1});
        }
      }
    }
  });
  certificate.complete = !stopped;
  for (int b = 0; b < blocks; ++b) {
    certificate.boxes += counted[static_cast<std::size_t>(b)];
    const std::vector<PlaneBox>& l = left[static_cast<std::size_t>(b)];
    certificate.undecided.insert(certificate.undecided.end(), l.begin(), l.end());
  }
  return certificate;
}

std::vector<std::vector<int>> undecidedClusters(const PlaneCertificate& certificate,
                                                const Plane& plane) {
  const std::vector<PlaneBox>& boxes = certificate.undecided;
  // Every undecided box has the finest size: its place on that grid.
  const Vec2 low(plane.uRange[0], plane.vRange[0]);
  const Vec2 side = 2 * certificate.finest;
  std::map<std::pair<long, long>, int> at;
  std::vector<std::pair<long, long>> cell(boxes.size());
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const Vec2 index = ((boxes[k].centre - low).array() / side.array()).floor();
    cell[k] = {static_cast<long>(index[0]), static_cast<long>(index[1])};
    at[cell[k]] = static_cast<int>(k);
  }
  std::vector<int> set(boxes.size(), -1);
  std::vector<std::vector<int>> clusters;
  for (std::size_t seed = 0; seed < boxes.size(); ++seed) {
    if (set[seed] >= 0) continue;
    const int id = static_cast<int>(clusters.size());
    clusters.push_back({});
    std::vector<int> stack{static_cast<int>(seed)};
    set[seed] = id;
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      clusters.back().push_back(k);
      for (long du = -1; du <= 1; ++du)
        for (long dv = -1; dv <= 1; ++dv) {
          const auto found = at.find({cell[static_cast<std::size_t>(k)].first + du,
                                      cell[static_cast<std::size_t>(k)].second + dv});
          if (found == at.end() || set[static_cast<std::size_t>(found->second)] >= 0) continue;
          set[static_cast<std::size_t>(found->second)] = id;
          stack.push_back(found->second);
        }
    }
  }
  return clusters;
}

}  // namespace loci
