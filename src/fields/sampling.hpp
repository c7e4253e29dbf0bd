/// @file sampling.hpp
/// @brief Sampling fields on a plane's grid.
#pragma once

#include <array>
#include <vector>

#include "fields/field.hpp"
#include "fields/plane.hpp"

namespace loci {

/// Every field sampled on the plane's grid: values[field][i + j·uCount] at (u_i, v_j).
struct SampledPlane {
  Plane plane;
  std::array<std::vector<double>, kAllFields.size()> values;

  const std::vector<double>& operator[](Field f) const { return values[static_cast<int>(f)]; }
};

/// Samples every field (kAllFields) at every grid point of `plane`.
SampledPlane samplePlane(const Manipulator& m, const Convention& c, const Plane& plane);

}  // namespace loci
