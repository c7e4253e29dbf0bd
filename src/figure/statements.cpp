/// @file statements.cpp
#include "figure/statements.hpp"

#include <algorithm>
#include <cmath>

#include "figure/titles.hpp"
#include "kinematics/geometry_check.hpp"
#include "kinematics/singularity.hpp"

namespace loci {
namespace {

std::string designStatement(Field f, const Manipulator& m) {
  return std::string(describe(f).label) + " = 0 everywhere: the design is " +
         (isArchitecturallySingular(m) ? "architecturally singular"
                                       : "singular at every pose of this plane");
}

}  // namespace

bool isZeroEverywhere(Field f, const SampledPlane& s, const Manipulator& m) {
  if (!describe(f).signedAboutZero || s[f].empty()) return false;
  double largest = 0;
  for (double x : s[f]) largest = std::max(largest, std::abs(x));
  // det D and det D_ω in mm⁶ against Hadamard's bound; det E and the normalised one are pure.
  const double scale = f == Field::DetD || f == Field::DetDOmega ? detDOmegaBound(m) : 1.0;
  return largest <= 1e-12 * scale;
}

std::optional<std::string> zeroEverywhereStatement(Field f, const SampledPlane& s,
                                                   const Manipulator& m) {
  if (!describe(f).signedAboutZero || !isZeroEverywhere(f, s, m)) return std::nullopt;
  const std::string label(describe(f).label);
  const std::string parametrisation = "the parametrisation is singular at every pose shown";
  if (f == Field::DetE) return label + " = 0 everywhere on this plane: " + parametrisation;
  if (const auto& factors = describe(f).zeroSetFactors) {
    if (isZeroEverywhere((*factors)[0], s, m)) return designStatement((*factors)[0], m);
    return label + " = 0 everywhere on this plane, as " +
           std::string(describe((*factors)[1]).label) + " = 0: " + parametrisation;
  }
  return designStatement(f, m);
}

std::optional<std::string> unreachedLevelStatement(Field f, double level, const SampledPlane& s) {
  const auto [lo, hi] = std::minmax_element(s[f].begin(), s[f].end());
  if (lo == s[f].end() || (level >= *lo && level <= *hi)) return std::nullopt;
  const ValuesText at = valuesText(f, {level});
  const ValuesText range = valuesText(f, {*lo, *hi}, 4);
  const std::string label(describe(f).label);
  return label + " = " + at.values[0] + at.suffix + " is not reached: " + label + " spans " +
         range.values[0] + "–" + range.values[1] + range.suffix;
}

}  // namespace loci
