/// @file forward_position.hpp
/// @brief Forward position: every orientation R with the given actuator lengths — every real
/// assembly mode, found by construction.
///
/// Each constraint |R B_i − A_i| = L_i reads A_iᵀ R B_i = c_i, c_i = (|A_i|² + |B_i|² − L_i²) / 2
/// (eq. 2–5): three quadrics in the unit quaternion of R, which meet in eight points counted in
/// ℂ (Bézout), all found at once by one eigenvalue problem (rotation_equations.hpp;
/// docs/MATHEMATICS.md, "Forward position"); the real ones are then polished by Newton's method
/// on SO(3).
#pragma once

#include <vector>

#include "kinematics/manipulator.hpp"
#include "kinematics/types.hpp"

namespace loci {

/// One assembly mode.
struct AssemblyMode {
  Mat3 rotation;    ///< R, frame B relative to frame A
  double residual;  ///< max_i |L_i(R) − L_i| (mm), at most 1e-9 mm
  bool merged;      ///< two modes meet here: R is type II singular (|det D_ω| normalised ≤ 1e-6)
};

/// Every real orientation whose actuator lengths are `lengths` (mm), nearest the identity first
/// (by the angle of R): none when no orientation has them, at most eight. Solutions that meet
/// (at a singularity) are given once, `merged`. Each reproduces the lengths to 1e-9 mm (to
/// 1e-13 of max_i (|A_i| + |B_i|) for designs above 10⁴ mm). Throws std::runtime_error
/// when the system is degenerate (a continuum of orientations, as for an architecturally
/// singular design).
std::vector<AssemblyMode> forwardPosition(const Manipulator& m, const Vec3& lengths);

}  // namespace loci
