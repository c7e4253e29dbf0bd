/// @file clearance.cpp
#include "kinematics/clearance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <vector>

#include "kinematics/rotation.hpp"
#include "kinematics/singularity.hpp"

namespace loci {
namespace {

constexpr double kPi = std::numbers::pi;

/// The design with the pose folded in: R(r) B_i = exp([r]×) b_i for b_i = R0 B_i.
struct TurnedDesign {
  std::array<Vec3, 3> base;          ///< A_i
  std::array<Vec3, 3> platform;      ///< b_i = R0 B_i
  std::array<double, 3> rowBound{};  ///< 2 |A_i| |B_i|, the most |row i of D_ω| can be
  double hadamard = 1;               ///< H = Π 2 |A_i| |B_i| ≥ |det D_ω|
};

/// det D_ω at R = turn · R0 and its gradient in ω (R ← exp([ω]×) R), with the rows' lengths.
struct Evaluation {
  double value;
  Vec3 gradient;
  std::array<double, 3> rowNorm;
};

/// det D_ω = r_0 · (r_1 × r_2) for r_i = 2 A_i × w_i, w_i = R B_i (the rows of D_ω), and, as
/// d r_i = 2 A_i × (ω × w_i) = 2 [(A_i · w_i) ω − (A_i · ω) w_i] and det D_ω = r_i · c_i with
/// c_i = r_{i+1} × r_{i+2} for each i, ∇ = Σ_i 2 [(A_i · w_i) c_i − (w_i · c_i) A_i].
Evaluation evaluate(const TurnedDesign& d, const Mat3& turn) {
  std::array<Vec3, 3> w, row;
  Evaluation e{0, Vec3::Zero(), {}};
  for (int i = 0; i < 3; ++i) {
    w[i] = turn * d.platform[i];
    row[i] = 2.0 * d.base[i].cross(w[i]);
    e.rowNorm[i] = row[i].norm();
  }
  for (int i = 0; i < 3; ++i) {
    const Vec3 c = row[(i + 1) % 3].cross(row[(i + 2) % 3]);
    if (i == 0) e.value = row[0].dot(c);
    e.gradient += 2.0 * (d.base[i].dot(w[i]) * c - w[i].dot(c) * d.base[i]);
  }
  return e;
}

double valueAt(const TurnedDesign& d, const Vec3& r) {
  return evaluate(d, rotationExp(r)).value;
}

/// The most |det D_ω| can change over the orientations within the angle s of one where it was
/// evaluated as e (see clearance.hpp).
double largestChange(const TurnedDesign& d, const Evaluation& e, double s) {
  const double secondOrder = e.gradient.norm() * s + 4.5 * d.hadamard * s * s;
  double grown = 1, now = 1;
  for (int i = 0; i < 3; ++i) {
    grown *= e.rowNorm[i] + d.rowBound[i] * s;
    now *= e.rowNorm[i];
  }
  return std::min(secondOrder, grown - now);
}

/// det D_ω at R(r) and its gradient in r.
struct Local {
  double value;
  Vec3 gradient;
};

Local localAt(const TurnedDesign& d, const Vec3& r) {
  const Evaluation e = evaluate(d, rotationExp(r));
  return {e.value, leftJacobian(r).transpose() * e.gradient};
}

/// Newton's method along the gradient onto det D_ω = 0 from r; nullopt-like false when it does
/// not reach |det D_ω| ≤ 1e-13 H within a few steps.
bool projectOntoSurface(const TurnedDesign& d, Vec3& r) {
  const double accept = 1e-13 * d.hadamard;
  for (int step = 0; step < 8; ++step) {
    const Local l = localAt(d, r);
    if (std::abs(l.value) <= accept) return true;
    const double g2 = l.gradient.squaredNorm();
    if (!(g2 > 0)) return false;
    r -= (l.value / g2) * l.gradient;
  }
  return std::abs(valueAt(d, r)) <= accept;
}

/// ∂²/∂r² of det D_ω at R(r), by central differences of the analytic gradient (Newton's
/// method below needs it only for its rate, not for where it stops).
Mat3 hessianAt(const TurnedDesign& d, const Vec3& r) {
  constexpr double h = 1e-5;
  Mat3 hessian;
  for (int j = 0; j < 3; ++j) {
    const Vec3 step = h * Vec3::Unit(j);
    hessian.col(j) = (localAt(d, r + step).gradient - localAt(d, r - step).gradient) / (2 * h);
  }
  return 0.5 * (hessian + hessian.transpose());
}

/// From a singular r, descend to the nearest point of det D_ω = 0 to the origin nearby:
/// Newton's method on the Lagrange conditions r = λ ∇f, f = 0 (a 4 × 4 system), each step
/// projected back onto the surface and kept only if |r| decreases; where Newton's step does not
/// help, the foot of the origin on the tangent plane, halved until it does. Returns r itself
/// when no step helps.
Vec3 descendToNearest(const TurnedDesign& d, Vec3 r) {
  for (int iteration = 0; iteration < 60; ++iteration) {
    const Local l = localAt(d, r);
    const double g2 = l.gradient.squaredNorm();
    if (!(g2 > 0)) break;
    const double multiplier = l.gradient.dot(r) / g2;
    const Vec3 tangential = r - multiplier * l.gradient;
    if (tangential.norm() <= 1e-15 * std::max(r.norm(), 1e-300)) break;  // stationary
    Eigen::Matrix4d kkt = Eigen::Matrix4d::Zero();
    kkt.topLeftCorner<3, 3>() = Mat3::Identity() - multiplier * hessianAt(d, r);
    kkt.block<3, 1>(0, 3) = -l.gradient;
    kkt.block<1, 3>(3, 0) = l.gradient.transpose();
    Eigen::Vector4d residual;
    residual << tangential, l.value;
    const Eigen::Vector4d step = kkt.fullPivLu().solve(-residual);
    const Vec3 newton = r + step.head<3>();
    const Vec3 foot = ((l.gradient.dot(r) - l.value) / g2) * l.gradient;
    bool improved = false;
    for (const Vec3& target : {newton, foot}) {
      if (!target.allFinite()) continue;
      for (double fraction = 1; fraction > 1.0 / 64 && !improved; fraction /= 2) {
        Vec3 candidate = r + fraction * (target - r);
        if (projectOntoSurface(d, candidate) && candidate.norm() < r.norm()) {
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

/// A point of det D_ω = 0 on the segment from 0 to r, given opposite signs at its ends.
Vec3 bisectRay(const TurnedDesign& d, double valueAtZero, const Vec3& r) {
  double near = 0, far = 1;
  for (int step = 0; step < 60 && far - near > 1e-16; ++step) {
    const double middle = 0.5 * (near + far);
    const double value = valueAt(d, middle * r);
    if ((value > 0) == (valueAtZero > 0) && value != 0) {
      near = middle;
    } else {
      far = middle;
    }
  }
  return far * r;
}

/// Whether a singular r can lie within the distance s of the centre r_c, where det D_ω was
/// evaluated as e, and nearer to 0 than `within`. On the line r_c + t u (|u| = 1), the
/// orientation turns at the rate ω = J_l(r) u (|ω| ≤ 1) with acceleration α, |α| ≤
/// Σ_k k |r|^(k−1) / (k + 1)! = ((|r| − 1) e^|r| + 1) / |r|², so the rows of D_ω have
/// |r_i'| ≤ a_i and |r_i''| ≤ a_i (|α| + 1) (a_i = 2 |A_i| |B_i|) and |d² det D_ω / dt²| ≤
/// H (3 |α| + 9): det D_ω at r_c + Δ is within H (3 |α| + 9) s² / 2 of the linear model
/// f_c + ∇f_c · Δ. And |r_c + Δ| ≤ within needs Δ · r̂_c ≤ (within² − |r_c|²) / (2 |r_c|). A
/// zero is possible only if the model's range over that cut ball, widened by the remainder,
/// holds 0. The cut keeps the test sharp where the surface is tangent to the sphere |r| = within
/// (the nearest point): there the cells may be as wide as they are far from it.
bool mayHoldNearerZero(const TurnedDesign& d, const Evaluation& e, const Vec3& centre, double s,
                       double within) {
  const Vec3 gradient = leftJacobian(centre).transpose() * e.gradient;
  const double far = centre.norm() + s;
  const double acceleration =
      far < 1e-4 ? 0.5 + far : ((far - 1) * std::exp(far) + 1) / (far * far);  // 1/2 + θ/3 + …
  const double remainder = 0.5 * d.hadamard * (3 * acceleration + 9) * s * s;
  const double radius = centre.norm();
  double cut = s;  // the largest radial Δ allowed
  if (radius > 0) cut = std::min(s, (within * within - radius * radius) / (2 * radius));
  if (cut < -s) return false;  // the cell's ball lies beyond `within`
  const Vec3 radial = radius > 0 ? Vec3(centre / radius) : Vec3::UnitX();
  const double alongRadial = gradient.dot(radial);
  const double across = (gradient - alongRadial * radial).norm();
  // The least of g · Δ over |Δ| ≤ s, Δ · r̂ ≤ cut: the ball's own minimiser −s ĝ when it keeps
  // to the cut, else the least over the cut's disc.
  const double g = gradient.norm();
  const auto least = [&](double radialPart) {
    if (!(g > 0) || -s * radialPart / g <= cut) return -s * g;
    return radialPart * cut - across * std::sqrt(std::max(0.0, s * s - cut * cut));
  };
  const double low = e.value + least(alongRadial) - remainder;
  const double high = e.value - least(-alongRadial) + remainder;
  return low <= 0 && 0 <= high;
}

struct Cell {
  Vec3 centre;
  double half;      ///< half the edge
  double distance;  ///< the least |r| over the cell
  bool operator>(const Cell& other) const { return distance > other.distance; }
};

double distanceToBox(const Vec3& centre, double half) {
  return (centre.cwiseAbs().array() - half).cwiseMax(0.0).matrix().norm();
}

}  // namespace

Clearance singularityClearance(const Manipulator& m, const Mat3& rotation,
                               const ClearanceOptions& options) {
  TurnedDesign d;
  d.hadamard = detDOmegaBound(m);
  for (int i = 0; i < 3; ++i) {
    d.base[i] = m.base[i];
    d.platform[i] = rotation * m.platform[i];
    d.rowBound[i] = 2.0 * m.base[i].norm() * m.platform[i].norm();
  }
  Clearance result;
  result.nearest = rotation;
  const double atPose = evaluate(d, Mat3::Identity()).value;
  if (!(std::abs(atPose) > 1e-12 * d.hadamard)) {  // singular here (or everywhere: H = 0)
    result.found = true;
    return result;
  }

  if (!(options.tolerance > 0) || !std::isfinite(options.tolerance))
    throw std::invalid_argument("singularityClearance: the tolerance must be a number > 0");
  const double tolerance = std::max(options.tolerance, 1e-15);
  const double smallestHalf = tolerance / 8;
  // Until a singular orientation is found, cells are kept out to π itself (|r| ≤ π is all of
  // SO(3)), so that "none found" is proof that there is none.
  Vec3 best = Vec3::Zero();
  double bestAngle = kPi + tolerance;
  std::priority_queue<Cell, std::vector<Cell>, std::greater<>> cells;
  cells.push({Vec3::Zero(), kPi, 0.0});
  while (!cells.empty()) {
    const Cell cell = cells.top();
    if (cell.distance >= bestAngle - tolerance) break;
    cells.pop();
    ++result.cellsVisited;

    const Evaluation e = evaluate(d, rotationExp(cell.centre));
    const double centreAngle = cell.centre.norm();
    const bool otherSign = (e.value > 0) != (atPose > 0) || e.value == 0;
    if (otherSign && centreAngle < bestAngle) {
      const Vec3 nearest = descendToNearest(d, bisectRay(d, atPose, cell.centre));
      if (nearest.norm() < bestAngle) {
        best = nearest;
        bestAngle = nearest.norm();
        result.found = true;
      }
    }
    const double reach = std::sqrt(3.0) * cell.half;
    if (!otherSign && std::abs(e.value) > largestChange(d, e, reach)) continue;  // cleared
    if (!mayHoldNearerZero(d, e, cell.centre, reach, bestAngle - tolerance)) continue;
    if (cell.half <= smallestHalf) {
      // Too small to split, yet not cleared: singular to within rounding.
      if (centreAngle < bestAngle) {
        best = cell.centre;
        bestAngle = centreAngle;
        result.found = true;
      }
      continue;
    }
    const double half = cell.half / 2;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 centre =
          cell.centre + half * Vec3(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
      const double distance = distanceToBox(centre, half);
      if (distance < bestAngle - tolerance) cells.push({centre, half, distance});
    }
  }
  if (result.found) {
    result.angle = bestAngle;
    result.lowerBound = std::max(0.0, bestAngle - tolerance);
    result.nearest = rotationExp(best) * rotation;
  } else {
    result.angle = result.lowerBound = kPi;
  }
  return result;
}

}  // namespace loci
