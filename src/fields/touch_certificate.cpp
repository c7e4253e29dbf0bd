/// @file touch_certificate.cpp
#include "fields/touch_certificate.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/QR>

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
  b.motion = MotionBound{.from = p - travel * Vec3::UnitX(),
                         .to = p + travel * Vec3::UnitX(),
                         .speed = travel,
                         .turnRate = rate,
                         .turnAcceleration = acceleration,
                         .around = b.centre.pose.rotation,
                         .spread = std::min(rate, std::numbers::pi)};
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

namespace {

/// A grid of D free coordinates, as the certificate needs it: the grid's lower corner, its
/// extent and cells along each axis, where each free coordinate goes among the mechanism's, and
/// whether a box meets the domain.
template <int D>
struct GridDomain {
  Eigen::Matrix<double, D, 1> low, extent;
  std::array<int, D> cells;
  std::array<int, D> axes;
  std::array<double, kMaxDof> at;
  int coordinateCount;
  double ballRadius;  ///< of the disc or ball the domain is confined to; 0 for none
};

/// det D_ω over a grid whose free coordinates are all positions, the orientation fixed: a
/// polynomial of degree Mechanism::positionDegree() in them (a conic for the 3-RPR, a cubic for
/// the hexapod; mechanism_clearance.hpp), fitted exactly once from its values at (d + 2)^D
/// Chebyshev nodes over the grid, in the variables s = (x − middle) / half-extent. Over a box its
/// Taylor coefficients about the centre, a_β, give the tests' terms exactly: f(c) = a_0,
/// g = Σ_{|β|=1} |a_β| σ^β and, along every line c + tδ (|δ_k| ≤ σ_k, t ∈ [0, 1]),
/// |d²f/dt²| ≤ K = Σ_{|β|≥2} |β| (|β| − 1) |a_β| σ^β. The fit's residual at the nodes, ten times
/// over, is added to the value test's margin.
template <int D>
class GridPolynomial {
 public:
  using VecD = Eigen::Matrix<double, D, 1>;

  /// Nothing where the grid has a coordinate that is not a position, or det D_ω is not a
  /// polynomial of that degree there (the fit's residual above 1e-9 of its scale).
  static std::optional<GridPolynomial> of(const GridDomain<D>& grid, Field field,
                                          const Mechanism& m, const Parametrisation& c) {
    if (field != Field::DetDOmega || m.positionDegree() <= 0) return std::nullopt;
    const std::vector<Quantity> names = m.coordinates(c);
    for (int a = 0; a < D; ++a)
      if (names[static_cast<std::size_t>(grid.axes[a])].unit != Unit::Millimetre)
        return std::nullopt;
    GridPolynomial p;
    p.middle_ = grid.low + 0.5 * grid.extent;
    p.half_ = 0.5 * grid.extent;
    const int degree = m.positionDegree(), nodes = degree + 2;
    std::array<int, D> e{};
    p.addExponents(degree, 0, e);
    int points = 1;
    for (int a = 0; a < D; ++a) points *= nodes;
    Eigen::MatrixXd vandermonde(points, static_cast<Eigen::Index>(p.exponents_.size()));
    Eigen::VectorXd values(points);
    for (int k = 0; k < points; ++k) {
      VecD s;
      for (int a = 0, rest = k; a < D; ++a, rest /= nodes)
        s[a] = std::cos(std::numbers::pi * (rest % nodes + 0.5) / nodes);
      std::array<double, kMaxDof> q = grid.at;
      for (int a = 0; a < D; ++a)
        q[static_cast<std::size_t>(grid.axes[a])] = p.middle_[a] + p.half_[a] * s[a];
      values[k] =
          evaluateField(field, m, c, std::span<const double>(q.data(), grid.coordinateCount));
      for (std::size_t b = 0; b < p.exponents_.size(); ++b)
        vandermonde(k, static_cast<Eigen::Index>(b)) = power(s, p.exponents_[b]);
    }
    const double scale = values.cwiseAbs().maxCoeff();
    if (!(scale > 0)) return std::nullopt;
    const Eigen::VectorXd fitted = vandermonde.colPivHouseholderQr().solve(values);
    const double residual = (vandermonde * fitted - values).cwiseAbs().maxCoeff();
    if (!(residual <= 1e-9 * scale)) return std::nullopt;  // NaN too
    p.coefficients_.assign(fitted.data(), fitted.data() + fitted.size());
    p.margin_ = 10 * residual + 1e-14 * scale;
    return p;
  }

