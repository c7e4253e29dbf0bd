/// @file field.cpp
#include "fields/field.hpp"

#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"

namespace loci {

std::string_view fieldName(Field f) {
  switch (f) {
    case Field::DetD:
      return "det_D";
    case Field::DetDOmega:
      return "det_D_omega";
    case Field::DetE:
      return "det_E";
    case Field::L1:
      return "L1";
    case Field::L2:
      return "L2";
    case Field::L3:
      return "L3";
  }
  return "";
}

std::optional<Field> fieldFromName(std::string_view name) {
  for (Field f : kAllFields)
    if (fieldName(f) == name) return f;
  return std::nullopt;
}

double evaluateField(Field field, const Manipulator& m, const Parametrisation& c,
                     const Vec3& anglesDeg) {
  const Orientation o = orientation(c, radians(anglesDeg));
  switch (field) {
    case Field::DetD:
      return jacobianD(m, o).determinant();
    case Field::DetDOmega:
      return jacobianDOmega(m, o.rotation).determinant();
    case Field::DetE:
      return angularVelocityMap(o).determinant();
    case Field::L1:
    case Field::L2:
    case Field::L3:
      return actuatorVector(m, o.rotation, legOf(field)).norm();
  }
  return 0;
}

std::array<double, kAllFields.size()> evaluateAllFields(const Manipulator& m, const Parametrisation& c,
                                                        const Vec3& anglesDeg) {
  const Orientation o = orientation(c, radians(anglesDeg));
  const Vec3 lengths = actuatorLengths(m, o.rotation);
  return {jacobianD(m, o).determinant(),
          jacobianDOmega(m, o.rotation).determinant(),
          angularVelocityMap(o).determinant(),
          lengths[0],
          lengths[1],
          lengths[2]};
}

}  // namespace loci
