/// @file geometry_check.hpp
/// @brief Designs that are degenerate before any pose is chosen, as warnings that say why.
#pragma once

#include <string>
#include <vector>

#include "kinematics/manipulator.hpp"

namespace loci {

/// What is degenerate about a geometry, one sentence each (empty when nothing is):
/// - A_i or B_i at the joint O (a zero vector): row i of D_ω vanishes, so det D_ω ≡ 0;
/// - det D_ω zero at every orientation tried (architecturally singular);
/// - |A_i| = |B_i|, so L_i = 0 is reachable (where R B_i = A_i): a type I and III singularity;
/// - every |A_i| and |B_i| under kLargestPointOfAMetresFile (10 mm): coordinates are in mm, and
///   such a design is most likely one written in metres (the paper's is 0.45 m across).
/// Relative tolerance 1e-9 of the geometry's size.
std::vector<std::string> geometryWarnings(const Manipulator& m);

/// Below this distance from O (mm) for every A_i and B_i, a design is warned about as likely
/// written in metres.
inline constexpr double kLargestPointOfAMetresFile = 10;

/// det D_ω / Π 2|A_i||B_i| is at most 1e-12 at 64 orientations spread over SO(3): the design is
/// singular at every pose (a point at the joint, or base points on a line through O).
bool isArchitecturallySingular(const Manipulator& m);

}  // namespace loci
