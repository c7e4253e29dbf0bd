/// @file field.cpp
/// @brief The field descriptor table.
#include "fields/field.hpp"

#include <stdexcept>
#include <string>

#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/singularity.hpp"

namespace loci {
namespace {

// Determinants are refined to 1e-12 of their largest magnitude (the figures' target is 1e-9),
// lengths to 1e-9 mm (the target is 1e-6 mm).
constexpr LevelResidual kDeterminantResidual{true, 1e-12};
constexpr LevelResidual kLengthResidual{false, 1e-9};

/// The row of leg length L_i (i = 1 … 6).
template <int leg>
constexpr FieldDescriptor lengthRow(Field id, std::string_view name, std::string_view label,
                                    std::string_view meaning) {
  return {id,
          name,
          label,
          "mm",
          meaning,
          false,
          true,
          leg,
          [](const SampleQuantities& q) { return q.lengths[leg - 1]; },
          [](const SampleQuantities&, const SampleGradients& g) -> Vec3 {
            return g.lengths.row(leg - 1).transpose();
          },
          kLengthResidual,
          std::nullopt};
}

constexpr std::array kFieldTable{
    FieldDescriptor{Field::DetD, "det_D", "det D", "mm⁶",
                    "det D (eq. 9): zero where the manipulator or the parametrisation is "
                    "singular; det D = det E · det D_ω.",
                    true, false, 0, [](const SampleQuantities& q) { return q.detE * q.detDOmega; },
                    [](const SampleQuantities& q, const SampleGradients& g) -> Vec3 {
                      return q.detE * g.detDOmega + q.detDOmega * g.detE;
                    },
                    kDeterminantResidual, std::array{Field::DetDOmega, Field::DetE}},
    FieldDescriptor{Field::DetDOmega, "det_D_omega", "det D_{ω}", "mm⁶",
                    "det D_ω, the manipulator's own: zero exactly where it is singular (type II), "
                    "the same in every parametrisation.",
                    true, false, 0, [](const SampleQuantities& q) { return q.detDOmega; },
                    [](const SampleQuantities&, const SampleGradients& g) { return g.detDOmega; },
                    kDeterminantResidual, std::nullopt},
    FieldDescriptor{Field::DetE, "det_E", "det E", "",
                    "det E, the parametrisation's own (ω = E q̇): cos θ2 for xyz and zyx.", true,
                    false, 0, [](const SampleQuantities& q) { return q.detE; },
                    [](const SampleQuantities&, const SampleGradients& g) { return g.detE; },
                    kDeterminantResidual, std::nullopt},
    lengthRow<1>(Field::L1, "L1", "L_{1}", "The length of actuator 1 (eq. 1–5)."),
    lengthRow<2>(Field::L2, "L2", "L_{2}", "The length of actuator 2 (eq. 1–5)."),
    lengthRow<3>(Field::L3, "L3", "L_{3}", "The length of actuator 3 (eq. 1–5)."),
    FieldDescriptor{
        Field::DetDOmegaNormalised, "det_D_omega_normalised", "det D_{ω} / Π 2|A_{i}||B_{i}|", "",
        "det D_ω / Π 2|A_i||B_i|, within [−1, 1] by Hadamard's inequality: designs of "
        "any size on one scale (other families: over Hadamard's bound with the position "
        "columns scaled by the characteristic length).",
        true, false, 0, [](const SampleQuantities& q) { return q.normalisedDetDOmega; },
        [](const SampleQuantities& q, const SampleGradients& g) -> Vec3 {
          return q.detDOmegaScale > 0 ? Vec3(g.detDOmega / q.detDOmegaScale) : Vec3::Zero();
        },
        kDeterminantResidual, std::nullopt},
    FieldDescriptor{Field::DetC, "det_C", "det C", "mm³",
                    "det C, the actuators' side: Π 2 L_i for prismatic legs, zero where a leg "
                    "has no length (type I; mm³ for three legs, mm⁶ for six); Π (u_i × w_i) · "
                    "v_i for the spherical 3-RRR, zero where a leg is stretched out or folded.",
                    true, true, 0, [](const SampleQuantities& q) { return q.detC; },
                    [](const SampleQuantities& q, const SampleGradients& g) -> Vec3 {
                      // ∂(Π 2 L_i) = Σ_i (Π_{k≠i} 2 L_k) 2 ∂L_i, the paper's three legs.
                      Vec3 d = Vec3::Zero();
                      for (int i = 0; i < 3; ++i) {
                        double others = 2;
                        for (int k = 0; k < 3; ++k)
                          if (k != i) others *= 2 * q.lengths[k];
                        d += others * g.lengths.row(i).transpose();
                      }
                      return d;
                    },
                    kDeterminantResidual, std::nullopt},
    lengthRow<4>(Field::L4, "L4", "L_{4}", "The length of actuator 4 (six-legged families)."),
    lengthRow<5>(Field::L5, "L5", "L_{5}", "The length of actuator 5 (six-legged families)."),
    lengthRow<6>(Field::L6, "L6", "L_{6}", "The length of actuator 6 (six-legged families)."),
    FieldDescriptor{Field::Reach, "reach", "min Δ_{i}", "",
                    "Families with working modes (spherical-3rrr): min over the legs of "
                    "Δ_i = det[u_i, v_i, w_i]², where a leg reaches the pose (C_ii = ±√Δ_i), "
                    "< 0 where it cannot; zero on the boundary of the working modes' reach, "
                    "where a leg is stretched out or folded (type I): det C = 0 is drawn as its "
                    "zero set.",
                    true, false, 0, [](const SampleQuantities& q) { return q.reach; },
                    [](const SampleQuantities&, const SampleGradients&) -> Vec3 {
                      return Vec3::Zero();  // the paper's family has none
                    },
                    kDeterminantResidual, std::nullopt},
};

constexpr bool tableIsInEnumOrder() {
  for (std::size_t k = 0; k < kFieldTable.size(); ++k)
    if (static_cast<std::size_t>(kFieldTable[k].id) != k || kFieldTable[k].value == nullptr ||
        kFieldTable[k].gradient == nullptr)
      return false;
  return kFieldTable.size() == kAllFields.size();
}
static_assert(
    tableIsInEnumOrder(),
    "kFieldTable: one row per Field, in the enum's order, each with a value and a gradient");

}  // namespace

std::span<const FieldDescriptor> fieldDescriptors() {
  return kFieldTable;
}

std::optional<Field> fieldFromName(std::string_view name) {
  for (const FieldDescriptor& d : kFieldTable)
    if (d.name == name) return d.id;
  return std::nullopt;
}

std::string fieldNames() {
  std::string names;
  for (const FieldDescriptor& d : kFieldTable)
    names += (names.empty() ? "" : ", ") + std::string(d.name);
  return names;
}

SampleQuantities poseQuantities(const Manipulator& m, const Parametrisation& c,
                                const Vec3& coordinatesDeg) {
  const Orientation o = orientation(c, radians(coordinatesDeg));
  SampleQuantities q;
  q.detDOmega = jacobianDOmega(m, o.rotation).determinant();
  q.detE = angularVelocityMap(o).determinant();
  q.lengths.head<3>() = actuatorLengths(m, o.rotation);
  q.detDOmegaScale = detDOmegaBound(m);
  q.normalisedDetDOmega = q.detDOmegaScale > 0 ? q.detDOmega / q.detDOmegaScale : 0.0;
  q.detC = determinantC(q.lengths.head<3>());
  return q;
}

FieldValueAndGradient fieldValueAndGradient(Field field, const Manipulator& m,
                                            const Parametrisation& c, const Vec3& coordinatesDeg) {
  const Vec3 q = radians(coordinatesDeg);
  const Orientation o = orientation(c, q);
  const DetDOmegaAndGradient detDOmega = detDOmegaAndGradient(m, o);
  const Parametrisation::DetEAndGradient detE = c.detEAndGradient(q);
  SampleQuantities quantities;
  quantities.detDOmega = detDOmega.value;
  quantities.detE = detE.value;
  quantities.lengths.head<3>() = actuatorLengths(m, o.rotation);
  quantities.detDOmegaScale = detDOmegaBound(m);
  quantities.normalisedDetDOmega =
      quantities.detDOmegaScale > 0 ? quantities.detDOmega / quantities.detDOmegaScale : 0.0;
  quantities.detC = determinantC(quantities.lengths.head<3>());
  SampleGradients gradients{detDOmega.gradient, detE.gradient};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      gradients.lengths(i, j) =  // eq. 3; L_i = 0 (type I) has no gradient: none drawn
          quantities.lengths[i] > 0
              ? -m.base[i].dot(o.derivative[j] * m.platform[i]) / quantities.lengths[i]
              : 0.0;
  const FieldDescriptor& d = describe(field);
  return {d.value(quantities), radians(d.gradient(quantities, gradients))};
}

double evaluateField(Field field, const Manipulator& m, const Parametrisation& c,
                     const Vec3& coordinatesDeg) {
  return describe(field).value(poseQuantities(m, c, coordinatesDeg));
}

bool hasField(const Mechanism& mechanism, Field field) {
  if (field == Field::Reach) return !mechanism.workingMode().empty();
  const int leg = describe(field).leg;
  return leg <= mechanism.dof() && (leg == 0 || mechanism.actuators()[0].unit == Unit::Millimetre);
}

int sampledFieldCount(const Mechanism& mechanism) {
  int n = 0;
  for (const FieldDescriptor& d : kFieldTable) n += hasField(mechanism, d.id);
  return n;
}

std::string fieldNamesOf(const Mechanism& mechanism) {
  std::string names;
  for (const FieldDescriptor& d : kFieldTable)
    if (hasField(mechanism, d.id)) names += (names.empty() ? "" : ", ") + std::string(d.name);
  return names;
}

std::string fieldUnit(Field field, const Mechanism& mechanism) {
  switch (field) {
    case Field::DetD:
    case Field::DetDOmega:
      return std::string(mechanism.detDOmegaUnit());
    case Field::DetC:
      return std::string(mechanism.detCUnit());
    default:
      return std::string(describe(field).unit);
  }
}

std::string fieldLabel(Field field, const Mechanism& mechanism) {
  if (field == Field::DetDOmegaNormalised && paperDesignOf(mechanism) == nullptr)
    return "det D_{ω}, normalised";
  return std::string(describe(field).label);
}

SampleQuantities poseQuantities(const Mechanism& mechanism, const Parametrisation& c,
                                std::span<const double> coordinates) {
  if (const Manipulator* m = paperDesignOf(mechanism))
    return poseQuantities(*m, c, Vec3(coordinates[0], coordinates[1], coordinates[2]));
  const int dof = mechanism.dof();
  if (static_cast<int>(coordinates.size()) != dof)
    throw std::invalid_argument("poseQuantities: a " + std::string(mechanism.family()) +
                                " pose has " + std::to_string(dof) + " coordinates, got " +
                                std::to_string(coordinates.size()));
  const int legs = mechanism.dof();
  SampleQuantities q;
  PoseBatchOutputs out{&q.detDOmega, &q.normalisedDetDOmega, &q.detC, &q.detE, {}, &q.reach};
  for (int leg = 0; leg < legs; ++leg) out.actuators[leg] = &q.lengths[leg];
  const PoseVector first = PoseVector::Map(coordinates.data(), dof);
  mechanism.evaluateRow(c, first, 0, std::span<const double>(&coordinates[0], 1), out);
  return q;
}

double evaluateField(Field field, const Mechanism& mechanism, const Parametrisation& c,
                     std::span<const double> coordinates) {
  return describe(field).value(poseQuantities(mechanism, c, coordinates));
}

PlaneValueAndGradient planeValueAndGradient(Field field, const Mechanism& mechanism,
                                            const Parametrisation& c, const Plane& plane, double u,
                                            double v) {
  if (const Manipulator* m = paperDesignOf(mechanism)) {
    const FieldValueAndGradient g = fieldValueAndGradient(field, *m, c, plane.angles(u, v));
    return {g.value, Eigen::Vector2d(g.gradient[plane.uAxis()], g.gradient[plane.vAxis()])};
  }
  const auto at = [&](double a, double b) {
    const std::array<double, kMaxDof> q = plane.coordinates(a, b);
    return evaluateField(field, mechanism, c,
                         std::span<const double>(q.data(), plane.coordinateCount));
  };
  const double hu = 1e-5 * plane.uSpacing(), hv = 1e-5 * plane.vSpacing();
  return {at(u, v), Eigen::Vector2d((at(u + hu, v) - at(u - hu, v)) / (2 * hu),
                                    (at(u, v + hv) - at(u, v - hv)) / (2 * hv))};
}

}  // namespace loci
