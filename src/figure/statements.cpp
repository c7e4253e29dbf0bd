/// @file statements.cpp
#include "figure/statements.hpp"

#include <algorithm>
#include <cmath>

#include "figure/ticks.hpp"
#include "figure/titles.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/geometry_check.hpp"
#include "kinematics/singularity.hpp"

namespace loci {
namespace {

std::string designStatement(Field f, const Mechanism& m, const char* domain) {
  if (f == Field::DetC)  // the actuators' side: a leg of no length, type I
    return fieldLabel(f, m) + " = 0 everywhere: a leg has no length at every pose of this " +
           domain + " (type I)";
  const Manipulator* paper = paperDesignOf(m);
  const bool architectural =
      paper ? isArchitecturallySingular(*paper) : m.architecturalSingularity().has_value();
  return fieldLabel(f, m) + " = 0 everywhere: the design is " +
         (architectural ? std::string("architecturally singular")
                        : std::string("singular at every pose of this ") + domain);
}

/// Whether field f, sampled as `values` (and the normalised determinant as `normalised`, for
/// the other families), is zero at every sample, to 1e-12 of its scale.
bool zeroEverywhere(Field f, const std::vector<double>& values,
                    const std::vector<double>& normalised, const std::vector<double>& detE,
                    const Mechanism& m) {
  if (!describe(f).signedAboutZero || values.empty()) return false;
  const Manipulator* paper = paperDesignOf(m);
  const bool determinant = f == Field::DetD || f == Field::DetDOmega;
  if (paper == nullptr && determinant) {
    // Another family's bound depends on the pose: its normalised determinant is the measure.
    // Samples out of reach (NaN) say nothing; none within reach, nothing is zero everywhere.
    if (normalised.size() != values.size()) return false;
    bool any = false;
    for (std::size_t k = 0; k < values.size(); ++k) {
      const double x = normalised[k] * (f == Field::DetD ? detE[k] : 1.0);
      if (std::isnan(x)) continue;
      if (std::abs(x) > 1e-12) return false;
      any = true;
    }
    return any;
  }
  double largest = 0;
  bool any = false;
  for (double x : values)
    if (!std::isnan(x)) {
      largest = std::max(largest, std::abs(x));
      any = true;
    }
  if (!any) return false;
  // det D and det D_ω in mm⁶ against Hadamard's bound; det E and the normalised one are pure;
  // det C against the product of the legs' longest lengths, Π 2 (|A_i| + |B_i|).
  double scale = 1.0;
  if (determinant) scale = detDOmegaBound(*paper);
  if (f == Field::DetC) {
    scale = 1;
    if (paper)
      for (int i = 0; i < 3; ++i) scale *= 2 * (paper->base[i].norm() + paper->platform[i].norm());
  }
  return largest <= 1e-12 * scale;
}

}  // namespace

bool isZeroEverywhere(Field f, const SampledPlane& s, const Mechanism& m) {
  return zeroEverywhere(f, s[f], s[Field::DetDOmegaNormalised], s[Field::DetE], m);
}

std::optional<std::string> zeroEverywhereStatement(Field f, const SampledPlane& s,
                                                   const Mechanism& m) {
  if (!describe(f).signedAboutZero || !isZeroEverywhere(f, s, m)) return std::nullopt;
  const std::string label = fieldLabel(f, m);
  const std::string parametrisation = "the parametrisation is singular at every pose shown";
  if (f == Field::DetE) return label + " = 0 everywhere on this plane: " + parametrisation;
  if (const auto& factors = describe(f).zeroSetFactors) {
    if (isZeroEverywhere((*factors)[0], s, m)) return designStatement((*factors)[0], m, "plane");
    return label + " = 0 everywhere on this plane, as " + fieldLabel((*factors)[1], m) +
           " = 0: " + parametrisation;
  }
  return designStatement(f, m, "plane");
}

std::optional<std::string> zeroEverywhereStatement(Field f, const SampledVolume& s,
                                                   const Mechanism& m) {
  if (f != Field::DetDOmega || !zeroEverywhere(f, s[f], s[Field::DetDOmegaNormalised], {}, m))
    return std::nullopt;
  return designStatement(f, m, "volume");
}

std::optional<std::string> noCrossingStatement(Field f, double level, const SampledVolume& s,
                                               const Mechanism& m) {
  double lo = 0, hi = 0;
  bool any = false;
  s.volume.forEachSampleInDomain([&](std::size_t index, const Vec3&) {
    const double x = s[f][index];
    if (std::isnan(x)) return;  // out of a working mode's reach
    lo = any ? std::min(lo, x) : x;
    hi = any ? std::max(hi, x) : x;
    any = true;
  });
  if (!any || (lo <= level && level <= hi)) return std::nullopt;
  const std::string label = fieldLabel(f, m);
  const ValuesText range = valuesText(m, f, {lo, hi}, 4);
  return label + (lo > level ? " > " : " < ") + formatNumber(level) + " at every sample " +
         (s.volume.ballRadiusDeg > 0 ? "in the ball" : "of this volume") +
         (hasField(m, Field::Reach) ? " within reach" : "") + " (" + range.values[0] + " to " +
         range.values[1] + range.suffix + "): no " + label + " = " + formatNumber(level) +
         " at this sampling";
}

std::optional<std::string> unreachedLevelStatement(Field f, double level, const SampledPlane& s,
                                                   const Mechanism& m) {
  // Over the plane's domain: for a plane of rotation vectors, its disc in the ball.
  const Plane& p = s.plane;
  const std::size_t nu = static_cast<std::size_t>(p.uCount());
  double lo = 0, hi = 0;
  bool any = false;
  for (std::size_t k = 0; k < s[f].size(); ++k) {
    if (!p.contains(p.u(static_cast<int>(k % nu)), p.v(static_cast<int>(k / nu)))) continue;
    if (std::isnan(s[f][k])) continue;  // out of reach
    lo = any ? std::min(lo, s[f][k]) : s[f][k];
    hi = any ? std::max(hi, s[f][k]) : s[f][k];
    any = true;
  }
  if (!any || (level >= lo && level <= hi)) return std::nullopt;
  const ValuesText at = valuesText(m, f, {level});
  const ValuesText range = valuesText(m, f, {lo, hi}, 4);
  const std::string label = fieldLabel(f, m);
  return label + " = " + at.values[0] + at.suffix + " is not reached: " + label + " spans " +
         range.values[0] + "–" + range.values[1] + range.suffix +
         (p.discRadiusDeg > 0 ? " in the plane's disc of the ball" : "");
}

}  // namespace loci
