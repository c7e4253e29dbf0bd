/// @file mechanism_path.hpp
/// @brief Paths of a design of any family checked against its singularity loci: rows
/// (t, coordinates) in the mechanism's coordinates (mm, degrees), interpolated linearly as
/// written, and every crossing of det D_ω = 0 along them, found with certainty.
#pragma once

#include <array>
#include <vector>

#include "kinematics/mechanism.hpp"
#include "kinematics/parametrisation.hpp"

namespace loci {

/// One row of a path: its time and the pose's coordinates (mm and degrees, in the order of
/// Mechanism::coordinates).
struct PoseRow {
  double t;
  PoseVector coordinates;
};

struct PoseCrossing {
  double t;                ///< bracketed to 1e-9 in t (4 units in the last place of t, if larger)
  PoseVector coordinates;  ///< the path's coordinates there
  bool touch;  ///< the function (det D_ω, or Δ_i) reaches 0 there without a sign change
  /// For a family with working modes, type I: the leg (1-based) at the boundary of its reach
  /// there, Δ_i = 0 (Mechanism::reachRate), stretched out or folded; where it is not a touch the
  /// path leaves or enters the working mode's reach. 0: a zero of det D_ω (type II).
  int reachLeg = 0;
  /// Type I: whether det D_ω falls to zero there too (type I and II coincide: the Agile Eye's
  /// curves), det Q (Mechanism::typeIIMatrix) at rounding's level, 1e-12 of its bound, beside it.
  bool alsoTypeII = false;
  /// Type I, a touch: met from out of reach (Δ_i < 0 beside it), the path reaching the boundary
  /// for an instant; else the path stays in reach.
  bool outside = false;
};

/// Every crossing of det D_ω = 0 along the path, in order of t (docs/MATHEMATICS.md, "Paths of
/// the other families"). On each stretch the position moves at a constant velocity and the
/// orientation turns at a rate and acceleration bounded by the parametrisation's turnBounds (a
/// planar family's φ at its constant rate), so typeIIDeterminantBound (mechanism.hpp) bounds |f'|
/// and |f''| of f(t) = det D_ω: a piece [a, b] is cleared when |f(a)| + |f(b)| exceeds |f'|'s bound
/// times its width, or when f(a) and f(b) have one sign and the smaller exceeds |f''|'s bound
/// times (b − a)² / 8 (linear interpolation's error); it holds exactly one zero when the signs
/// differ and f' (Jacobi's formula, typeIIDeterminantRate) cannot vanish on it; other pieces are
/// halved. Each crossing is bisected to 1e-9 in t. A family with working modes (the spherical
/// 3-RRR) has type I events too: each leg's margin of reach Δ_i(t) is searched the same way (its
/// rates bounded by Mechanism::reachRateBound), and det D_ω only between them, a tolerance clear,
/// where the legs reach the pose; there its rates grow without bound towards the boundary of reach,
/// so each piece is bounded over the orientations it holds (MotionBound's `around` and `spread`).
/// Needs capabilities().paths; throws std::invalid_argument for fewer than two rows.
std::vector<PoseCrossing> poseCrossings(const Mechanism& m, const Parametrisation& p,
                                        const std::vector<PoseRow>& rows);

/// Where the path is out of its working mode's reach (a leg cannot meet the platform's axis):
/// the stretches of t between the type I events of `crossings` (poseCrossings', which leaves out
/// a leg's boundary where another leg cannot reach the pose anyway) whose middle is out of reach,
/// as [from, to] pairs in order; none for a family without working modes.
std::vector<std::array<double, 2>> outOfReach(const Mechanism& m, const Parametrisation& p,
                                              const std::vector<PoseRow>& rows,
                                              const std::vector<PoseCrossing>& crossings);

}  // namespace loci
