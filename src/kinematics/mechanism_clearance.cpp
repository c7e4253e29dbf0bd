/// @file mechanism_clearance.cpp
#include "kinematics/mechanism_clearance.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>
#include <stdexcept>
#include <vector>

#include "kinematics/rotation.hpp"

namespace loci {
namespace {

constexpr double kPi = std::numbers::pi;

template <int D>
using VecD = Eigen::Matrix<double, D, 1>;
template <int D>
using MatD = Eigen::Matrix<double, D, D>;

template <int D>
struct Local {
  double value;
  VecD<D> gradient;
};

/// What a field's bounds say of a cell: that it holds no zero, and a bound on |f''| along every
/// straight line in it.
struct CellTest {
  bool cleared;
  double bend;
};

/// The second-order test: f within ½ K s² of its linear model, which keeps away from zero.
template <int D>
bool clearedBySecondOrder(const Local<D>& e, double s, double bend) {
  return std::abs(e.value) > e.gradient.norm() * s + 0.5 * bend * s * s;
}

/// A turn by r: exp([r]×) for three components, about z for one.
template <int D>
Mat3 turnOf(const VecD<D>& r) {
  if constexpr (D == 3)
    return rotationExp(r);
  else
    return Eigen::AngleAxisd(r[0], Vec3::UnitZ()).toRotationMatrix();
}

/// det D_ω over the orientations R(r) R0 at a fixed position (mechanism_clearance.hpp).
template <int D>
class OrientationField {
 public:
  OrientationField(const Mechanism& m, const Pose& pose) : m_(m), pose_(pose) {
    MotionBound still{pose.position, pose.position, 0, 0, 0};
    accept_ = 1e-13 * typeIIDeterminantBound(m, still).value;
  }

  Local<D> at(const VecD<D>& r) const {
    const Pose pose{pose_.position, turnOf<D>(r) * pose_.rotation};
    const SquareMatrix q = m_.typeIIMatrix(pose);
    const SquareMatrix adjugate = adjugateOf(q);
    const int first = m_.positionColumns();
    Local<D> l{q.determinant(), VecD<D>::Zero()};
    for (int j = 0; j < D; ++j) {
      PoseVector twist = PoseVector::Zero(m_.dof());
      twist[first + j] = 1;
      l.gradient[j] = typeIIDeterminantRate(m_, pose, adjugate, twist);
    }
    if constexpr (D == 3) l.gradient = leftJacobian(r).transpose() * l.gradient;
    return l;
  }

  /// A cell of radius s about r_c. On a line r_c + t u (|u| = 1) the orientation turns at most
  /// at rate 1 with the acceleration clearance.hpp bounds (none about one axis), and every
  /// orientation of the cell is within s of its centre's: typeIIMotionTest's bounds over it,
  /// then the second-order test with its bend.
  CellTest cell(const VecD<D>& centre, double s, const Local<D>& e) const {
    const double far = centre.norm() + s;
    double acceleration = 0;
    if constexpr (D == 3)
      acceleration = far < 1e-4 ? 0.5 + far : ((far - 1) * std::exp(far) + 1) / (far * far);
    const Pose pose{pose_.position, turnOf<D>(centre) * pose_.rotation};
    const MotionBound motion{pose_.position, pose_.position, 0, 1, acceleration, pose.rotation, s};
    const TypeIIMotionTest test = typeIIMotionTest(m_, m_.typeIIMatrix(pose), motion, s);
    if (test.nonsingular) return {true, test.bend};
    return {clearedBySecondOrder(e, s, test.bend), test.bend};
  }

  double accept(const VecD<D>&) const { return accept_; }

