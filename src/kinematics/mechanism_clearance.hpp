/// @file mechanism_clearance.hpp
/// @brief The distance to singularity for a design of a family whose pose has parts: within
/// the positions at the pose's orientation (mm), or within the orientations at its position
/// (the geodesic angle), to the nearest pose where det D_ω = 0, found globally and certified.
///
/// Method (docs/MATHEMATICS.md, "Clearance of the other families"): a branch and bound over
/// cells of the offset from the pose, nearest first, as the paper's clearance.hpp does on SO(3).
/// A cell of radius s about c is cleared where det D_ω's linear model at c, widened by
/// ½ K s² (K bounding |f''| along every straight line in the cell), cannot reach zero within
/// the part of the cell nearer than the best so far; a cell whose centre has the other sign
/// gives a new best by bisection towards the pose and a local descent to the nearest point.
/// - Orientations: R(r) = exp([r]×) R0 (a planar family: a turn r about z), |r| the geodesic
///   angle; K from the rows' bounds (Mechanism::dOmegaRowBounds) at the fixed position, turning at
///   rate 1 and the acceleration that the rotation vector's lines have (clearance.hpp). The cube
///   [−π, π]^k is all the orientations. For a family with working modes, the boundary of the
///   mode's reach (Mechanism::nearestReachBoundary, in closed form) is singular too (type I) and
///   ends the search: det D_ω's zeros are looked for within it, the cells' bounds taken over the
///   orientations each holds (MotionBound's `around` and `spread`).
/// - Positions: at a fixed orientation det D_ω is a polynomial of the position
///   (Mechanism::positionDegree: a conic for the planar 3-RPR, a cubic for the Gough–Stewart
///   platform), fitted exactly from its values about the pose in units of the characteristic
///   length ℓ; its Taylor coefficients give K. Positions are searched out to 1024 ℓ; where none
///   is singular within, a definite quadratic (or a non-zero constant) proves that none is
///   anywhere, else the outcome says how far the search went.
#pragma once

#include "kinematics/mechanism.hpp"
#include "kinematics/parametrisation.hpp"

namespace loci {

enum class ClearanceWithin { Position, Orientation };

struct PoseClearance {
  enum class Outcome {
    Found,       ///< `nearest` is singular, at `distance`; none is nearer than `lowerBound`
    NoneExists,  ///< no pose of the subspace is singular (proved)
    NoneWithin,  ///< none within `searched` (proved); farther ones not ruled out
  };
  /// Whether the search settled the distance: lowerBound is within the tolerance of it. A
  /// search stops after a work limit of cells (a few seconds); then the nearest cell it left
  /// is the lower bound, the gap is the undecided part, and settled is false (NoneWithin too,
  /// when it stopped before finding any zero: `searched` is then where it stopped).
  bool settled = true;
  Outcome outcome = Outcome::Found;
  double distance = 0;    ///< mm (positions) or radians (orientations)
  double lowerBound = 0;  ///< no singular pose of the subspace is nearer
  double searched = 0;    ///< NoneWithin: the radius searched (mm or radians)
  PoseVector nearest;     ///< the nearest singular pose's coordinates (mm, degrees)
  /// Where the nearest singular pose is on the boundary of the working mode's reach (type I, a
  /// leg stretched out or folded: Mechanism::nearestReachBoundary), that leg (1-based); 0 where
  /// it is a zero of det D_ω (type II).
  int reachLeg = 0;
  long cellsVisited = 0;  ///< the search's work, for benchmarks and tests
};

/// Cells a search visits by default before it stops (a few seconds in a release build): past
/// it the nearest cell left is the lower bound, and the gap to the nearest zero found is said.
inline constexpr long kDefaultClearanceWorkLimit = 250'000;

/// The clearance of the pose `coordinates` (mm, degrees) of `m` within the positions or the
/// orientations, to `tolerance` (radians, or that many characteristic lengths), the search
/// stopped after `workLimit` cells (≥ 1). Zero at a singular pose (|det D_ω| ≤ 1e-12 of its
/// bound there). Needs capabilities().clearance and a pose with that part; throws
/// std::invalid_argument otherwise.
PoseClearance poseClearance(const Mechanism& m, const Parametrisation& p,
                            const PoseVector& coordinates, ClearanceWithin within,
                            double tolerance = 1e-9, long workLimit = kDefaultClearanceWorkLimit);

}  // namespace loci
