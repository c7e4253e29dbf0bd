/// @file titles.hpp
/// @brief The words of a figure: the domain's description and the default title.
#pragma once

#include <string>

#include "figure/scene.hpp"

namespace loci {

/// "over (θ₂, θ₃) at θ₁ = 60°", in the parametrisation's coordinate labels.
std::string planeLabel(const Plane& plane, const Parametrisation& parametrisation);

/// The label of a coordinate axis of the plane with its unit: "θ₂ (deg)".
std::string coordinateAxisLabel(const Parametrisation& parametrisation, int axis);

/// The title shown when the scene gives none: every panel's fields, the domain and the
/// parametrisation.
std::string defaultTitle(const Scene& scene);

}  // namespace loci