 private:
  const Mechanism& m_;
  Pose pose_;
  double accept_;
};

/// det D_ω at a fixed orientation as a polynomial of the offset h = (p − p0) / ℓ, over its
/// value's size about p0: monomials of total degree at most Mechanism::positionDegree, fitted
/// by least squares to the values at the grid {−1, −½, 0, ½, 1}^D (exact: the residual is
/// rounding, checked).
template <int D>
class PositionField {
 public:
  PositionField(const Mechanism& m, const Pose& pose, double length) {
    degree_ = m.positionDegree();
    for (int total = 0; total <= degree_; ++total) addExponents(total, 0, {}, total);
    constexpr int kNodes = 5;
    const int points = static_cast<int>(std::pow(kNodes, D));
    Eigen::MatrixXd vandermonde(points, static_cast<Eigen::Index>(exponents_.size()));
    Eigen::VectorXd values(points);
    for (int k = 0; k < points; ++k) {
      VecD<D> h;
      for (int j = 0, rest = k; j < D; ++j, rest /= kNodes) h[j] = -1 + 0.5 * (rest % kNodes);
      Pose at = pose;
      at.position.head<D>() += length * h;
      values[k] = m.kinematics(at).detDOmega;
      for (std::size_t b = 0; b < exponents_.size(); ++b)
        vandermonde(k, static_cast<Eigen::Index>(b)) = monomial(b, h);
    }
    scale_ = values.cwiseAbs().maxCoeff();
    if (scale_ > 0) values /= scale_;
    const Eigen::VectorXd fitted = vandermonde.colPivHouseholderQr().solve(values);
    if (!((vandermonde * fitted - values).cwiseAbs().maxCoeff() <= 1e-10))  // NaN too
      throw std::logic_error("det D_omega is not a polynomial of degree " +
                             std::to_string(degree_) + " in the position");
    coefficients_.assign(fitted.data(), fitted.data() + fitted.size());
    for (std::size_t b = 0; b < exponents_.size(); ++b)
      if (order(b) == 3) cubicSize_ += std::abs(coefficients_[b]);
  }

  double scale() const { return scale_; }

  Local<D> at(const VecD<D>& h) const {
    Local<D> l{0, VecD<D>::Zero()};
    for (std::size_t b = 0; b < exponents_.size(); ++b) {
      l.value += coefficients_[b] * monomial(b, h);
      for (int j = 0; j < D; ++j)
        if (exponents_[b][j] > 0)
          l.gradient[j] += coefficients_[b] * exponents_[b][j] * monomial(b, h, j);
    }
    return l;
  }

  /// A cell of radius s about c: the second-order test with |u·H(x) u| ≤ ‖H(c)‖_F + |D³P| s over
  /// the ball, |D³P[u, u, w]| ≤ 6 Σ |a_β| (|β| = 3).
  CellTest cell(const VecD<D>& centre, double s, const Local<D>& e) const {
    MatD<D> hessian = MatD<D>::Zero();
    for (std::size_t b = 0; b < exponents_.size(); ++b)
      for (int i = 0; i < D; ++i)
        for (int j = 0; j < D; ++j) {
          std::array<int, 3> power = exponents_[b];
          double factor = power[i]--;
          if (factor <= 0) continue;
          factor *= power[j]--;
          if (factor <= 0) continue;
          double term = coefficients_[b] * factor;
          for (int k = 0; k < D; ++k) term *= std::pow(centre[k], power[k]);
          hessian(i, j) += term;
        }
    const double bend = hessian.norm() + 6 * cubicSize_ * s;
    return {clearedBySecondOrder(e, s, bend), bend};
  }

  /// Rounding's level at h: of the sum of the terms' sizes there.
  double accept(const VecD<D>& h) const {
    double size = 0;
    for (std::size_t b = 0; b < exponents_.size(); ++b)
      size += std::abs(coefficients_[b] * monomial(b, h));
    return 1e-13 * std::max(size, 1.0);
  }

  /// Whether no h at all can be a zero, given none within `radius`: P (of the family's degree
  /// 2 at most) a non-zero constant, or a quadratic whose quadratic part is definite of the
  /// constant's sign, so that sign(k) P ≥ λ |h|² − |g| |h| + |k| > 0 beyond |g| / λ.
  bool provedNoneBeyond(double radius) const {
    constexpr double zero = 1e-10;
    if (degree_ > 2) return false;  // a cubic's small coefficients may still be real ones
    double k = 0;
    VecD<D> g = VecD<D>::Zero();
    MatD<D> q = MatD<D>::Zero();
    for (std::size_t b = 0; b < exponents_.size(); ++b) {
      const std::array<int, 3>& e = exponents_[b];
      const double a = coefficients_[b];
      if (order(b) == 0) k = a;
      for (int i = 0; i < D; ++i) {
        if (order(b) == 1 && e[i] == 1) g[i] = a;
        if (order(b) == 2 && e[i] == 2) q(i, i) = a;
        for (int j = i + 1; j < D; ++j)
          if (order(b) == 2 && e[i] == 1 && e[j] == 1) q(i, j) = q(j, i) = a / 2;
      }
    }
    if (!(std::abs(k) > zero)) return false;
    if (q.cwiseAbs().maxCoeff() <= zero) return g.norm() <= zero;  // a constant
    const double lambda =
        Eigen::SelfAdjointEigenSolver<MatD<D>>((k > 0 ? 1.0 : -1.0) * q).eigenvalues().minCoeff();
    if (!(lambda > zero)) return false;
    return g.norm() / lambda < radius;
  }

