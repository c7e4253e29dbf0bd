/// @file titles.hpp
/// @brief The words of a figure: the domain's description and the default title.
#pragma once

#include <string>
#include <vector>

#include "fields/field.hpp"

#include "figure/scene.hpp"

namespace loci {

/// "over (θ₂, θ₃) at θ₁ = 60°", "over (x, y) at z = 420 mm, θ₁ = 0°, …", in the mechanism's
/// coordinates' labels and units.
std::string planeLabel(const Plane& plane, const std::vector<Quantity>& coordinates);

/// "over (θ₁, θ₂, θ₃) in [0°, 360°]³", "over (φ, θ, σ) in [−180°, 180°] × [0°, 180°] ×
/// [−180°, 180°]", "over the ball |r| ≤ 180°".
/// Other families' volumes add the fixed coordinates: "… at θ₁ = 0°, θ₂ = 0°, θ₃ = 0°".
std::string volumeLabel(const Volume& volume, const std::vector<Quantity>& coordinates);

/// The label of a coordinate axis with its unit: "θ₂ (deg)", "x (mm)".
std::string coordinateAxisLabel(const std::vector<Quantity>& coordinates, int axis);

/// Values of a field written in one format, sharing a power of ten when they are large or
/// small: {"−1", "0", "1"} with suffix " ×10^{15} mm⁶", or {"400.1622"} with " mm".
struct ValuesText {
  std::vector<std::string> values;
  std::string suffix;  ///< the common power of ten and the unit, with a leading space; markup
};
ValuesText valuesText(const Mechanism& mechanism, Field field, const std::vector<double>& values,
                      int significant = 7);

/// The levels of a panel, listed once with their unit: "L_{1} = 400.1622, 500 mm" (markup).
std::string levelsText(const Mechanism& mechanism, Field field, const std::vector<double>& levels);

/// The title shown when the scene gives none: every panel's fields, the domain and the
/// parametrisation.
std::string defaultTitle(const Scene& scene);

}  // namespace loci
