/// @file rotation_equations.hpp
/// @brief Every rotation R with a_iᵀ R b_i = c_i for three given (a_i, b_i, c_i): the equations
/// of a spherical mechanism's forward position whatever its legs (the paper's prismatic legs,
/// |R B_i − A_i| = L_i, give a_i = A_i, b_i = B_i, c_i = (|A_i|² + |B_i|² − L_i²) / 2).
///
/// With R written by a unit quaternion q, a_iᵀ R(q) b_i = qᵀ M_i q is a quadratic form: three
/// quadrics qᵀ (M_i − c_i I) q = 0 in the projective space of q, which meet in eight points
/// counted in ℂ (Bézout), q and −q the same rotation. They are solved as an eigenvalue problem
/// (docs/MATHEMATICS.md, "Forward position"): the null space of the system's Macaulay matrix of
/// degree 4 holds the monomials of every solution, and multiplication by a linear form on it
/// has the solutions' values as eigenvalues, so all eight come at once. A fixed generic turn of
/// the platform frame first moves the chart's blind spot (the half-turns, w = 0) away from
/// every solution.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "kinematics/types.hpp"

namespace loci {

/// aᵀ R b = c, one equation on a rotation R (a in the base frame, b in the platform frame).
struct RotationEquation {
  Vec3 a;
  Vec3 b;
  double c = 0;
};

/// The candidates for every real R solving the three equations: at most eight, each to the
/// eigenvalue problem's accuracy (to polish), complex solutions left out (with a margin, so
/// that a nearly real pair is kept: a caller's polishing tells). Nothing when the system is
/// degenerate for every chart tried (a continuum of solutions, or solutions the method cannot
/// separate).
std::optional<std::vector<Mat3>> rotationsSolving(const std::array<RotationEquation, 3>& equations);

/// Three equations g(R) = 0 on a rotation and their Jacobian J(R), g(exp([δ]×) R) ≈ g(R) + J δ.
struct RotationResidual {
  std::function<Vec3(const Mat3&)> g;
  std::function<Mat3(const Mat3&)> jacobian;
};

/// Newton's method on SO(3) from `r`, R ← exp([δ]×) R with J δ = −g(R) in least squares, damped
/// a little so that it passes where J is singular, each step halved (up to 8 times) while it does
/// not lower max_i |g_i(R)|; at most 60 steps. Returns max_i |g_i(R)| at the end.
double polishRotation(const RotationResidual& residual, Mat3& r);

}  // namespace loci