 private:
  void addExponents(int total, int axis, std::array<int, 3> e, int left) {
    if (axis == D - 1) {
      e[axis] = left;
      exponents_.push_back(e);
      return;
    }
    for (int n = left; n >= 0; --n) {
      e[axis] = n;
      addExponents(total, axis + 1, e, left - n);
    }
  }
  int order(std::size_t b) const { return exponents_[b][0] + exponents_[b][1] + exponents_[b][2]; }
  /// h^β, or ∂/∂h_j of it over β_j (`without` = j: the power of h_j one lower).
  double monomial(std::size_t b, const VecD<D>& h, int without = -1) const {
    double v = 1;
    for (int j = 0; j < D; ++j) v *= std::pow(h[j], exponents_[b][j] - (j == without ? 1 : 0));
    return v;
  }

  int degree_ = 0;
  std::vector<std::array<int, 3>> exponents_;
  std::vector<double> coefficients_;
  double scale_ = 0;
  double cubicSize_ = 0;
};

/// The nearest zero of a field f(r) to r = 0, within the cube [−half, half]^D
/// (mechanism_clearance.hpp; the steps as clearance.cpp's on SO(3)).
template <int D, typename Field>
class NearestZero {
 public:
  NearestZero(const Field& f, double tolerance) : f_(f), tolerance_(tolerance) {}

  struct Result {
    bool found = false;
    VecD<D> nearest = VecD<D>::Zero();
    double distance = 0;
    double lowerBound = 0;  ///< no zero is nearer (the work limit may leave it below distance)
    bool stopped = false;   ///< by the work limit
    /// The nearest cell left unproved because its bounds are unknown (beside a working mode's
    /// boundary of reach, where |C_ii| is rounding's); +∞ where none was.
    double unproved = std::numeric_limits<double>::infinity();
    long cellsVisited = 0;
  };

