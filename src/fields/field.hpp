/// @file field.hpp
/// @brief The scalar fields loci samples over domains of pose coordinates, in one
/// descriptor table: id, name, label, unit, how each is evaluated, and how exactly its level
/// sets are refined. The scene schema, the figures' labels, the sampler, the .vti array names and
/// the messages all read it.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>

#include "fields/plane.hpp"
#include "kinematics/manipulator.hpp"
#include "kinematics/mechanism.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/types.hpp"

namespace loci {

/// The fields, in the order of the descriptor table (their index is the `field` id in .vtp
/// files; new fields go last).
enum class Field {
  DetD,
  DetDOmega,
  DetE,
  L1,
  L2,
  L3,
  DetDOmegaNormalised,
  DetC,
  L4,
  L5,
  L6,
  Reach
};

/// Lengths of up to six legs.
using LegLengths = Eigen::Matrix<double, kMaxDof, 1>;

/// What every sample computes, once; each field is a function of it. The fast sampler and the
/// per-pose path (evaluateField) both fill every member.
struct SampleQuantities {
  double detDOmega = 0;  ///< det D_ω (mm⁶ for the paper's), the mechanism's own
  double detE = 0;       ///< det E, the parametrisation's own
  LegLengths lengths = LegLengths::Zero();  ///< L_i (mm), filled when a wanted field uses them
  double detDOmegaScale = 1;  ///< the paper's family: detDOmegaBound(m), Hadamard's bound (mm⁶)
  double normalisedDetDOmega = 0;  ///< det D_ω over its family's bound, in [−1, 1]
  double detC = 0;                 ///< det C, filled with the lengths
  double reach = 1;  ///< a family with working modes: ≥ 0 within their reach (PoseBatchOutputs)
};

/// The gradients, in the coordinates q (per radian), of what SampleQuantities holds.
struct SampleGradients {
  Vec3 detDOmega = Vec3::Zero();
  Vec3 detE = Vec3::Zero();
  Eigen::Matrix<double, kMaxDof, 3> lengths =
      Eigen::Matrix<double, kMaxDof, 3>::Zero();  ///< row i: ∂L_i / ∂q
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
  std::string_view unit;     ///< the paper's family's: mm⁶, mm³, mm, or "" (fieldUnit: any)
  std::string_view meaning;  ///< one sentence, for the schema
  bool signedAboutZero;      ///< a determinant: zero is where something is singular
  bool usesLengths;          ///< needs SampleQuantities::lengths (and detC)
  int leg;                   ///< for a length L_i, i (1 to 6): a family with fewer has none; else 0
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
inline constexpr std::array kAllFields{Field::DetD,
                                       Field::DetDOmega,
                                       Field::DetE,
                                       Field::L1,
                                       Field::L2,
                                       Field::L3,
                                       Field::DetDOmegaNormalised,
                                       Field::DetC,
                                       Field::L4,
                                       Field::L5,
                                       Field::L6,
                                       Field::Reach};

inline std::string_view fieldName(Field f) {
  return describe(f).name;
}
std::optional<Field> fieldFromName(std::string_view name);

/// Every field name, comma-separated, for messages.
std::string fieldNames();

/// Whether a design of `mechanism`'s family has the field (L4 … L6 only with six legs, lengths
/// only with prismatic legs, `reach` only with working modes).
bool hasField(const Mechanism& mechanism, Field field);

/// How many fields a design has: how many a plane of it samples.
int sampledFieldCount(const Mechanism& mechanism);

/// The fields a design has, their names comma-separated, for messages.
std::string fieldNamesOf(const Mechanism& mechanism);

/// The field's unit for a design of `mechanism`'s family ("mm⁹" for a hexapod's det D_ω), and
/// its label in figures (the paper's family's normalisation is its own).
std::string fieldUnit(Field field, const Mechanism& mechanism);
std::string fieldLabel(Field field, const Mechanism& mechanism);

/// The quantities of every field at coordinates q (degrees), by the per-pose kinematics.
SampleQuantities poseQuantities(const Manipulator& m, const Parametrisation& c,
                                const Vec3& coordinatesDeg);

/// The value of `field` at coordinates q (degrees), by the per-pose kinematics.
double evaluateField(Field field, const Manipulator& m, const Parametrisation& c,
                     const Vec3& coordinatesDeg);

/// The same for a design of any family at its coordinates (mm, degrees, in its order): the
/// paper's family as above, the others by their evaluateRow, as the samplers compute them.
SampleQuantities poseQuantities(const Mechanism& mechanism, const Parametrisation& c,
                                std::span<const double> coordinates);
double evaluateField(Field field, const Mechanism& mechanism, const Parametrisation& c,
                     std::span<const double> coordinates);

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

/// `field` at a plane's point (u, v) and its gradient (∂f/∂u, ∂f/∂v) per unit of u and v.
struct PlaneValueAndGradient {
  double value;
  Eigen::Vector2d gradient;
};

/// For a design of any family: the paper's family's analytic (fieldValueAndGradient), the
/// others' by central differences of their exact values a hundred-thousandth of the plane's
/// grid spacing apart.
PlaneValueAndGradient planeValueAndGradient(Field field, const Mechanism& mechanism,
                                            const Parametrisation& c, const Plane& plane, double u,
                                            double v);

/// The refinement tolerance of `field`'s level sets, given max |f| over the domain.
inline double levelTolerance(Field field, double maxAbs) {
  const LevelResidual& r = describe(field).residual;
  return r.relativeToMax ? r.tolerance * maxAbs : r.tolerance;
}

}  // namespace loci
