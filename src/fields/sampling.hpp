/// @file sampling.hpp
/// @brief Sampling fields on a plane's grid, or det D on a cube of angles, fast.
///
/// The fields equal the per-pose functions (field.hpp, kinematics/) to rounding: the sampler
/// builds R = F0 F1 F2 from tables of sines and cosines of the grid's angles (one factor per
/// angle), reads det E off the factors (E's column j is the rotation axis of θ_j in frame A),
/// and takes det D = det E · det D_ω (SPEC), so that ∂R/∂θ is never formed. Rows of the grid
/// are spread over the machine's cores; every sample is computed alone, so the result does not
/// depend on the number of threads.
#pragma once

#include <array>
#include <span>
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
SampledPlane samplePlane(const Manipulator& m, const Parametrisation& c, const Plane& plane);

/// det D at every point of the cube [0, 360]³ at `stepDeg`: index i + n·(j + n·k) for
/// (θ1, θ2, θ3) = (i, j, k)·spacing, n = 1 + round(360 / stepDeg).
std::vector<double> sampleDetDCube(const Manipulator& m, const Parametrisation& c, double stepDeg);

/// The same into `out`, which must hold n³ values (reused buffers spare the allocation, which
/// at 361³ costs more than the sampling).
void sampleDetDCube(const Manipulator& m, const Parametrisation& c, double stepDeg,
                    std::span<double> out);

/// n = 1 + round(360 / stepDeg), the cube's samples along an axis.
int cubeSide(double stepDeg);

/// Threads used for sampling: the machine's cores.
int samplingThreads();

}  // namespace loci