  /// The search, stopped after `workLimit` cells: then the nearest cell left bounds the rest;
  /// only zeros nearer than `within` are looked for (none found: none is).
  Result search(double half, long workLimit,
                double within = std::numeric_limits<double>::infinity()) const {
    Result result;
    const double atZero = f_.at(VecD<D>::Zero()).value;
    double bestDistance = std::min(half + tolerance_, within);
    std::priority_queue<Cell, std::vector<Cell>, std::greater<>> cells;
    cells.push({VecD<D>::Zero(), half, 0.0});
    while (!cells.empty()) {
      const Cell cell = cells.top();
      if (cell.distance >= bestDistance - tolerance_) break;
      if (result.cellsVisited >= workLimit) {
        result.stopped = true;
        result.lowerBound = cell.distance;
        result.distance = bestDistance;
        return result;
      }
      cells.pop();
      ++result.cellsVisited;
      const auto split = [&] {
        const double child = cell.half / 2;
        for (int corner = 0; corner < (1 << D); ++corner) {
          VecD<D> centre = cell.centre;
          for (int j = 0; j < D; ++j) centre[j] += (corner & (1 << j) ? child : -child);
          const double distance = (centre.cwiseAbs().array() - child).cwiseMax(0.0).matrix().norm();
          if (distance < bestDistance - tolerance_) cells.push({centre, child, distance});
        }
      };
      const Local<D> e = f_.at(cell.centre);
      if (std::isnan(e.value)) {
        // The centre out of a working mode's reach (beyond `within`): the part within is split on.
        if (cell.half > tolerance_ / 8) split();
        continue;
      }
      const double centreDistance = cell.centre.norm();
      const bool otherSign = (e.value > 0) != (atZero > 0) || e.value == 0;
      if (otherSign && centreDistance < bestDistance) {
        const VecD<D> nearest = descendToNearest(bisectRay(atZero, cell.centre));
        if (nearest.norm() < bestDistance) {
          result.nearest = nearest;
          bestDistance = nearest.norm();
          result.found = true;
        }
      }
      const double reach = std::sqrt(double(D)) * cell.half;
      const CellTest test = f_.cell(cell.centre, reach, e);
      if (!otherSign && test.cleared) continue;
      // A zero the linear model puts within the cell and nearer than the best: projected onto
      // and descended from, so that the best follows the surface where no centre crosses it.
      const double g2 = e.gradient.squaredNorm();
      if (!otherSign && g2 > 0 && std::abs(e.value) <= std::sqrt(g2) * reach) {
        VecD<D> candidate = cell.centre - (e.value / g2) * e.gradient;
        if (candidate.norm() < bestDistance && projectOntoZero(candidate) &&
            candidate.norm() < bestDistance) {
          candidate = descendToNearest(candidate);
          if (candidate.norm() < bestDistance) {
            result.nearest = candidate;
            bestDistance = candidate.norm();
            result.found = true;
          }
        }
      }
      if (!mayHoldNearerZero(e, cell.centre, reach, bestDistance - tolerance_, test.bend)) continue;
      if (cell.half <= tolerance_ / 8) {
        // Too small to split, yet not cleared: singular to within rounding. (Not where the
        // bounds are unknown: then the cell is where |C_ii| is rounding's, within about 1e-8 rad
        // of the boundary of reach, the singular pose `within` stands for; the lower bound stops
        // at it.)
        if (!std::isfinite(test.bend))
          result.unproved = std::min(result.unproved, cell.distance);
        else if (centreDistance < bestDistance) {
          result.nearest = cell.centre;
          bestDistance = centreDistance;
          result.found = true;
        }
        continue;
      }
      split();
    }
    result.distance = bestDistance;
    result.lowerBound = std::max(0.0, std::min(bestDistance - tolerance_, result.unproved));
    return result;
  }

 private:
  struct Cell {
    VecD<D> centre;
    double half;
    double distance;  ///< the least |r| over the cell
    bool operator>(const Cell& other) const { return distance > other.distance; }
  };

  /// A zero on the segment from 0 to r, given opposite signs at its ends.
  VecD<D> bisectRay(double atZero, const VecD<D>& r) const {
    double near = 0, far = 1;
    for (int step = 0; step < 60 && far - near > 1e-16; ++step) {
      const double middle = 0.5 * (near + far);
      const double value = f_.at(middle * r).value;
      ((value > 0) == (atZero > 0) && value != 0 ? near : far) = middle;
    }
    return far * r;
  }

  /// Newton's method along the gradient onto f = 0; false when it does not get there.
  bool projectOntoZero(VecD<D>& r) const {
    for (int step = 0; step < 8; ++step) {
      const Local<D> l = f_.at(r);
      if (std::abs(l.value) <= f_.accept(r)) return true;
      const double g2 = l.gradient.squaredNorm();
      if (!(g2 > 0)) return false;
      r -= (l.value / g2) * l.gradient;
    }
    return std::abs(f_.at(r).value) <= f_.accept(r);
  }

  MatD<D> hessianAt(const VecD<D>& r) const {
    const double h = 1e-5 * std::max(1.0, r.norm());
    MatD<D> hessian;
    for (int j = 0; j < D; ++j) {
      const VecD<D> step = h * VecD<D>::Unit(j);
      hessian.col(j) = (f_.at(r + step).gradient - f_.at(r - step).gradient) / (2 * h);
    }
    return 0.5 * (hessian + hessian.transpose());
  }

