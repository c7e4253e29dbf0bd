/// @file spherical_3ups.cpp
#include "kinematics/families/spherical_3ups.hpp"

#include <Eigen/SVD>

#include "kinematics/forward_position.hpp"
#include "kinematics/geometry_check.hpp"
#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/singularity.hpp"

namespace loci {
namespace {

class Spherical3Ups final : public Mechanism {
 public:
  explicit Spherical3Ups(const Manipulator& m) : m_(m) {}

  std::string_view family() const override { return "spherical-3ups"; }
  int dof() const override { return 3; }

  std::vector<Quantity> coordinates(const Parametrisation& c) const override {
    std::vector<Quantity> q;
    for (const Coordinate& k : c.coordinates)
      q.push_back({std::string(k.key), std::string(k.label), Unit::Degree});
    return q;
  }
  std::vector<Quantity> actuators() const override {
    return {{"L1", "L_{1}", Unit::Millimetre},
            {"L2", "L_{2}", Unit::Millimetre},
            {"L3", "L_{3}", Unit::Millimetre}};
  }
  Capabilities capabilities() const override { return {true, true, true}; }

  PoseAndRates poseOf(const Parametrisation& c, const PoseVector& q) const override {
    const Orientation o = c.orientation(radians(Vec3(q[0], q[1], q[2])));
    return {{Vec3::Zero(), o.rotation}, angularVelocityMap(o)};
  }

  // The paper's rows 2 (A_i × R B_i)ᵀ (eq. 8–9 with ω): the prismatic rows' rotation part,
  // c_i × s_i = R B_i × (R B_i − A_i) = A_i × R B_i, as the twist has no translation.
  PoseKinematics kinematics(const Pose& pose) const override {
    PoseKinematics k;
    const Vec3 lengths = actuatorLengths(m_, pose.rotation);
    k.actuators = lengths;
    k.c = jacobianC(lengths);
    k.dOmega = jacobianDOmega(m_, pose.rotation);
    k.detC = determinantC(lengths);
    k.detDOmega = k.dOmega.determinant();
    return k;
  }

  // Rows 2 A_i × R B_i (eq. 9): each linear in R.
  int rotationDegree() const override { return 3; }

  // A bound of its own, the same at every pose: |2 A_i × R B_i| ≤ 2 |A_i| |B_i| (Hadamard).
  double normalisedDetDOmega(const Pose& pose) const override {
    return normalizedDetDOmega(m_, jacobianDOmega(m_, pose.rotation).determinant());
  }

  // Row i is 2 A_i × c_i, c_i = R B_i, ċ_i = ω × c_i: its rate 2 A_i × (ω × c_i). Over a motion
  // turning at most at Ω with acceleration A, |row i of D_ω P| ≤ 2 |A_i| |B_i| ‖P‖₂, its rate
  // 2 |A_i| |B_i| Ω ‖P‖₂ and its acceleration 2 |A_i| |B_i| (A + Ω²) ‖P‖₂ (c̈_i = ω̇ × c_i +
  // ω × (ω × c_i)). The figures' certificates use them (the paper's own clearance, clearance.hpp,
  // has its own bounds).
  SquareMatrix dOmegaRate(const Pose& pose, const PoseVector& twist) const override {
    const Vec3 omega = twist.head<3>();
    SquareMatrix rate(3, 3);
    for (int i = 0; i < 3; ++i)
      rate.row(i) = 2 * m_.base[i].cross(omega.cross(pose.rotation * m_.platform[i])).transpose();
    return rate;
  }
  RowBounds dOmegaRowBounds(const MotionBound& motion, const SquareMatrix& p) const override {
    const double norm = Eigen::JacobiSVD<SquareMatrix>(p).singularValues()[0];
    const double omega = motion.turnRate;
    RowBounds b{PoseVector(3), PoseVector(3), PoseVector(3)};
    for (int i = 0; i < 3; ++i) {
      const double size = 2 * m_.base[i].norm() * m_.platform[i].norm() * norm;
      b.size[i] = size;
      b.rate[i] = size * omega;
      b.acceleration[i] = size * (motion.turnAcceleration + omega * omega);
    }
    return b;
  }

  double characteristicLength() const override { return 1; }  // no position: unused
  int positionColumns() const override { return 0; }
  // Rows 2 A_i × R B_i in mm²; C = diag(2 L_i).
  std::string_view detDOmegaUnit() const override { return "mm⁶"; }
  std::string_view detCUnit() const override { return "mm³"; }
  // The figures sample this family with fields/sampling.cpp's kernels; this is for the rest.
  void evaluateRow(const Parametrisation& c, const PoseVector& first, int axis,
                   std::span<const double> values, const PoseBatchOutputs& out) const override {
    evaluateRowOf(*this, c, first, axis, values, out);
  }
  const Manipulator& manipulator() const { return m_; }
  DesignInput design() const override {
    return {{{"base", {m_.base.begin(), m_.base.end()}},
             {"platform", {m_.platform.begin(), m_.platform.end()}}},
            {},
            {}};
  }
  // The paper's tests (singularity.hpp): type I where min_i L_i / (|A_i| + |B_i|) is small.
  Singularity classify(const PoseKinematics& k, double,
                       const SingularityTolerance& tolerance) const override {
    return classifySingularity(m_, Vec3(k.actuators[0], k.actuators[1], k.actuators[2]),
                               k.detDOmega, tolerance);
  }

  std::optional<std::string> architecturalSingularity() const override {
    if (!isArchitecturallySingular(m_)) return std::nullopt;
    return "det D_omega is zero at every orientation: the design is architecturally singular";
  }

  std::vector<PoseVector> assemblyModes(const Parametrisation& c,
                                        const PoseVector& lengths) const override {
    std::vector<PoseVector> modes;
    for (const AssemblyMode& mode : forwardPosition(m_, Vec3(lengths[0], lengths[1], lengths[2])))
      modes.push_back(c.coordinatesInRangeDeg(mode.rotation));
    return modes;
  }

 private:
  Manipulator m_;
};

Manipulator manipulatorOf(const DesignInput& input) {
  Manipulator m;
  for (const auto& [key, points] : {std::pair{"base", &m.base}, {"platform", &m.platform}}) {
    const auto it = input.points.find(key);
    if (it == input.points.end()) throw DesignError(key, std::string("needs `") + key + "`");
    if (it->second.size() != 3)
      throw DesignError(key, std::string("`") + key + "` has 3 points of 3 coordinates (mm)");
    for (int i = 0; i < 3; ++i) (*points)[i] = it->second[i];
  }
  return m;
}

}  // namespace

const Manipulator* paperDesignOf(const Mechanism& mechanism) {
  const auto* spherical = dynamic_cast<const Spherical3Ups*>(&mechanism);
  return spherical ? &spherical->manipulator() : nullptr;
}

std::unique_ptr<Mechanism> makeSpherical3Ups(const Manipulator& design) {
  return std::make_unique<Spherical3Ups>(design);
}

MechanismFamily spherical3UpsFamily() {
  return {
      "spherical-3ups",
      "the paper's manipulator: a platform on a spherical joint at O, turned by three "
      "prismatic legs from A_i to B_i",
      {{"base", 3, 3, true, "A_1, A_2, A_3 in the base frame (mm), the legs' base ends", "mm", {}},
       {"platform", 3, 3, true, "B_1, B_2, B_3 in the platform frame (mm)", "mm", {}}},
      {true, true, true},
      [] { return makeSpherical3Ups(paperManipulator()); },
      [](const DesignInput& input) { return makeSpherical3Ups(manipulatorOf(input)); }};
}

}  // namespace loci
