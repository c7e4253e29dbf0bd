/// @file field.cpp
/// @brief The field descriptor table.
#include "fields/field.hpp"

#include <string>

#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/singularity.hpp"

namespace loci {
namespace {

// Determinants are refined to 1e-12 of their largest magnitude (the figures' target is 1e-9),
// lengths to 1e-9 mm (the target is 1e-6 mm).
constexpr LevelResidual kDeterminantResidual{true, 1e-12};
constexpr LevelResidual kLengthResidual{false, 1e-9};

constexpr std::array kFieldTable{
    FieldDescriptor{Field::DetD, "det_D", "det D", "mm⁶",
                    "det D (eq. 9): zero where the manipulator or the parametrisation is "
                    "singular; det D = det E · det D_ω.",
                    true, false, [](const SampleQuantities& q) { return q.detE * q.detDOmega; },
                    [](const SampleQuantities& q, const SampleGradients& g) -> Vec3 {
                      return q.detE * g.detDOmega + q.detDOmega * g.detE;
                    },
                    kDeterminantResidual, std::array{Field::DetDOmega, Field::DetE}},
    FieldDescriptor{Field::DetDOmega, "det_D_omega", "det D_{ω}", "mm⁶",
                    "det D_ω, the manipulator's own: zero exactly where it is singular (type II), "
                    "the same in every parametrisation.",
                    true, false, [](const SampleQuantities& q) { return q.detDOmega; },
                    [](const SampleQuantities&, const SampleGradients& g) { return g.detDOmega; },
                    kDeterminantResidual, std::nullopt},
    FieldDescriptor{Field::DetE, "det_E", "det E", "",
                    "det E, the parametrisation's own (ω = E q̇): cos θ2 for xyz and zyx.", true,
                    false, [](const SampleQuantities& q) { return q.detE; },
                    [](const SampleQuantities&, const SampleGradients& g) { return g.detE; },
                    kDeterminantResidual, std::nullopt},
    FieldDescriptor{Field::L1, "L1", "L_{1}", "mm", "The length of actuator 1 (eq. 1–5).", false,
                    true, [](const SampleQuantities& q) { return q.lengths[0]; },
                    [](const SampleQuantities&, const SampleGradients& g) -> Vec3 {
                      return g.lengths.row(0).transpose();
                    },
                    kLengthResidual, std::nullopt},
    FieldDescriptor{Field::L2, "L2", "L_{2}", "mm", "The length of actuator 2 (eq. 1–5).", false,
                    true, [](const SampleQuantities& q) { return q.lengths[1]; },
                    [](const SampleQuantities&, const SampleGradients& g) -> Vec3 {
                      return g.lengths.row(1).transpose();
                    },
                    kLengthResidual, std::nullopt},
    FieldDescriptor{Field::L3, "L3", "L_{3}", "mm", "The length of actuator 3 (eq. 1–5).", false,
                    true, [](const SampleQuantities& q) { return q.lengths[2]; },
                    [](const SampleQuantities&, const SampleGradients& g) -> Vec3 {
                      return g.lengths.row(2).transpose();
                    },
                    kLengthResidual, std::nullopt},
    FieldDescriptor{
        Field::DetDOmegaNormalised, "det_D_omega_normalised", "det D_{ω} / Π 2|A_{i}||B_{i}|", "",
        "det D_ω / Π 2|A_i||B_i|, within [−1, 1] by Hadamard's inequality: designs of "
        "any size on one scale.",
        true, false,
        [](const SampleQuantities& q) {
          return q.detDOmegaScale > 0 ? q.detDOmega / q.detDOmegaScale : 0.0;
        },
        [](const SampleQuantities& q, const SampleGradients& g) -> Vec3 {
          return q.detDOmegaScale > 0 ? Vec3(g.detDOmega / q.detDOmegaScale) : Vec3::Zero();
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
  return {jacobianDOmega(m, o.rotation).determinant(), angularVelocityMap(o).determinant(),
          actuatorLengths(m, o.rotation), detDOmegaBound(m)};
}

FieldValueAndGradient fieldValueAndGradient(Field field, const Manipulator& m,
                                            const Parametrisation& c, const Vec3& coordinatesDeg) {
  const Vec3 q = radians(coordinatesDeg);
  const Orientation o = orientation(c, q);
  const DetDOmegaAndGradient detDOmega = detDOmegaAndGradient(m, o);
  const Parametrisation::DetEAndGradient detE = c.detEAndGradient(q);
  const SampleQuantities quantities{detDOmega.value, detE.value, actuatorLengths(m, o.rotation),
                                    detDOmegaBound(m)};
  SampleGradients gradients{detDOmega.gradient, detE.gradient, Mat3::Zero()};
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

}  // namespace loci
