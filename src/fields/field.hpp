/// @file field.hpp
/// @brief The scalar fields loci samples over domains of orientation coordinates, in one
/// descriptor table: id, name, label, unit, how each is evaluated, and how exactly its level
/// sets are refined. The scene schema, the figures' labels, the sampler, the .vti array names and
/// the messages all read it.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>

#include "kinematics/manipulator.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/types.hpp"

namespace loci {

/// The fields, in the order of the descriptor table (their index is the `field` id in .vtp
/// files; new fields go last).
enum class Field { DetD, DetDOmega, DetE, L1, L2, L3, DetDOmegaNormalised };

/// What every sample computes, once; each field is a function of it. The fast sampler and the
/// per-pose path (evaluateField) both fill every member.
struct SampleQuantities {
  double detDOmega = 0;         ///< det D_ω (mm⁶), the manipulator's own
  double detE = 0;              ///< det E, the parametrisation's own
  Vec3 lengths = Vec3::Zero();  ///< L_i (mm), filled only when a wanted field uses them
  double detDOmegaScale = 1;    ///< detDOmegaBound(m), Hadamard's bound on |det D_ω| (mm⁶)
};

/// The gradients, in the coordinates q (per radian), of what SampleQuantities holds.
struct SampleGradients {
  Vec3 detDOmega = Vec3::Zero();
  Vec3 detE = Vec3::Zero();
  Mat3 lengths = Mat3::Zero();  ///< row i: ∂L_i / ∂q
};

/// How exactly the vertices of a level set are refined: |f − level| ≤ tolerance, with the
/// tolerance either relative to max |f| over the domain, or absolute in the field's unit.
struct LevelResidual {
  bool relativeToMax;
  double tolerance;
};

struct FieldDescriptor {
  Field id;
  std::string_view name;     ///< in scene and data files: `det_D_omega`
  std::string_view label;    ///< in figures (markup, figure/markup.hpp): det D_{ω}, L_{1}
  std::string_view unit;     ///< mm⁶, mm, or "" for pure numbers
  std::string_view meaning;  ///< one sentence, for the schema
  bool signedAboutZero;      ///< a determinant: zero is where something is singular
  bool usesLengths;          ///< needs SampleQuantities::lengths
  double (*value)(const SampleQuantities&);
  /// ∂ field / ∂q (per radian), by the product rule from the quantities and their gradients.
  Vec3 (*gradient)(const SampleQuantities&, const SampleGradients&);
  LevelResidual residual;
  /// For det D: its zero set is the union of these factors' zero sets (det D = det E · det D_ω);
  /// drawn as the two, each a smooth curve family, exact where they cross.
  std::optional<std::array<Field, 2>> zeroSetFactors;
};

/// The descriptor table, indexed by Field.
std::span<const FieldDescriptor> fieldDescriptors();

inline const FieldDescriptor& describe(Field f) {
  return fieldDescriptors()[static_cast<std::size_t>(f)];
}

/// Every field, in table order.
inline constexpr std::array kAllFields{
    Field::DetD, Field::DetDOmega,          Field::DetE, Field::L1, Field::L2,
    Field::L3,   Field::DetDOmegaNormalised};

inline std::string_view fieldName(Field f) {
  return describe(f).name;
}
std::optional<Field> fieldFromName(std::string_view name);

/// Every field name, comma-separated, for messages.
std::string fieldNames();

/// The quantities of every field at coordinates q (degrees), by the per-pose kinematics.
SampleQuantities poseQuantities(const Manipulator& m, const Parametrisation& c,
                                const Vec3& coordinatesDeg);

/// The value of `field` at coordinates q (degrees), by the per-pose kinematics.
double evaluateField(Field field, const Manipulator& m, const Parametrisation& c,
                     const Vec3& coordinatesDeg);

/// A field's value and its gradient ∂ field / ∂q_j (per degree), analytic.
struct FieldValueAndGradient {
  double value;
  Vec3 gradient;
};

/// `field` and its analytic gradient at coordinates q (degrees), by the per-pose kinematics:
/// det D_ω's by the product rule on its rows (kinematics/singularity.hpp), det E's in the
/// parametrisation's closed form, ∂L_i/∂q_j = −A_iᵀ (∂R/∂q_j) B_i / L_i (from eq. 3).
FieldValueAndGradient fieldValueAndGradient(Field field, const Manipulator& m,
                                            const Parametrisation& c, const Vec3& coordinatesDeg);

/// The refinement tolerance of `field`'s level sets, given max |f| over the domain.
inline double levelTolerance(Field field, double maxAbs) {
  const LevelResidual& r = describe(field).residual;
  return r.relativeToMax ? r.tolerance * maxAbs : r.tolerance;
}

}  // namespace loci