  /// The tests over a box of the grid's coordinates (centre, half-widths).
  BoxVerdict verdict(const VecD& centre, const VecD& half) const {
    const VecD s = (centre - middle_).cwiseQuotient(half_), sigma = half.cwiseQuotient(half_);
    double value = 0, slope = 0, bend = 0;
    // The Taylor coefficient of each monomial β about s: Σ_{α ≥ β} c_α Π_k C(α_k, β_k) s_k^{α_k −
    // β_k}.
    for (const std::array<int, D>& beta : exponents_) {
      double a = 0;
      for (std::size_t k = 0; k < exponents_.size(); ++k) {
        const std::array<int, D>& alpha = exponents_[k];
        double term = coefficients_[k];
        for (int j = 0; j < D && term != 0; ++j) {
          if (alpha[j] < beta[j]) {
            term = 0;
            break;
          }
          term *= binomial(alpha[j], beta[j]) * std::pow(s[j], alpha[j] - beta[j]);
        }
        a += term;
      }
      int order = 0;
      for (int j = 0; j < D; ++j) order += beta[j];
      const double size = std::abs(a) * power(sigma, beta);
      if (order == 0)
        value = a;
      else if (order == 1)
        slope += size;
      else
        bend += order * (order - 1) * size;
    }
    if (std::abs(value) > slope + 0.5 * bend + margin_) return BoxVerdict::NoZero;
    if (slope > 2 * bend) return BoxVerdict::NoTouch;
    return BoxVerdict::Undecided;
  }

 private:
  void addExponents(int left, int axis, std::array<int, D>& e) {
    if (axis == D) {
      exponents_.push_back(e);
      return;
    }
    for (int k = 0; k <= left; ++k) {
      e[axis] = k;
      addExponents(left - k, axis + 1, e);
    }
    e[axis] = 0;
  }
  static double power(const VecD& s, const std::array<int, D>& e) {
    double x = 1;
    for (int j = 0; j < D; ++j) x *= std::pow(s[j], e[j]);
    return x;
  }
  static double binomial(int n, int k) {
    double b = 1;
    for (int j = 1; j <= k; ++j) b = b * (n - k + j) / j;
    return b;
  }

