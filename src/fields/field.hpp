/// @file field.hpp
/// @brief The scalar fields loci samples over planes of orientation angles.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "kinematics/parametrisation.hpp"
#include "kinematics/manipulator.hpp"
#include "kinematics/types.hpp"

namespace loci {

/// det D (eq. 9, mm⁶); its factors det D_ω (mm⁶, the manipulator's own, the same in every
/// convention) and det E (dimensionless, the angles' own: cos θ2 for xyz and zyx), with
/// det D = det E · det D_ω; or an actuator length L_i (eq. 1–5, mm).
enum class Field { DetD, DetDOmega, DetE, L1, L2, L3 };

inline constexpr std::array kAllFields{Field::DetD, Field::DetDOmega, Field::DetE,
                                       Field::L1,   Field::L2,        Field::L3};

/// "det_D", "det_D_omega", "det_E", "L1", "L2", "L3": the names in scene and data files.
std::string_view fieldName(Field f);
std::optional<Field> fieldFromName(std::string_view name);

/// True for L1, L2, L3 (mm); false for the determinants (mm⁶).
inline bool isLength(Field f) {
  return f == Field::L1 || f == Field::L2 || f == Field::L3;
}

/// Which leg a length field is (0, 1, 2).
inline int legOf(Field f) {
  return static_cast<int>(f) - static_cast<int>(Field::L1);
}

/// The value of `field` at angles θ (degrees).
double evaluateField(Field field, const Manipulator& m, const Parametrisation& c, const Vec3& anglesDeg);

/// The value of every field at angles θ (degrees), indexed by Field, sharing R and ∂R.
std::array<double, kAllFields.size()> evaluateAllFields(const Manipulator& m, const Parametrisation& c,
                                                        const Vec3& anglesDeg);

}  // namespace loci
