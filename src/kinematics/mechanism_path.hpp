/// @file mechanism_path.hpp
/// @brief Paths of a design of any family checked against its singularity loci: rows
/// (t, coordinates) in the mechanism's coordinates (mm, degrees), interpolated linearly as
/// written, and every crossing of det D_ω = 0 along them, found with certainty.
#pragma once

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
  bool touch;              ///< det D_ω reaches 0 there without changing sign
};

/// Every crossing of det D_ω = 0 along the path, in order of t (docs/MATHEMATICS.md, "Paths of
/// the other families"). On each stretch the position moves at a constant velocity and the
/// orientation turns at a rate and acceleration bounded by the parametrisation's turnBounds (a
/// planar family's φ at its constant rate), so detDOmegaRateBound (mechanism.hpp) bounds |f'| and
/// |f''| of f(t) = det D_ω: a piece [a, b] is cleared when |f(a)| + |f(b)| exceeds |f'|'s bound
/// times its width, or when f(a) and f(b) have one sign and the smaller exceeds |f''|'s bound
/// times (b − a)² / 8 (linear interpolation's error); it holds exactly one zero when the signs
/// differ and f' (Jacobi's formula, detDOmegaRate) cannot vanish on it; other pieces are halved.
/// Each crossing is bisected to 1e-9 in t. Needs capabilities().paths; throws
/// std::invalid_argument for fewer than two rows.
std::vector<PoseCrossing> poseCrossings(const Mechanism& m, const Parametrisation& p,
                                        const std::vector<PoseRow>& rows);

}  // namespace loci