  VecD middle_, half_;
  std::vector<std::array<int, D>> exponents_;
  std::vector<double> coefficients_;
  double margin_ = 0;
};

template <int D>
Certificate<D> certifyGrid(const GridDomain<D>& grid, Field field, const Mechanism& m,
                           const Parametrisation& c, double finestFraction, long workLimit) {
  using VecD = Eigen::Matrix<double, D, 1>;
  using Box = CertificateBox<D>;
  Certificate<D> certificate;
  // At a fixed orientation det D_ω of the positions is a polynomial, whose bounds are exact.
  const std::optional<GridPolynomial<D>> polynomial = GridPolynomial<D>::of(grid, field, m, c);
  certificate.bounded = polynomial || hasBoxBounds(field, m);
  if (!certificate.bounded) return certificate;
  constexpr int kBlock = 8;  // grid cells a block's side
  std::array<int, D> blocksAlong;
  int blocks = 1;
  VecD block;
  for (int a = 0; a < D; ++a) {
    blocksAlong[a] = std::max(1, (grid.cells[a] + kBlock - 1) / kBlock);
    blocks *= blocksAlong[a];
    block[a] = grid.extent[a] / blocksAlong[a];
  }
  // Halvings from a block's side to at most finestFraction of the range.
  int depth = 0;
  for (int a = 0; a < D; ++a) {
    int k = 0;
    while (block[a] / std::ldexp(1.0, k) > finestFraction * grid.extent[a]) ++k;
    depth = std::max(depth, k);
  }
  certificate.finest = 0.5 * block / std::ldexp(1.0, depth);

  const auto inDomain = [&](const Box& box) {
    if (grid.ballRadius <= 0) return true;
    // The box's nearest point to the ball's centre is this far from it along each axis.
    const VecD gap = (box.centre.cwiseAbs() - box.half).cwiseMax(0.0);
    return gap.squaredNorm() <= grid.ballRadius * grid.ballRadius;
  };
  std::vector<std::vector<Box>> left(static_cast<std::size_t>(blocks));
  std::vector<long> counted(static_cast<std::size_t>(blocks), 0);
  // Blocks handed out one at a time: their work differs by orders of magnitude.
  std::atomic<int> next = 0;
  std::atomic<long> work = 0;
  std::atomic<bool> stopped = false;
  inParallel(samplingThreads(), [&](int, int) {
    for (int b = next++; b < blocks && !stopped; b = next++) {
      VecD centre;
      for (int a = 0, rest = b; a < D; rest /= blocksAlong[a], ++a)
        centre[a] = grid.low[a] + (rest % blocksAlong[a] + 0.5) * block[a];
      std::vector<std::pair<Box, int>> stack{{Box{centre, 0.5 * block}, 0}};
      while (!stack.empty()) {
        const auto [box, level] = stack.back();
        stack.pop_back();
        if (!inDomain(box)) continue;
        if (++work > workLimit) {
          stopped = true;
          break;
        }
        bool nearReach = false;
        ++counted[static_cast<std::size_t>(b)];
        if (polynomial) {
          if (polynomial->verdict(box.centre, box.half) != BoxVerdict::Undecided) continue;
        } else {
          CoordinateBox coordinates{PoseVector::Zero(grid.coordinateCount),
                                    PoseVector::Zero(grid.coordinateCount)};
          for (int k = 0; k < grid.coordinateCount; ++k) coordinates.centre[k] = grid.at[k];
          for (int a = 0; a < D; ++a) {
            coordinates.centre[grid.axes[a]] = box.centre[a];
            coordinates.half[grid.axes[a]] = box.half[a];
          }
          if (boxVerdict(field, m, c, coordinates, &nearReach) != BoxVerdict::Undecided) continue;
        }
        if (level == depth) {
          Box undecided = box;
          undecided.nearReach = nearReach;
          left[static_cast<std::size_t>(b)].push_back(undecided);
          continue;
        }
        const VecD half = 0.5 * box.half;
        for (int k = 0; k < (1 << D); ++k) {
          VecD offset;
          for (int a = 0; a < D; ++a) offset[a] = k & (1 << a) ? half[a] : -half[a];
          stack.push_back({Box{box.centre + offset, half}, level + 1});
        }
      }
    }
  });
  certificate.complete = !stopped;
  for (int b = 0; b < blocks; ++b) {
    certificate.boxes += counted[static_cast<std::size_t>(b)];
    const std::vector<Box>& l = left[static_cast<std::size_t>(b)];
    certificate.undecided.insert(certificate.undecided.end(), l.begin(), l.end());
  }
  return certificate;
}

template <int D>
std::vector<std::vector<int>> clustersOf(const Certificate<D>& certificate,
                                         const Eigen::Matrix<double, D, 1>& low) {
  using Index = std::array<long, D>;
  const std::vector<CertificateBox<D>>& boxes = certificate.undecided;
  // Every undecided box has the finest size: its place on that grid.
  const Eigen::Matrix<double, D, 1> side = 2 * certificate.finest;
  std::map<Index, int> at;
  std::vector<Index> cell(boxes.size());
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    for (int a = 0; a < D; ++a)
      cell[k][a] = static_cast<long>(std::floor((boxes[k].centre[a] - low[a]) / side[a]));
    at[cell[k]] = static_cast<int>(k);
  }
  int neighbours = 1;
  for (int a = 0; a < D; ++a) neighbours *= 3;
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
      for (int n = 0; n < neighbours; ++n) {
        Index near = cell[static_cast<std::size_t>(k)];
        for (int a = 0, rest = n; a < D; ++a, rest /= 3) near[a] += rest % 3 - 1;
        const auto found = at.find(near);
        if (found == at.end() || set[static_cast<std::size_t>(found->second)] >= 0) continue;
        set[static_cast<std::size_t>(found->second)] = id;
        stack.push_back(found->second);
      }
    }
  }
  return clusters;
}

}  // namespace

PlaneCertificate certifyPlane(const Plane& plane, Field field, const Mechanism& m,
                              const Parametrisation& c, double finestFraction, long workLimit) {
  GridDomain<2> grid{Vec2(plane.uRange[0], plane.vRange[0]),
                     Vec2(plane.uRange[1] - plane.uRange[0], plane.vRange[1] - plane.vRange[0]),
                     {plane.uCount() - 1, plane.vCount() - 1},
                     {plane.uAxis(), plane.vAxis()},
                     plane.at,
                     plane.coordinateCount,
                     plane.discRadiusDeg};
  return certifyGrid<2>(grid, field, m, c, finestFraction, workLimit);
}

std::vector<std::vector<int>> undecidedClusters(const PlaneCertificate& certificate,
                                                const Plane& plane) {
  return clustersOf<2>(certificate, Vec2(plane.uRange[0], plane.vRange[0]));
}

}  // namespace loci
