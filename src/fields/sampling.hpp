/// @file sampling.hpp
/// @brief Sampling fields on the grid of a plane or a volume of coordinates, fast.
///
/// The fields equal the per-pose functions (field.hpp, kinematics/) to rounding: the sampler
/// builds R = F0 F1 F2 from tables of sines and cosines of the grid's angles (one factor per
/// angle), reads det E off the factors (E's column j is the rotation axis of θ_j in frame A),
/// and takes det D = det E · det D_ω (docs/MATHEMATICS.md), so that ∂R/∂θ is never formed. Rows of
/// the grid are spread over the machine's cores; every sample is computed alone, so the result does
/// not depend on the number of threads.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "fields/field.hpp"
#include "fields/parallel.hpp"
#include "fields/plane.hpp"
#include "fields/volume.hpp"

namespace loci {

/// Every field sampled on the plane's grid: values[field][i + j·uCount] at (u_i, v_j).
struct SampledPlane {
  Plane plane;
  std::array<std::vector<double>, kAllFields.size()> values;

  const std::vector<double>& operator[](Field f) const { return values[static_cast<int>(f)]; }
};

/// Samples every field of the paper's family (kAllFields but L4 … L6) at every grid point of
/// `plane`, each by its value function.
SampledPlane samplePlane(const Manipulator& m, const Parametrisation& c, const Plane& plane);

/// The same for a design of any family: every field it has (hasField); those of the paper's
/// family by the kernels above, the others' by their Mechanism::evaluateRow.
SampledPlane samplePlane(const Mechanism& mechanism, const Parametrisation& c, const Plane& plane);

/// Only `fields` (the others left empty): what a surface's display grid needs, each sample the
/// same value as above.
SampledPlane samplePlane(const Mechanism& mechanism, const Parametrisation& c, const Plane& plane,
                         std::span<const Field> fields);

/// Fields sampled on a volume's grid: values[field][i + n1·(j + n2·k)], empty for fields not
/// asked for.
struct SampledVolume {
  Volume volume;
  std::array<std::vector<double>, kAllFields.size()> values;

  const std::vector<double>& operator[](Field f) const { return values[static_cast<int>(f)]; }
};

/// Samples `fields` at every grid point of `volume`.
SampledVolume sampleVolume(const Manipulator& m, const Parametrisation& c, const Volume& volume,
                           std::span<const Field> fields);

/// One field into `out`, which must hold volume.size() values (a reused buffer spares the
/// allocation, which at 361³ costs more than the sampling).
void sampleVolume(const Manipulator& m, const Parametrisation& c, const Volume& volume, Field field,
                  std::span<double> out);

/// The two above for a design of any family.
SampledVolume sampleVolume(const Mechanism& mechanism, const Parametrisation& c,
                           const Volume& volume, std::span<const Field> fields);
void sampleVolume(const Mechanism& mechanism, const Parametrisation& c, const Volume& volume,
                  Field field, std::span<double> out);

}  // namespace loci
