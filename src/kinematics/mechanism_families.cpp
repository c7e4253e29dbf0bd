/// @file mechanism_families.cpp
/// @brief The family table: one row a family (kinematics/families/NAME.cpp), the paper's first.
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "kinematics/families/gough_stewart.hpp"
#include "kinematics/families/planar_3rpr.hpp"
#include "kinematics/families/spherical_3rrr.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/mechanism.hpp"

namespace loci {

std::vector<PoseVector> Mechanism::assemblyModes(const Parametrisation&, const PoseVector&) const {
  throw std::logic_error("the family " + std::string(family()) +
                         " has no forward kinematics (capabilities().forwardKinematics)");
}

SquareMatrix Mechanism::dOmegaRate(const Pose&, const PoseVector&) const {
  throw std::logic_error("the family " + std::string(family()) +
                         " has no rates of D_omega (capabilities: clearance, paths)");
}

RowBounds Mechanism::dOmegaRowBounds(const MotionBound&, const SquareMatrix&) const {
  throw std::logic_error("the family " + std::string(family()) +
                         " has no bounds on the rows of D_omega (capabilities: clearance, paths)");
}

ReachRate Mechanism::reachRate(int, const Pose&, const Vec3&) const {
  throw std::logic_error("the family " + std::string(family()) + " has no working modes' reach");
}

RateBound Mechanism::reachRateBound(int, const MotionBound&) const {
  throw std::logic_error("the family " + std::string(family()) + " has no working modes' reach");
}

void Mechanism::typeIIRadicals(const Pose&, std::span<double>, std::span<double>) const {
  throw std::logic_error("the family " + std::string(family()) +
                         " has no form of det D_omega by its legs' square roots");
}

double Mechanism::reachRounding(int) const {
  throw std::logic_error("the family " + std::string(family()) + " has no working modes' reach");
}

std::unique_ptr<Mechanism> Mechanism::inWorkingMode(std::string_view mode) const {
  throw std::invalid_argument("working mode \"" + std::string(mode) + "\": a " +
                              std::string(family()) +
                              " design has one working mode (each leg's inverse kinematics has "
                              "one solution); working modes are for spherical-3rrr");
}

std::vector<std::string> workingModesOf(const Mechanism& mechanism) {
  const int legs = static_cast<int>(mechanism.workingMode().size());
  std::vector<std::string> modes;
  for (int k = 0; k < (1 << legs); ++k) {
    std::string mode(static_cast<std::size_t>(legs), '+');
    for (int i = 0; i < legs; ++i)
      if (k & (1 << (legs - 1 - i))) mode[static_cast<std::size_t>(i)] = '-';
    modes.push_back(mode);
  }
  return modes;
}

bool hasActuators(const Mechanism& mechanism, const Pose& pose, const PoseVector& actuators,
                  double tolerance) {
  const PoseKinematics k = mechanism.kinematics(pose);
  if (!k.reachable) return false;
  const std::vector<Quantity> quantities = mechanism.actuators();
  for (Eigen::Index i = 0; i < actuators.size(); ++i) {
    if (std::isnan(k.actuators[i])) continue;  // a free leg: any angle
    const double gap = k.actuators[i] - actuators[i];
    const bool angle = quantities[static_cast<std::size_t>(i)].unit == Unit::Degree;
    if (!(std::abs(angle ? std::remainder(gap, 360.0) : gap) <= tolerance)) return false;
  }
  return true;
}

std::optional<std::string> workingModeWith(const Mechanism& mechanism, const Pose& pose,
                                           const PoseVector& actuators, double tolerance) {
  for (const std::string& mode : workingModesOf(mechanism)) {
    const bool has = mode.empty()
                         ? hasActuators(mechanism, pose, actuators, tolerance)
                         : hasActuators(*mechanism.inWorkingMode(mode), pose, actuators, tolerance);
    if (has) return mode;
  }
  return std::nullopt;
}

RateBound determinantBounds(const RowBounds& rows) {
  const Eigen::Index n = rows.size.size();
  const auto productWithout = [&](Eigen::Index i, Eigen::Index j) {
    double p = 1;
    for (Eigen::Index k = 0; k < n; ++k)
      if (k != i && k != j) p *= rows.size[k];
    return p;
  };
  RateBound bound;
  bound.value = productWithout(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    bound.first += rows.rate[i] * productWithout(i, i);
    bound.second += rows.acceleration[i] * productWithout(i, i);
    for (Eigen::Index j = 0; j < n; ++j)
      if (j != i) bound.second += rows.rate[i] * rows.rate[j] * productWithout(i, j);
  }
  return bound;
}

RateBound typeIIDeterminantBound(const Mechanism& m, const MotionBound& motion) {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  RateBound least{infinity, infinity, infinity};
  const int n = m.dof(), positions = m.positionColumns();
  // Without position columns the scaling is the identity: one pass.
  for (int k = positions == 0 ? 3 : -3; k <= 3; ++k) {
    const double length = std::ldexp(m.characteristicLength(), k);
    SquareMatrix scaling = SquareMatrix::Identity(n, n);
    scaling.diagonal().head(positions).setConstant(length);
    const RateBound b = determinantBounds(m.typeIIRowBounds(motion, scaling));
    const double unscale = std::pow(length, -positions);
    least.value = std::min(least.value, b.value * unscale);
    least.first = std::min(least.first, b.first * unscale);
    least.second = std::min(least.second, b.second * unscale);
  }
  return least;
}

TypeIIMotionTest typeIIMotionTest(const Mechanism& m, const SquareMatrix& q,
                                  const MotionBound& motion, double duration, bool bend) {
  constexpr double none = std::numeric_limits<double>::infinity();
  const double s = duration;
  TypeIIMotionTest test{false, none};
  const double det = q.determinant();
  std::optional<double> preconditioned;
  if (det != 0) {
    RowBounds rows = m.typeIIRowBounds(motion, q.partialPivLu().inverse());
    if (rows.rate.allFinite()) {
      test.nonsingular = s * rows.rate.norm() < 1;
      rows.size = (1 + s * rows.rate.array()).matrix();
      preconditioned = std::abs(det) * determinantBounds(rows).second;
    }
  }
  if (test.nonsingular && !bend) return test;
  test.bend = typeIIDeterminantBound(m, motion).second;
  if (test.nonsingular) return test;
  if (preconditioned) test.bend = std::min(test.bend, *preconditioned);
  // The deflated bound.
  const Eigen::JacobiSVD<SquareMatrix> svd(q, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const PoseVector& sigma = svd.singularValues();
  const Eigen::Index n = sigma.size();
  if (n < 2 || !(sigma[n - 2] > 0)) return test;
  PoseVector scale = sigma.cwiseInverse();
  scale[n - 1] = 1 / sigma[n - 2];
  const SquareMatrix p = svd.matrixV() * scale.asDiagonal();
  const RowBounds raw = m.typeIIRowBounds(motion, p);
  const SquareMatrix mixing = svd.matrixU().cwiseAbs().transpose();
  RowBounds rows{PoseVector(n), mixing * raw.rate, mixing * raw.acceleration};
  const SquareMatrix centre = svd.matrixU().transpose() * q * p;
  for (Eigen::Index j = 0; j < n; ++j) rows.size[j] = centre.row(j).norm() + s * rows.rate[j];
  const double deflated = determinantBounds(rows).second / scale.prod();
  test.bend = std::min(test.bend, std::isfinite(deflated) ? deflated : none);
  return test;
}

SquareMatrix adjugateOf(const SquareMatrix& m) {
  const Eigen::JacobiSVD<SquareMatrix> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const PoseVector& sigma = svd.singularValues();
  const Eigen::Index n = sigma.size();
  PoseVector others(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    double product = 1;
    for (Eigen::Index j = 0; j < n; ++j)
      if (j != i) product *= sigma[j];
    others[i] = product;
  }
  const double sign = svd.matrixU().determinant() * svd.matrixV().determinant();
  return sign * (svd.matrixV() * others.asDiagonal() * svd.matrixU().transpose());
}

double typeIIDeterminantRate(const Mechanism& mechanism, const Pose& pose,
                             const SquareMatrix& adjugate, const PoseVector& twist) {
  return (adjugate * mechanism.typeIIMatrixRate(pose, twist)).trace();
}

Singularity Mechanism::classify(const PoseKinematics& k, double normalised,
                                const SingularityTolerance& tolerance) const {
  const bool typeI = k.actuators.minCoeff() <= tolerance.length * characteristicLength();
  const bool typeII = std::abs(normalised) <= tolerance.determinant;
  return typeI && typeII ? Singularity::TypeIII
         : typeI         ? Singularity::TypeI
         : typeII        ? Singularity::TypeII
                         : Singularity::None;
}

std::string millimetresToThe(int power) {
  static constexpr const char* kSuperscripts[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  if (power == 1) return "mm";
  std::string digits;
  for (const char d : std::to_string(power)) digits += kSuperscripts[d - '0'];
  return "mm" + digits;
}

double conditionNumberOf(const SquareMatrix& j) {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  if (!j.allFinite()) return infinity;
  const PoseVector sigma = Eigen::JacobiSVD<SquareMatrix>(j).singularValues();  // descending
  const double largest = sigma[0], smallest = sigma[sigma.size() - 1];
  return smallest > std::ldexp(largest, -52) ? largest / smallest : infinity;
}

MechanismPoseAnalysis analyseMechanismPose(const Mechanism& m, const Parametrisation& c,
                                           const PoseVector& coordinates,
                                           const SingularityTolerance& tolerance) {
  MechanismPoseAnalysis a;
  a.coordinates = coordinates;
  a.pose = m.poseOf(c, coordinates);
  a.kinematics = m.kinematics(a.pose.pose);
  a.detE = a.pose.e.determinant();
  // D = D_ω E, so det D = det E · det D_ω: zero wherever either factor is.
  a.detD = a.detE * a.kinematics.detDOmega;
  a.normalised = m.normalisedDetDOmega(a.pose.pose);
  if (a.kinematics.reachable && (a.kinematics.c.diagonal().array() != 0).all()) {
    SquareMatrix j = a.kinematics.c.diagonal().cwiseInverse().asDiagonal() * a.kinematics.dOmega;
    j.leftCols(m.positionColumns()) *= m.characteristicLength();
    a.conditionNumber = conditionNumberOf(j);
  } else {
    a.conditionNumber = std::numeric_limits<double>::infinity();
  }
  a.singularity = m.classify(a.kinematics, a.normalised, tolerance);
  a.representationSingular = std::abs(a.detE) <= tolerance.determinant;
  return a;
}

const std::vector<MechanismFamily>& mechanismFamilies() {
  static const std::vector<MechanismFamily> families{
      spherical3UpsFamily(),
      planar3RprFamily(),
      goughStewartFamily(),
      spherical3RrrFamily(),
  };
  return families;
}

const MechanismFamily* findMechanismFamily(std::string_view name) {
  for (const MechanismFamily& f : mechanismFamilies())
    if (f.name == name) return &f;
  return nullptr;
}

std::string mechanismFamilyNames() {
  std::string names;
  for (const MechanismFamily& f : mechanismFamilies())
    names += (names.empty() ? "\"" : ", \"") + std::string(f.name) + "\"";
  return names;
}

}  // namespace loci