  /// From a zero, down to the nearest zero to the origin nearby: Newton's method on the
  /// Lagrange conditions r = λ ∇f, f = 0, or else the foot of the origin on the tangent plane,
  /// each step projected back onto f = 0 and kept only if |r| decreases.
  VecD<D> descendToNearest(VecD<D> r) const {
    if (!projectOntoZero(r)) return r;
    if constexpr (D == 1) {
      return r;  // on a line, the zero nearest the origin nearby is that one
    } else {
      for (int iteration = 0; iteration < 400; ++iteration) {
        const Local<D> l = f_.at(r);
        const double g2 = l.gradient.squaredNorm();
        if (!(g2 > 0)) break;
        const double multiplier = l.gradient.dot(r) / g2;
        const VecD<D> tangential = r - multiplier * l.gradient;
        if (tangential.norm() <= 1e-15 * std::max(r.norm(), 1e-300)) break;  // stationary
        Eigen::Matrix<double, D + 1, D + 1> kkt = Eigen::Matrix<double, D + 1, D + 1>::Zero();
        kkt.template topLeftCorner<D, D>() = MatD<D>::Identity() - multiplier * hessianAt(r);
        kkt.template block<D, 1>(0, D) = -l.gradient;
        kkt.template block<1, D>(D, 0) = l.gradient.transpose();
        Eigen::Matrix<double, D + 1, 1> residual;
        residual << tangential, l.value;
        const Eigen::Matrix<double, D + 1, 1> step = kkt.fullPivLu().solve(-residual);
        const VecD<D> newton = r + step.template head<D>();
        const VecD<D> foot = ((l.gradient.dot(r) - l.value) / g2) * l.gradient;
        bool improved = false;
        for (const VecD<D>& target : {newton, foot}) {
          if (!target.allFinite()) continue;
          for (double fraction = 1; fraction > 1.0 / 64 && !improved; fraction /= 2) {
            VecD<D> candidate = r + fraction * (target - r);
            if (projectOntoZero(candidate) && candidate.norm() < r.norm()) {
              r = candidate;
              improved = true;
            }
          }
          if (improved) break;
        }
        if (!improved) break;
      }
      return r;
    }
  }

  /// Whether a zero can lie within the distance s of the centre and nearer to 0 than
  /// `within`: f within ½ K s² of its linear model over the ball cut by |r| ≤ within
  /// (clearance.cpp's mayHoldNearerZero, with K = `bend`).
  bool mayHoldNearerZero(const Local<D>& e, const VecD<D>& centre, double s, double within,
                         double bend) const {
    const double remainder = 0.5 * bend * s * s;
    const double radius = centre.norm();
    double cut = s;
    if (radius > 0) cut = std::min(s, (within * within - radius * radius) / (2 * radius));
    if (cut < -s) return false;
    const VecD<D> radial = radius > 0 ? VecD<D>(centre / radius) : VecD<D>::Unit(0);
    const double alongRadial = e.gradient.dot(radial);
    const double across = (e.gradient - alongRadial * radial).norm();
    const double g = e.gradient.norm();
    const auto least = [&](double radialPart) {
      if (!(g > 0) || -s * radialPart / g <= cut) return -s * g;
      return radialPart * cut - across * std::sqrt(std::max(0.0, s * s - cut * cut));
    };
    const double low = e.value + least(alongRadial) - remainder;
    const double high = e.value - least(-alongRadial) + remainder;
    return low <= 0 && 0 <= high;
  }

