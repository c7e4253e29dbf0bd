/// @file clearance.hpp
/// @brief The distance to singularity: the geodesic angle on SO(3) from an orientation to the
/// nearest orientation where det D_ω = 0 (type II), found globally and certified.
///
/// Method (docs/MATHEMATICS.md, "Clearance"). Orientations near R0 are written R(r) =
/// exp([r]×) R0; the geodesic angle from R0 to R(r) is |r| for |r| ≤ π, and that ball covers
/// SO(3). The cube [−π, π]³ of r is searched branch-and-bound, nearest cells first. A cell is
/// cleared when no orientation in it can be singular: every R(r) of a cell of half-diagonal δ
/// about r_c lies within the angle δ of R(r_c) (exp is 1-Lipschitz on SO(3), whose curvature
/// is positive), and along any geodesic from R(r_c), det D_ω moves by at most
/// |∇ det D_ω| s + 9/2 H s² (the rows of D_ω turn at unit rate; H = Π 2 |A_i| |B_i| bounds
/// det D_ω, Hadamard) and by at most Π(|row_i| + 2 |A_i| |B_i| s) − Π |row_i|. A cell whose
/// centre has det D_ω of the other sign than at R0 holds a singular orientation nearer than its
/// centre: bisection on the ray and a local descent to the nearest point of the surface give a
/// new best. Cells farther than the best less the tolerance are dropped.
///
/// Guarantee: no orientation nearer than `lowerBound` = angle − tolerance is singular (up to the
/// rounding of det D_ω), and `nearest`, at `angle`, is singular: |det D_ω| ≤ 1e-13 H after the
/// projection onto the surface, or a sign change of det D_ω bracketed on a ray to 1e-16 of its
/// length, or — only where det D_ω touches 0 without changing sign — a cell of size tolerance / 8
/// that could not be cleared. There is always one (an R that turns B_1 onto the line of A_1 makes
/// a row of D_ω zero), so `found` is false only in theory. Proof by bounds, not sampling.
#pragma once

#include "kinematics/manipulator.hpp"
#include "kinematics/types.hpp"

namespace loci {

struct ClearanceOptions {
  /// The certified gap, radians: lowerBound ≥ angle − tolerance.
  double tolerance = 1e-9;
};

struct Clearance {
  bool found = false;     ///< false: det D_ω ≠ 0 on all of SO(3) (angle and lowerBound are π)
  double angle = 0;       ///< geodesic angle (radians) from the pose to `nearest`
  double lowerBound = 0;  ///< no singular orientation is nearer than this (radians)
  Mat3 nearest = Mat3::Identity();  ///< the nearest singular orientation found
  long cellsVisited = 0;            ///< the search's work, for benchmarks and tests
};

/// The clearance of `rotation` from the type II singularities of `m` (see the file comment).
/// Zero at a singular orientation (|det D_ω| ≤ 1e-12 H), and so for every orientation of a
/// design with det D_ω ≡ 0. Throws std::invalid_argument for a tolerance that is not > 0.
Clearance singularityClearance(const Manipulator& m, const Mat3& rotation,
                               const ClearanceOptions& options = {});

}  // namespace loci
