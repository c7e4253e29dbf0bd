/// @file forward_position.hpp
/// @brief Forward position: every orientation R with the given actuator lengths — every real
/// assembly mode, found by construction.
///
/// Each constraint |R B_i − A_i| = L_i reads A_iᵀ R B_i = c_i, c_i = (|A_i|² + |B_i|² − L_i²) / 2
/// (eq. 2–5), and with R written by a unit quaternion q, A_iᵀ R(q) B_i = qᵀ M_i q is a quadratic
/// form: three quadrics qᵀ (M_i − c_i I) q = 0 in the projective space of q, which meet in eight
/// points counted in ℂ (Bézout), q and −q the same rotation. loci solves them as an eigenvalue
/// problem (docs/MATHEMATICS.md, "Forward position"): the null space of the system's Macaulay
/// matrix of degree 4 holds the monomials of every solution, and multiplication by a linear form
/// on it has the solutions' values as eigenvalues, so all eight come at once; the real ones are
/// then polished by Newton's method on SO(3). A fixed generic turn of the platform frame first
/// moves the chart's blind spot (the half-turns, w = 0) away from every solution.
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