  const Field& f_;
  double tolerance_;
};

constexpr double kPositionReach = 1024;  ///< characteristic lengths

template <int D>
PoseClearance orientationClearance(const Mechanism& m, const Parametrisation& p,
                                   const PoseVector& coordinates, const Pose& pose,
                                   double tolerance, long workLimit) {
  const OrientationField<D> field(m, pose);
  // A working mode's reach ends at its boundary (type I): det D_ω's zeros are looked for nearer.
  const std::optional<ReachBoundary> boundary = m.nearestReachBoundary(pose);
  const double within = boundary ? boundary->angle : std::numeric_limits<double>::infinity();
  using Result = typename NearestZero<D, OrientationField<D>>::Result;
  const Result found =
      boundary && m.typeIIOnlyAtTypeI()
          ? Result{}  // no type II zero nearer than type I (proved)
          : NearestZero<D, OrientationField<D>>(field, tolerance).search(kPi, workLimit, within);
  PoseClearance c;
  c.cellsVisited = found.cellsVisited;
  c.nearest = coordinates;
  const auto anglesOf = [&](const Mat3& rotation) {
    PoseVector q = coordinates;
    if constexpr (D == 3) {
      // The parametrisation's angles, each by whole turns within half of one of the pose's.
      const Vec3 angles = p.coordinatesInRangeDeg(rotation);
      for (int j = 0; j < 3; ++j) {
        const double given = coordinates[m.positionColumns() + j];
        q[m.positionColumns() + j] = angles[j] + 360 * std::round((given - angles[j]) / 360);
      }
    }
    return q;
  };
  if (boundary && !found.found) {  // the boundary of reach is the nearest singular pose
    c.distance = boundary->angle;
    c.lowerBound = found.stopped ? found.lowerBound
                   : m.typeIIOnlyAtTypeI()
                       ? boundary->angle
                       : std::max(0.0, std::min(boundary->angle - tolerance, found.unproved));
    c.settled = !found.stopped && c.lowerBound >= boundary->angle - tolerance;
    c.reachLeg = boundary->leg + 1;
    c.nearest = anglesOf(boundary->rotation);
    return c;
  }
  if (!found.found) {
    const bool exhausted = !found.stopped;
    c.outcome = exhausted ? PoseClearance::Outcome::NoneExists : PoseClearance::Outcome::NoneWithin;
    c.distance = c.lowerBound = c.searched = exhausted ? kPi : found.lowerBound;
    c.settled = exhausted;
    return c;
  }
  c.distance = found.distance;
  c.lowerBound = found.lowerBound;
  c.settled = !found.stopped && found.lowerBound >= found.distance - tolerance;
  if constexpr (D == 3)
    c.nearest = anglesOf(turnOf<D>(found.nearest) * pose.rotation);
  else
    c.nearest[m.positionColumns()] += degrees(found.nearest[0]);
  return c;
}

template <int D>
PoseClearance positionClearance(const Mechanism& m, const PoseVector& coordinates, const Pose& pose,
                                double tolerance, long workLimit) {
  const double length = m.characteristicLength();
  const PositionField<D> field(m, pose, length);
  PoseClearance c;
  c.nearest = coordinates;
  if (!(field.scale() > 0)) return c;  // singular at every position about the pose
  const auto found =
      NearestZero<D, PositionField<D>>(field, tolerance).search(kPositionReach, workLimit);
  c.cellsVisited = found.cellsVisited;
  if (!found.found) {
    const bool exhausted = !found.stopped;
    c.outcome = exhausted && field.provedNoneBeyond(kPositionReach)
                    ? PoseClearance::Outcome::NoneExists
                    : PoseClearance::Outcome::NoneWithin;
    c.searched = (exhausted ? kPositionReach : found.lowerBound) * length;
    c.settled = exhausted;
    c.distance = c.lowerBound = c.searched;
    return c;
  }
  c.distance = found.distance * length;
  c.lowerBound = found.lowerBound * length;
  c.settled = !found.stopped;
  for (int j = 0; j < D; ++j) c.nearest[j] += length * found.nearest[j];
  return c;
}

}  // namespace

PoseClearance poseClearance(const Mechanism& m, const Parametrisation& p,
                            const PoseVector& coordinates, ClearanceWithin within, double tolerance,
                            long workLimit) {
  if (!m.capabilities().clearance)
    throw std::invalid_argument("the family " + std::string(m.family()) + " has no clearance");
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw std::invalid_argument("poseClearance: the tolerance must be a number > 0");
  if (workLimit < 1) throw std::invalid_argument("poseClearance: the work limit must be ≥ 1 cell");
  const int positions = m.positionColumns(), angles = m.dof() - positions;
  const Pose pose = m.poseOf(p, coordinates).pose;
  if (!m.kinematics(pose).reachable)
    throw std::invalid_argument("the pose is out of reach of working mode " + m.workingMode() +
                                " (a leg cannot meet the platform's axis)");
  if (std::abs(m.normalisedDetDOmega(pose)) <= 1e-12) {  // singular here
    PoseClearance c;
    c.nearest = coordinates;
    return c;
  }
  if (within == ClearanceWithin::Orientation) {
    if (angles == 3) return orientationClearance<3>(m, p, coordinates, pose, tolerance, workLimit);
    if (angles == 1) return orientationClearance<1>(m, p, coordinates, pose, tolerance, workLimit);
  } else {
    if (positions == 3) return positionClearance<3>(m, coordinates, pose, tolerance, workLimit);
    if (positions == 2) return positionClearance<2>(m, coordinates, pose, tolerance, workLimit);
  }
  throw std::invalid_argument("a " + std::string(m.family()) + " pose has no " +
                              (within == ClearanceWithin::Position ? "position" : "orientation") +
                              " to search");
}

}  // namespace loci
