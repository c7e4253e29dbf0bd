/// @file statements.hpp
/// @brief What a panel must say in words because its picture alone would mislead: a level its
/// field never reaches, or a field that is zero everywhere, and why.
#pragma once

#include <optional>
#include <string>

#include "fields/sampling.hpp"

namespace loci {

/// Whether `field` is zero at every sample of the plane, to 1e-12 of its scale (Hadamard's bound
/// for det D and det D_ω, 1 for the dimensionless ones, Π 2(|A_i| + |B_i|) for det C; for the
/// other families, by their normalised determinant; never for lengths).
bool isZeroEverywhere(Field field, const SampledPlane& sampled, const Mechanism& mechanism);

/// When `field` is zero at every sample of the plane (to 1e-12 of its scale), why, in markup:
/// the design (det D_ω ≡ 0: architecturally singular, or at least at every pose shown) or the
/// parametrisation (det E ≡ 0, as on the plane θ2 = 90° of Euler angles, where det D ≡ 0 too
/// while the manipulator's own loci remain). Nothing otherwise, and nothing for lengths.
std::optional<std::string> zeroEverywhereStatement(Field field, const SampledPlane& sampled,
                                                   const Mechanism& mechanism);

/// Over a volume: when det D_ω is zero at every sample, the design's statement; nothing for other
/// fields.
std::optional<std::string> zeroEverywhereStatement(Field field, const SampledVolume& sampled,
                                                   const Mechanism& mechanism);

/// When `field` stays on one side of `level` at every sample of the volume's domain, so that it
/// has no level surface there: "det D_{ω} > 0 at every sample of this volume (1.2 to 3.4
/// ×10^{5} mm⁶): no det D_{ω} = 0 at this sampling".
std::optional<std::string> noCrossingStatement(Field field, double level,
                                               const SampledVolume& sampled,
                                               const Mechanism& mechanism);

/// When `level` lies outside the range the field takes on the plane: "L_{1} = 10000 mm is not
/// reached: L_{1} spans 231.1–754.6 mm".
std::optional<std::string> unreachedLevelStatement(Field field, double level,
                                                   const SampledPlane& sampled,
                                                   const Mechanism& mechanism);

}  // namespace loci
