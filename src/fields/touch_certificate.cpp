/// @file touch_certificate.cpp
#include "fields/touch_certificate.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/QR>

#include "fields/box_jet.hpp"
#include "fields/parallel.hpp"

namespace loci {
namespace {

constexpr double kDegree = std::numbers::pi / 180;
/// An undecided box within this many of its turns (MotionBound::spread) of the boundary of reach
/// is beside it (boxVerdict).
constexpr double kBesideReach = 16;
/// Levels below the finest a box beside the boundary of reach is split to by the legs' square
/// roots' bounds (certifyGrid).
constexpr int kBesideReachLevels = 4;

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

/// The three tests (touch_certificate.hpp) from f's value, its slope g and its bend K.
BoxVerdict verdictOf(double value, double slope, double bend) {
  if (std::abs(value) > slope + 0.5 * bend) return BoxVerdict::NoZero;
  if (slope > 2 * bend) return BoxVerdict::NoTouch;
  if (std::abs(value) > 0.5 * bend) return BoxVerdict::NoTouchingZero;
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
    r.noTouch = v == BoxVerdict::NoTouch || v == BoxVerdict::NoTouchingZero;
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

bool seriesCoordinates(const Mechanism& m, const Parametrisation& c) {
  if (m.dof() - m.positionColumns() == 1) return true;
  const std::array<RotationFactor, 3>* factors = c.axisFactors();
  if (!factors) return false;
  for (const RotationFactor& factor : *factors)
    for (const double w : factor.weights)
      if (w != std::round(w)) return false;
  return true;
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

  /// A box of the grid's coordinates as one of the mechanism's.
  CoordinateBox box(const Eigen::Matrix<double, D, 1>& centre,
                    const Eigen::Matrix<double, D, 1>& half) const {
    CoordinateBox b{PoseVector::Zero(coordinateCount), PoseVector::Zero(coordinateCount)};
    for (int k = 0; k < coordinateCount; ++k) b.centre[k] = at[static_cast<std::size_t>(k)];
    for (int a = 0; a < D; ++a) {
      b.centre[axes[a]] = centre[a];
      b.half[axes[a]] = half[a];
    }
    return b;
  }
};

/// det Q (Mechanism::typeIIMatrix: D_ω, or for a 3-RRR whose legs' arcs are all 90° its rows
/// times C_ii, so that det Q = det D_ω det C) over a grid of D free coordinates, as a series
/// fitted once: a polynomial of degree Mechanism::positionDegree() in each position (mm; a conic
/// for the 3-RPR, a cubic for the hexapod) and a trigonometric polynomial in each angle, of
/// degree Mechanism::rotationDegree() (det Q's degree in R's entries) times the degree of R's
/// entries in that angle (1 for an Euler angle or the planar φ; for tilt and torsion,
/// R = Rz(φ) Ry(θ) Rz(σ − φ), 2 in φ). Its tests bound det D_ω's zeros without a sign change
/// within reach: there det Q = 0 and ∇ det Q = det C ∇ det D_ω + det D_ω ∇ det C = 0 too. In the
/// variables y (s = (x − middle) / half-range for a position, radians for an angle) it is
/// Σ_k c_k Π_a b_{a,k_a}(y_a), b one of s^j, or 1, cos jy, sin jy, its coefficients the tensor
/// product of each axis's interpolation at its nodes (Chebyshev's over the grid's range, d + 1
/// of them, or 2m + 1 equally spaced round the circle). It is refused where det D_ω differs from
/// it by more than 1e-9 of its scale at 64 points of the grid (then it is not such a series).
/// Over a box (centre c, half-widths σ in y) the tests' terms follow from its derivatives at c
/// and a bound on its third derivatives over the box: f(c), g = Σ_a |∂_a f(c)| σ_a and
/// K = Σ_{|α|=2} (2!/α!) |∂^α f(c)| σ^α + Σ_{|α|=3} (3!/α!) sup |∂^α f| σ^α ≥ |δᵀ H(x) δ| for
/// every x in the box and |δ_a| ≤ σ_a, sup |∂^α f| ≤ Σ_k |c_k| Π_a sup |b_{a,k_a}^{(α_a)}| (jⁿ for
/// cos jy and sin jy). What it leaves out (terms trimmed, and the fit's error, ten times its
/// largest at the 64 points plus 1e-13 of Σ|c_k|, taken as terms of its frequencies whose |c_k|
/// sum to that) widens f(c), g and K by their bounds: g from below for the second test.
template <int D>
class GridSeries {
 public:
  using VecD = Eigen::Matrix<double, D, 1>;

  /// Nothing where `field` is not det D_ω, the family's det D_ω is no such series over the grid's
  /// coordinates, or the parametrisation's R is no product of turns by whole multiples of them.
  static std::optional<GridSeries> of(const GridDomain<D>& grid, Field field, const Mechanism& m,
                                      const Parametrisation& c) {
    if (field != Field::DetDOmega) return std::nullopt;
    return fit(grid, m, c, m.positionDegree(), m.rotationDegree(), false,
               [&](const Pose& pose) { return m.typeIIMatrix(pose).determinant(); });
  }

  /// The series of `f`, a function of the pose that is a polynomial of degree `positionDegree`
  /// in each position and of degree `rotationDegree` in R's entries; nothing where it is not
  /// (the fit misses it), or where R is no product of turns by whole multiples of the grid's
  /// angles. `zeroAllowed`: a function zero at every node and point is the zero series (else
  /// refused).
  template <typename Function>
  static std::optional<GridSeries> fit(const GridDomain<D>& grid, const Mechanism& m,
                                       const Parametrisation& c, int positionDegree,
                                       int rotationDegree, bool zeroAllowed, const Function& f) {
    const std::vector<Quantity> names = m.coordinates(c);
    const int positions = m.positionColumns(), turns = m.dof() - positions;
    GridSeries p;
    for (int a = 0; a < D; ++a) {
      Axis& axis = p.axes_[a];
      const int coordinate = grid.axes[a];
      if (names[static_cast<std::size_t>(coordinate)].unit == Unit::Millimetre) {
        if (positionDegree <= 0) return std::nullopt;
        axis.trigonometric = false;
        axis.degree = positionDegree;
        axis.middle = grid.low[a] + 0.5 * grid.extent[a];
        axis.scale = 0.5 * grid.extent[a];
      } else {
        if (!seriesCoordinates(m, c)) return std::nullopt;
        int perTurn = 0;  // the degree of R's entries in this angle
        if (turns == 1) {
          perTurn = 1;
        } else {
          for (const RotationFactor& factor : *c.axisFactors())
            perTurn += static_cast<int>(
                std::abs(factor.weights[static_cast<std::size_t>(coordinate - positions)]));
        }
        if (rotationDegree <= 0 || perTurn == 0) return std::nullopt;
        axis.trigonometric = true;
        axis.degree = rotationDegree * perTurn;
        axis.middle = 0;
        axis.scale = 180 / std::numbers::pi;
      }
      axis.count = axis.trigonometric ? 2 * axis.degree + 1 : axis.degree + 1;
      if (axis.count > 16 && !axis.trigonometric) return std::nullopt;  // Axis::tables holds 16
    }
    // Each axis's nodes and the inverse of its interpolation matrix.
    std::array<std::vector<double>, D> nodes;
    std::array<Eigen::MatrixXd, D> inverse;
    int points = 1;
    for (int a = 0; a < D; ++a) {
      const Axis& axis = p.axes_[a];
      const int n = axis.count;
      points *= n;
      Eigen::MatrixXd v(n, n);
      for (int i = 0; i < n; ++i) {
        const double y = axis.trigonometric ? 2 * std::numbers::pi * i / n
                                            : std::cos(std::numbers::pi * (i + 0.5) / n);
        nodes[a].push_back(y);
        for (int k = 0; k < n; ++k) v(i, k) = axis.basis(k, 0, y);
      }
      inverse[a] = v.inverse();
    }
    const auto at = [&](const VecD& y) {
      VecD x;
      for (int a = 0; a < D; ++a) x[a] = p.axes_[a].middle + p.axes_[a].scale * y[a];
      return f(m.poseOf(c, grid.box(x, VecD::Zero()).centre).pose);
    };
    std::vector<double> values(static_cast<std::size_t>(points));
    double scale = 0;
    for (int k = 0; k < points; ++k) {
      VecD y;
      for (int a = 0, rest = k; a < D; rest /= p.axes_[a].count, ++a)
        y[a] = nodes[a][static_cast<std::size_t>(rest % p.axes_[a].count)];
      values[static_cast<std::size_t>(k)] = at(y);
      if (!std::isfinite(values[static_cast<std::size_t>(k)])) return std::nullopt;
      scale = std::max(scale, std::abs(values[static_cast<std::size_t>(k)]));
    }
    // The coefficients: each axis's inverse applied along it (axis 0 varies fastest).
    for (int a = 0, stride = 1; a < D; stride *= p.axes_[a].count, ++a) {
      const int n = p.axes_[a].count;
      std::vector<double> line(static_cast<std::size_t>(n));
      for (int k = 0; k < points; ++k) {
        if ((k / stride) % n != 0) continue;  // the first of each line along axis a
        for (int i = 0; i < n; ++i) line[static_cast<std::size_t>(i)] = values[k + i * stride];
        for (int i = 0; i < n; ++i) {
          double sum = 0;
          for (int j = 0; j < n; ++j) sum += inverse[a](i, j) * line[static_cast<std::size_t>(j)];
          values[k + i * stride] = sum;
        }
      }
    }
    p.coefficients_ = std::move(values);
    p.magnitudes_.resize(p.coefficients_.size());
    double terms = 0;
    for (std::size_t k = 0; k < p.coefficients_.size(); ++k) {
      p.magnitudes_[k] = std::abs(p.coefficients_[k]);
      terms += p.magnitudes_[k];
    }
    // At 64 points of the grid (a fixed sequence: the figure is the same each time), det D_ω
    // against the series.
    double residual = 0;
    for (int k = 0; k < 64; ++k) {
      VecD y, low, high;
      for (int a = 0; a < D; ++a) {
        const double fraction = std::fmod(0.5 + (k + 1) * (std::numbers::sqrt2 + a * 0.618), 1.0);
        const double x = grid.low[a] + fraction * grid.extent[a];
        y[a] = (x - p.axes_[a].middle) / p.axes_[a].scale;
      }
      const double value = at(y);
      scale = std::max(scale, std::abs(value));
      residual = std::max(residual, std::abs(value - p.value(y)));
    }
    if (scale == 0 && zeroAllowed) {
      std::fill(p.coefficients_.begin(), p.coefficients_.end(), 0.0);
      std::fill(p.magnitudes_.begin(), p.magnitudes_.end(), 0.0);
    } else if (!(scale > 0) || !(residual <= 1e-9 * scale)) {
      return std::nullopt;  // NaN too
    }
    p.margin_ = 10 * residual + 1e-13 * terms;
    p.trim(terms);
    p.tabulateThirdDerivatives();
    return p;
  }

  /// The tests over a box of the grid's coordinates (centre, half-widths).
  BoxVerdict verdict(const VecD& centre, const VecD& half) const {
    return verdictOf(jet(centre, half));
  }

  /// The series over a box (BoxJet): its value and slopes at the centre, its bend from the
  /// Hessian there and the third derivatives' bound, each widened by what the series leaves out.
  BoxJet<D> jet(const VecD& centre, const VecD& half) const {
    // Each axis's basis at the centre (orders 0 to 2) and its bounds over the box (orders 0 to 3).
    std::array<std::array<std::vector<double>, 4>, D> at, bound;
    VecD sigma;
    for (int a = 0; a < D; ++a) {
      const Axis& axis = axes_[a];
      sigma[a] = half[a] / axis.scale;
      axis.tables((centre[a] - axis.middle) / axis.scale, sigma[a], at[a], bound[a]);
    }
    BoxJet<D> j;
    double bend = 0;
    std::array<int, D> alpha{};
    contract(coefficients_, D, 0, 2, at, alpha, [&](const std::array<int, D>& a, double s) {
      const int order = orderOf(a);
      if (order == 0) {
        j.value = s;
      } else if (order == 1) {
        for (int k = 0; k < D; ++k)
          if (a[k] == 1) j.slopes[k] = s * sigma[k];
      } else {
        bend += std::abs(s) * multinomial(a) * power(sigma, a);
      }
    });
    if (thirdDerivatives_) {
      for (const auto& [a, u] : *thirdDerivatives_) bend += u * multinomial(a) * power(sigma, a);
    } else {
      contract(magnitudes_, D, 0, 3, bound, alpha, [&](const std::array<int, D>& a, double u) {
        if (orderOf(a) == 3) bend += u * multinomial(a) * power(sigma, a);
      });
    }
    // What the series leaves out: the terms trimmed (the sum E of their |c_k|) and the fit's
    // error, taken as terms of the same frequencies whose |c_k| sum to `margin_`. Along every
    // line in the box, |d^n/dt^n| of them ≤ e (Σ_a J_a σ_a)^n, J_a an axis's degree before trim
    // (|y| ≤ 1 over the grid for a position's y^k: its n-th derivative ≤ kⁿ).
    const double e = trimmed_ + margin_;
    double reach = 0;
    for (int a = 0; a < D; ++a) reach += axes_[a].fullDegree * sigma[a];
    j.valueError = e;
    j.slopeError = e * reach;
    j.bend = bend + e * reach * reach;
    j.size = std::abs(j.value) + j.valueError + j.slope() + j.slopeError + 0.5 * j.bend;
    j.rate = j.slope() + j.slopeError + 2 * j.bend;
    return j;
  }

 private:
  /// Where every axis is an angle and the series' terms of its highest frequencies are rounding
  /// alone (each below 1e-12 of the sum of all |c_k|: the hexapod's det D_ω, of degree 6 in R by
  /// its rows, is of degree 3 in each angle), drops them, keeping their sum E for the bounds.
  void trim(double terms) {
    for (int a = 0; a < D; ++a) axes_[a].fullDegree = axes_[a].degree;
    for (int a = 0; a < D; ++a)
      if (!axes_[a].trigonometric) return;
    std::array<int, D> keep;
    for (int a = 0; a < D; ++a) keep[a] = 0;
    for (std::size_t k = 0; k < coefficients_.size(); ++k) {
      if (!(magnitudes_[k] > 1e-12 * terms)) continue;
      for (int a = 0, rest = static_cast<int>(k); a < D; rest /= axes_[a].count, ++a)
        keep[a] = std::max(keep[a], (rest % axes_[a].count + 1) / 2);
    }
    std::array<int, D> count;
    int kept = 1;
    for (int a = 0; a < D; ++a) {
      count[a] = 2 * keep[a] + 1;
      kept *= count[a];
    }
    if (kept == static_cast<int>(coefficients_.size())) return;
    std::vector<double> coefficients(static_cast<std::size_t>(kept), 0.0);
    for (std::size_t k = 0; k < coefficients_.size(); ++k) {
      int index = 0, stride = 1;
      bool inside = true;
      for (int a = 0, rest = static_cast<int>(k); a < D; rest /= axes_[a].count, ++a) {
        const int i = rest % axes_[a].count;
        inside = inside && i < count[a];
        index += i * stride;
        stride *= count[a];
      }
      if (inside)
        coefficients[static_cast<std::size_t>(index)] = coefficients_[k];
      else
        trimmed_ += magnitudes_[k];
    }
    for (int a = 0; a < D; ++a) {
      axes_[a].degree = keep[a];
      axes_[a].count = count[a];
    }
    coefficients_ = std::move(coefficients);
    magnitudes_.resize(coefficients_.size());
    for (std::size_t k = 0; k < coefficients_.size(); ++k)
      magnitudes_[k] = std::abs(coefficients_[k]);
  }

  /// One axis's basis: s^k (k ≤ degree), or 1, cos jy, sin jy (k = 0, 2j − 1, 2j; j ≤ degree).
  struct Axis {
    bool trigonometric = false;
    int degree = 0, count = 0;
    int fullDegree = 0;            ///< before trim: the bound on the degree
    double middle = 0, scale = 1;  ///< x = middle + scale · y

    /// The order-th derivative of basis function k at y.
    double basis(int k, int order, double y) const {
      if (!trigonometric) {
        if (order > k) return 0;
        double factor = 1;
        for (int j = 0; j < order; ++j) factor *= k - j;
        return factor * std::pow(y, k - order);
      }
      if (k == 0) return order == 0 ? 1 : 0;
      const int j = (k + 1) / 2;
      const double phase =
          y * j + order * std::numbers::pi / 2 + (k % 2 == 0 ? -std::numbers::pi / 2 : 0);
      return std::pow(j, order) * std::cos(phase);
    }
    /// basis(k, order, y) for orders 0 to 2 (order 3: 0) in `at`, and bounds on |each| over
    /// [y − σ, y + σ] for orders 0 to 3 in `bound` (jⁿ for cos jy and sin jy,
    /// k!/(k − n)! (|y| + σ)^{k−n} for y^k), without basis's powers and cosines (cos jy and
    /// sin jy by the angle-sum recurrence).
    void tables(double y, double sigma, std::array<std::vector<double>, 4>& at,
                std::array<std::vector<double>, 4>& bound) const {
      const std::size_t n = static_cast<std::size_t>(count);
      for (int order = 0; order < 4; ++order) {
        at[order].assign(n, 0.0);
        bound[order].assign(n, 0.0);
      }
      if (!trigonometric) {
        const double far = std::abs(y) + sigma;
        std::array<double, 16> yPower{1}, farPower{1};
        for (int k = 1; k < count; ++k) {
          yPower[k] = yPower[k - 1] * y;
          farPower[k] = farPower[k - 1] * far;
        }
        for (int k = 0; k < count; ++k) {
          double factor = 1;
          for (int order = 0; order <= std::min(k, 3); ++order) {
            if (order < 3) at[order][static_cast<std::size_t>(k)] = factor * yPower[k - order];
            bound[order][static_cast<std::size_t>(k)] = factor * farPower[k - order];
            factor *= k - order;
          }
        }
        return;
      }
      at[0][0] = bound[0][0] = 1;
      const double c1 = std::cos(y), s1 = std::sin(y);
      double c = 1, sn = 0;
      for (int j = 1; j <= degree; ++j) {
        const double next = c * c1 - sn * s1;
        sn = sn * c1 + c * s1;
        c = next;
        const std::size_t cosine = static_cast<std::size_t>(2 * j - 1), sine = cosine + 1;
        // d/dy (cos, sin) = j (−sin, cos)
        const double jj = static_cast<double>(j);
        at[0][cosine] = c;
        at[0][sine] = sn;
        at[1][cosine] = -jj * sn;
        at[1][sine] = jj * c;
        at[2][cosine] = -jj * jj * c;
        at[2][sine] = -jj * jj * sn;
        double power = 1;
        for (int order = 0; order < 4; ++order, power *= jj)
          bound[order][cosine] = bound[order][sine] = power;
      }
    }
  };

  /// Σ_k t_k Π_a table[a][α_a][k_a] for every α with |α| ≤ most, axis by axis from the last
  /// (the slowest in t's order), each handed to `out` with its α.
  template <typename Out>
  void contract(const std::vector<double>& t, int axes, int used, int most,
                const std::array<std::array<std::vector<double>, 4>, D>& table,
                std::array<int, D>& alpha, const Out& out) const {
    if (axes == 0) {
      out(alpha, t[0]);
      return;
    }
    const int a = axes - 1, n = axes_[a].count;
    const std::size_t stride = t.size() / static_cast<std::size_t>(n);
    std::vector<double> reduced(stride);
    for (int order = 0; used + order <= most; ++order) {
      const std::vector<double>& row = table[a][order];
      std::fill(reduced.begin(), reduced.end(), 0.0);
      for (int k = 0; k < n; ++k) {
        const double w = row[static_cast<std::size_t>(k)];
        if (w == 0) continue;
        const double* block = t.data() + static_cast<std::size_t>(k) * stride;
        for (std::size_t i = 0; i < stride; ++i) reduced[i] += w * block[i];
      }
      alpha[a] = order;
      contract(reduced, axes - 1, used + order, most, table, alpha, out);
    }
    alpha[a] = 0;
  }
  double value(const VecD& y) const {
    std::array<std::array<std::vector<double>, 4>, D> at;
    for (int a = 0; a < D; ++a) {
      at[a][0].resize(static_cast<std::size_t>(axes_[a].count));
      for (int k = 0; k < axes_[a].count; ++k)
        at[a][0][static_cast<std::size_t>(k)] = axes_[a].basis(k, 0, y[a]);
    }
    double result = 0;
    std::array<int, D> alpha{};
    contract(coefficients_, D, 0, 0, at, alpha, [&](const auto&, double s) { result = s; });
    return result;
  }
  static int orderOf(const std::array<int, D>& a) {
    int order = 0;
    for (int j = 0; j < D; ++j) order += a[j];
    return order;
  }
  /// |α|! / α!: the ordered tuples of axes with α_a of axis a.
  static double multinomial(const std::array<int, D>& a) {
    double m = 1;
    for (int j = 1; j <= orderOf(a); ++j) m *= j;
    for (int j = 0; j < D; ++j)
      for (int i = 2; i <= a[j]; ++i) m /= i;
    return m;
  }
  static double power(const VecD& s, const std::array<int, D>& e) {
    double x = 1;
    for (int j = 0; j < D; ++j) x *= std::pow(s[j], e[j]);
    return x;
  }

  /// Where every axis is an angle, the bounds on |∂^α f| (|α| = 3) are the same over every box
  /// (jⁿ for cos jy and sin jy): tabulated once.
  void tabulateThirdDerivatives() {
    for (int a = 0; a < D; ++a)
      if (!axes_[a].trigonometric) return;
    std::array<std::array<std::vector<double>, 4>, D> at, bound;
    for (int a = 0; a < D; ++a) axes_[a].tables(0, 0, at[a], bound[a]);
    std::vector<std::pair<std::array<int, D>, double>> table;
    std::array<int, D> alpha{};
    contract(magnitudes_, D, 0, 3, bound, alpha, [&](const std::array<int, D>& a, double u) {
      if (orderOf(a) == 3) table.push_back({a, u});
    });
    thirdDerivatives_ = std::move(table);
  }

  std::array<Axis, D> axes_;
  std::optional<std::vector<std::pair<std::array<int, D>, double>>> thirdDerivatives_;
  std::vector<double> coefficients_, magnitudes_;  ///< axis 0's index varies fastest
  double margin_ = 0;
  double trimmed_ = 0;  ///< the sum of the |c_k| trimmed
};

/// det D_ω of a family whose legs' square roots make it a series (Mechanism::RadicalForm: the
/// spherical 3-RRR's), and the legs' margins of reach Δ_i, each Δ_i and T_S fitted once as a
/// GridSeries. Over a box where every Δ_i > 0, F = det D_ω · N = Σ_S (Π_{i∈S} C_ii) T_S with
/// C_ii = ±√Δ_i is bounded by BoxJet's sums, products and square roots, and its tests are det
/// D_ω's: N > 0 there, so F's zeros are det D_ω's, and where det D_ω and its gradient are zero so
/// are F and F's. Over a box near leg i's boundary of reach (Δ_i's least over it below half its
/// value at the centre, or of no sign), where √Δ_i's derivatives grow without bound,
/// F = Σ_A (Π_{i∈A} C_ii) G_A over the subsets A of such legs, with C_ii within ±[√max(0, min
/// Δ_i), √max Δ_i]: F's range from those of G_A and C_ii, if it excludes 0, proves F ≠ 0 where
/// the legs reach (else the box is beside the boundary of reach).
template <int D>
class RadicalSeries {
 public:
  /// `terms`: the T_S too (det D_ω's; the reach needs the Δ_i alone).
  static std::optional<RadicalSeries> of(const GridDomain<D>& grid, const Mechanism& m,
                                         const Parametrisation& c, bool terms) {
    const Mechanism::RadicalForm form = m.typeIIRadicalForm();
    if (form.legs <= 0 || form.legs > kMaxLegs) return std::nullopt;
    RadicalSeries r;
    r.legs_ = form.legs;
    const std::string mode = m.workingMode();
    if (static_cast<int>(mode.size()) != form.legs) return std::nullopt;
    for (int i = 0; i < form.legs; ++i)
      r.signs_[static_cast<std::size_t>(i)] = mode[static_cast<std::size_t>(i)] == '-' ? -1 : 1;
    const int termCount = terms ? 1 << form.legs : 0;
    std::vector<double> radicands(static_cast<std::size_t>(form.legs));
    std::vector<double> values(static_cast<std::size_t>(1 << form.legs));
    const auto part = [&](bool radicand, int k) {
      return [&m, &radicands, &values, radicand, k](const Pose& pose) {
        m.typeIIRadicals(pose, radicands, values);
        return (radicand ? radicands : values)[static_cast<std::size_t>(k)];
      };
    };
    for (int i = 0; i < form.legs; ++i) {
      std::optional<GridSeries<D>> s =
          GridSeries<D>::fit(grid, m, c, 0, form.radicandDegree, false, part(true, i));
      if (!s) return std::nullopt;
      r.radicands_.push_back(std::move(*s));
    }
    for (int k = 0; k < termCount; ++k) {
      std::optional<GridSeries<D>> s =
          GridSeries<D>::fit(grid, m, c, 0, form.termDegree, true, part(false, k));
      if (!s) return std::nullopt;
      r.terms_.push_back(std::move(*s));
    }
    return r;
  }

  /// det D_ω's tests over a box.
  BoxVerdict detDOmegaVerdict(const Eigen::Matrix<double, D, 1>& centre,
                              const Eigen::Matrix<double, D, 1>& half) const {
    std::array<BoxJet<D>, kMaxLegs> delta, root;
    std::array<Interval, kMaxLegs> range;  // C_ii's over the box (where the legs reach)
    int near = 0;  // the legs near their boundary of reach over the box, as bits
    for (int i = 0; i < legs_; ++i) {
      const std::size_t leg = static_cast<std::size_t>(i);
      delta[leg] = radicands_[leg].jet(centre, half);
      // Out of reach throughout (below solveLeg's rounding): no value there.
      if (delta[leg].highest() < -kReachRounding) return BoxVerdict::NoZero;
      const double least = delta[leg].lowest(), sign = signs_[leg];
      const double from = std::sqrt(std::max(0.0, least));
      const double to = std::sqrt(std::max(0.0, delta[leg].highest()));
      range[leg] = sign > 0 ? Interval{from, to} : Interval{-to, -from};
      // A leg whose Δ_i stays within a factor of 3 over the box is bounded by its square root's
      // derivatives; nearer its boundary, where they grow as Δ_i^{-3/2}, by C_ii's range.
      if (least > 0 && least >= delta[leg].value - least)
        root[leg] = sign * squareRoot(delta[leg], least);
      else
        near |= 1 << i;
    }
    std::array<BoxJet<D>, 1 << kMaxLegs> t;
    for (int s = 0; s < (1 << legs_); ++s)
      t[static_cast<std::size_t>(s)] = terms_[static_cast<std::size_t>(s)].jet(centre, half);
    // With the legs of `ranged` by C_ii's range, the others by √Δ_i's derivatives: F's tests, or
    // where a leg is ranged, whether F's range excludes 0.
    const auto tests = [&](int ranged) {
      // G_A = Σ over S with S ∩ ranged = A of Π_{i∈S∖A} C_ii T_S (F itself where A = ∅ = ranged).
      std::array<BoxJet<D>, 1 << kMaxLegs> g{};
      for (int s = 0; s < (1 << legs_); ++s) {
        BoxJet<D> term = t[static_cast<std::size_t>(s)];
        for (int i = 0; i < legs_; ++i)
          if ((s & (1 << i)) && !(ranged & (1 << i)))
            term = root[static_cast<std::size_t>(i)] * term;
        g[static_cast<std::size_t>(s & ranged)] = g[static_cast<std::size_t>(s & ranged)] + term;
      }
      if (ranged == 0) return verdictOf(g[0]);
      Interval f{0, 0};
      for (int a = 0; a < (1 << legs_); ++a) {
        if ((a & ranged) != a) continue;
        Interval product{g[static_cast<std::size_t>(a)].lowest(),
                         g[static_cast<std::size_t>(a)].highest()};
        for (int i = 0; i < legs_; ++i)
          if (a & (1 << i)) product = product * range[static_cast<std::size_t>(i)];
        f = f + product;
      }
      if (f.low > 0 || f.high < 0) return BoxVerdict::NoZero;
      if (ranged & (ranged - 1)) return BoxVerdict::Undecided;  // two legs or more
      // One leg near its boundary: F = G_∅ + C_ii G_i, and along δ = the signs of Δ_i's slopes
      // (a corner of the box), dF/dt = (∇G_∅ + C_ii ∇G_i)·δ + G_i (∇Δ_i·δ) / (2 C_ii). Where G_i
      // is of one sign and ∇Δ_i·δ > 0 over the box, the last term is of one sign, and at least
      // min|G_i| min(∇Δ_i·δ) / (2 max|C_ii|); if that exceeds the rest's bound, F is monotone
      // along δ where the leg reaches: every zero there is one where F changes sign.
      const int leg = std::countr_zero(static_cast<unsigned>(ranged));
      const BoxJet<D>& d = delta[static_cast<std::size_t>(leg)];
      const BoxJet<D>& alone = g[0];
      const BoxJet<D>& with = g[static_cast<std::size_t>(ranged)];
      Eigen::Matrix<double, D, 1> direction;
      for (int a = 0; a < D; ++a) direction[a] = d.slopes[a] < 0 ? -1 : 1;
      // Along δ at any point of the box, |∇h·δ| ≤ |slopes·δ| + their error + 2 K (polarisation).
      const auto along = [&](const BoxJet<D>& h) {
        return std::abs(h.slopes.dot(direction)) + h.slopeError + 2 * h.bend;
      };
      const double least = std::min(std::abs(with.lowest()), std::abs(with.highest()));
      const double rise = d.slope() - d.slopeError - 2 * d.bend;  // ∇Δ_i·δ from below
      const double largest = std::sqrt(std::max(0.0, d.highest()));
      if (largest > 0 && with.lowest() * with.highest() > 0 && rise > 0 &&
          least * rise > 2 * largest * (along(alone) + largest * along(with)))
        return BoxVerdict::NoTouch;
      return BoxVerdict::Undecided;
    };
    const BoxVerdict verdict = tests(near);
    if (verdict != BoxVerdict::Undecided) return verdict;
    // The square roots' bends, where Δ_i varies by much over the box, can be far larger than
    // their ranges make F's: every leg by its range.
    const int all = (1 << legs_) - 1;
    if (near != all && tests(all) == BoxVerdict::NoZero) return BoxVerdict::NoZero;
    return BoxVerdict::Undecided;
  }

  /// The reach's (min_i Δ_i) tests over a box, as boxVerdict's from the legs' margins; where
  /// several legs' margins may be zero in the box, whether all of them rise along one direction δ
  /// (the sum of their slopes' unit vectors, scaled to a box's half-widths at most) over the
  /// whole box: then so does their least, whose zeros there all change sign along δ.
  BoxVerdict reachVerdict(const Eigen::Matrix<double, D, 1>& centre,
                          const Eigen::Matrix<double, D, 1>& half) const {
    std::array<BoxJet<D>, kMaxLegs> zeroed;  // the legs whose margin may be zero in the box
    int undecided = 0;
    bool noTouch = true;
    for (int i = 0; i < legs_; ++i) {
      const BoxJet<D> delta = radicands_[static_cast<std::size_t>(i)].jet(centre, half);
      const BoxVerdict v = verdictOf(delta);
      if (v == BoxVerdict::NoZero) {
        // A margin negative throughout: the reach, their least, is too, and has no zero.
        if (delta.value < 0) return BoxVerdict::NoZero;
        continue;
      }
      zeroed[static_cast<std::size_t>(undecided++)] = delta;
      noTouch = noTouch && v != BoxVerdict::Undecided;
    }
    if (undecided == 0) return BoxVerdict::NoZero;
    if (undecided == 1) return noTouch ? BoxVerdict::NoTouch : BoxVerdict::Undecided;
    Eigen::Matrix<double, D, 1> direction = Eigen::Matrix<double, D, 1>::Zero();
    for (int k = 0; k < undecided; ++k) {
      const BoxJet<D>& z = zeroed[static_cast<std::size_t>(k)];
      if (!(z.slopes.norm() > 0)) return BoxVerdict::Undecided;
      direction += z.slopes.normalized();  // the bisector, in half-widths
    }
    const double largest = direction.cwiseAbs().maxCoeff();
    if (!(largest > 0)) return BoxVerdict::Undecided;
    direction /= largest;
    // Along δ (|δ_a| ≤ 1 in half-widths), d/dt at any point of the box ≥ slopes·δ − their error
    // − 2 K (polarisation, as the second test).
    for (int k = 0; k < undecided; ++k) {
      const BoxJet<D>& z = zeroed[static_cast<std::size_t>(k)];
      if (!(z.slopes.dot(direction) - z.slopeError - 2 * z.bend > 0)) return BoxVerdict::Undecided;
    }
    return BoxVerdict::NoTouch;
  }

 private:
  static constexpr int kMaxLegs = 3;
  int legs_ = 0;
  std::array<int, kMaxLegs> signs_{};
  std::vector<GridSeries<D>> radicands_, terms_;
};

/// The bounds certifyGrid takes over a grid: det Q's series, or det D_ω's and the reach's by the
/// legs' square roots; nothing where neither is.
template <int D>
struct SeriesBounds {
  GridDomain<D> grid;
  Field field;
  const Mechanism* m;
  const Parametrisation* c;
  std::optional<GridSeries<D>> detQ;
  std::optional<RadicalSeries<D>> radical;

  /// `radicalDetDOmega`: det D_ω by the legs' square roots too (else the reach's alone).
  static SeriesBounds of(const GridDomain<D>& grid, Field field, const Mechanism& m,
                         const Parametrisation& c, bool radicalDetDOmega) {
    SeriesBounds b{grid, field, &m, &c, GridSeries<D>::of(grid, field, m, c), std::nullopt};
    const bool detDOmega = field == Field::DetDOmega && radicalDetDOmega;
    if (!b.detQ && (detDOmega || field == Field::Reach))
      b.radical = RadicalSeries<D>::of(grid, m, c, detDOmega);
    return b;
  }
  bool any() const { return detQ || radical; }
  BoxVerdict verdict(const Eigen::Matrix<double, D, 1>& centre,
                     const Eigen::Matrix<double, D, 1>& half) const {
    if (detQ) return detQ->verdict(centre, half);
    if (field == Field::Reach) return radical->reachVerdict(centre, half);
    return radical->detDOmegaVerdict(centre, half);
  }
  /// Whether a box that det D_ω's bounds by the legs' square roots leave undecided is beside the
  /// boundary of reach: its centre out of reach, or the boundary's nearest orientation within 16
  /// of the box's turns (boxVerdict's band).
  bool besideReach(const Eigen::Matrix<double, D, 1>& centre,
                   const Eigen::Matrix<double, D, 1>& half) const {
    if (!radical || field == Field::Reach) return false;
    const BoxMotion b = boxMotion(*m, *c, grid.box(centre, half));
    const std::optional<ReachBoundary> boundary = m->nearestReachBoundary(b.centre.pose);
    return !boundary || boundary->angle <= kBesideReach * b.motion.spread;
  }
};

/// `plane`: det D_ω by the legs' square roots where it is no series, and else the boxes' bounds
/// from the pose's motion (boxVerdict); in a volume, nothing is certified but by det Q's series
/// and the reach's. (The square roots' bounds, whose derivatives grow as Δ_i^{-3/2} beside the
/// boundary of reach, split the boxes along its surfaces so far that spherical-3rrr-volume took
/// 16 M boxes and 3 minutes at 1e-3 of its ranges.)
template <int D>
Certificate<D> certifyGrid(const GridDomain<D>& grid, Field field, const Mechanism& m,
                           const Parametrisation& c, double finestFraction, long workLimit,
                           bool plane) {
  using VecD = Eigen::Matrix<double, D, 1>;
  using Box = CertificateBox<D>;
  Certificate<D> certificate;
  // Where det D_ω is a series in the grid's coordinates, its bounds are near exact.
  const SeriesBounds<D> series = SeriesBounds<D>::of(grid, field, m, c, plane);
  certificate.bounded = series.any() || (plane && hasBoxBounds(field, m));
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
  std::atomic<long> work = 0;
  std::atomic<bool> stopped = false;
  // Whether every box of `box`'s splits down to `levels` below it is decided (each counted in
  // `examined` and as work: past the work limit, not).
  const auto decidedWithin = [&](const Box& box, int levels, long& examined) {
    std::vector<std::pair<Box, int>> stack{{box, 0}};
    while (!stack.empty()) {
      const auto [b, level] = stack.back();
      stack.pop_back();
      if (level > 0) {
        if (++work > workLimit) {
          stopped = true;
          return false;
        }
        ++examined;
        if (series.verdict(b.centre, b.half) != BoxVerdict::Undecided) continue;
      }
      if (level == levels) return false;
      const VecD half = 0.5 * b.half;
      for (int k = 0; k < (1 << D); ++k) {
        VecD offset;
        for (int a = 0; a < D; ++a) offset[a] = k & (1 << a) ? half[a] : -half[a];
        stack.push_back({Box{b.centre + offset, half}, level + 1});
      }
    }
    return true;
  };
  std::vector<std::vector<Box>> left(static_cast<std::size_t>(blocks));
  std::vector<long> counted(static_cast<std::size_t>(blocks), 0);
  // Blocks handed out one at a time: their work differs by orders of magnitude.
  std::atomic<int> next = 0;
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
        if (series.any()) {
          if (series.verdict(box.centre, box.half) != BoxVerdict::Undecided) continue;
          if (level == depth) nearReach = series.besideReach(box.centre, box.half);
        } else {
          if (boxVerdict(field, m, c, grid.box(box.centre, box.half), &nearReach) !=
              BoxVerdict::Undecided)
            continue;
        }
        // A box of the finest size beside the boundary of reach, where the square roots' bounds
        // need boxes a few times smaller than elsewhere: decided if its quarters' quarters (to
        // 1/16 of its side) all are; else undecided at the finest size.
        if (level == depth && nearReach && series.radical &&
            decidedWithin(box, kBesideReachLevels, counted[static_cast<std::size_t>(b)]))
          continue;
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

namespace {

GridDomain<2> gridOf(const Plane& plane) {
  return {Vec2(plane.uRange[0], plane.vRange[0]),
          Vec2(plane.uRange[1] - plane.uRange[0], plane.vRange[1] - plane.vRange[0]),
          {plane.uCount() - 1, plane.vCount() - 1},
          {plane.uAxis(), plane.vAxis()},
          plane.at,
          plane.coordinateCount,
          plane.discRadiusDeg};
}

}  // namespace

PlaneCertificate certifyPlane(const Plane& plane, Field field, const Mechanism& m,
                              const Parametrisation& c, double finestFraction, long workLimit) {
  return certifyGrid<2>(gridOf(plane), field, m, c, finestFraction, workLimit, true);
}

std::optional<std::vector<BoxVerdict>> seriesVerdicts(const Plane& plane, Field field,
                                                      const Mechanism& m, const Parametrisation& c,
                                                      const std::vector<PlaneBox>& boxes) {
  const SeriesBounds<2> series = SeriesBounds<2>::of(gridOf(plane), field, m, c, true);
  if (!series.any()) return std::nullopt;
  std::vector<BoxVerdict> verdicts;
  for (const PlaneBox& box : boxes) verdicts.push_back(series.verdict(box.centre, box.half));
  return verdicts;
}

std::vector<std::vector<int>> undecidedClusters(const PlaneCertificate& certificate,
                                                const Plane& plane) {
  return clustersOf<2>(certificate, Vec2(plane.uRange[0], plane.vRange[0]));
}

VolumeCertificate certifyVolume(const Volume& volume, Field field, const Mechanism& m,
                                const Parametrisation& c, double finestFraction, long workLimit) {
  GridDomain<3> grid{
      Vec3(volume.ranges[0][0], volume.ranges[1][0], volume.ranges[2][0]),
      Vec3(volume.ranges[0][1] - volume.ranges[0][0], volume.ranges[1][1] - volume.ranges[1][0],
           volume.ranges[2][1] - volume.ranges[2][0]),
      {volume.count(0) - 1, volume.count(1) - 1, volume.count(2) - 1},
      volume.axes,
      volume.at,
      volume.coordinateCount,
      volume.ballRadiusDeg};
  return certifyGrid<3>(grid, field, m, c, finestFraction, workLimit, false);
}

std::vector<std::vector<int>> undecidedClusters(const VolumeCertificate& certificate,
                                                const Volume& volume) {
  return clustersOf<3>(certificate,
                       Vec3(volume.ranges[0][0], volume.ranges[1][0], volume.ranges[2][0]));
}

}  // namespace loci
