/// @file mechanism_families.cpp
/// @brief The family table: one row a family (kinematics/families/NAME.cpp), the paper's first.
#include <stdexcept>

#include "kinematics/families/gough_stewart.hpp"
#include "kinematics/families/planar_3rpr.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/mechanism.hpp"

namespace loci {

std::vector<PoseVector> Mechanism::assemblyModes(const Parametrisation&, const PoseVector&) const {
  throw std::logic_error("the family " + std::string(family()) +
                         " has no forward kinematics (capabilities().forwardKinematics)");
}

const std::vector<MechanismFamily>& mechanismFamilies() {
  static const std::vector<MechanismFamily> families{
      spherical3UpsFamily(),
      planar3RprFamily(),
      goughStewartFamily(),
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
