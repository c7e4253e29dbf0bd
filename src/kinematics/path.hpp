/// @file path.hpp
/// @brief Paths checked against the singularity loci: a path of orientations (coordinates
/// against time) for its crossings of det D_ω = 0, its clearance and its near misses; a path of
/// actuator lengths for the assembly mode followed along it.
///
/// A path is rows (t, q) with t increasing, interpolated linearly in the coordinates as written
/// (so 350° → 370° turns 20°, 350° → 10° turns back 340°), or linearly in the lengths.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "kinematics/manipulator.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/types.hpp"

namespace loci {

struct PathRow {
  double t;
  Vec3 values;  ///< coordinates (degrees) or lengths (mm)
};

struct PathCrossing {
  double t;        ///< bracketed to 1e-9 in t (4 units in the last place of t, if larger)
  Vec3 anglesDeg;  ///< the path's coordinates there
  bool touch;      ///< det D_ω reaches 0 there without changing sign (two crossings within 1e-9)
};

/// Crossings are bracketed to 1e-9 in t — to 1e-9 of the stretch where it is shorter than 1, so
/// that the tolerance scales with the path — or to 4 units in the last place of t where that is
/// coarser.
inline double crossingTimeTolerance(double t, double stretch) {
  return std::max(1e-9 * std::min(1.0, stretch),
                  4 * std::numeric_limits<double>::epsilon() * std::abs(t));
}

/// The crossings found stretch by stretch (in order of t, each with `t` and `touch`), each
/// place once: a zero at a row is found by the stretches on both sides (two sign changes there
/// are none: a touch), and touches side by side are one; a sign change beside a touch is that
/// sign change.
template <typename Crossing>
std::vector<Crossing> mergedCrossings(const std::vector<Crossing>& found) {
  std::vector<Crossing> crossings;
  for (const Crossing& c : found) {
    if (!crossings.empty()) {
      Crossing& last = crossings.back();
      const double near = 4 * crossingTimeTolerance(c.t, 1.0);
      if (c.t - last.t <= near && (last.touch || c.touch || c.t == last.t)) {
        last.touch = last.touch == c.touch;
        continue;
      }
    }
    crossings.push_back(c);
  }
  return crossings;
}

struct PathNearMiss {
  double t;
  Vec3 anglesDeg;
  double clearance;  ///< radians
};

struct AnglePathReport {
  double minClearance;  ///< radians; 0 when the path crosses
  double minClearanceT;
  std::vector<PathCrossing> crossings;
  std::vector<PathNearMiss> nearMisses;
  long clearancesComputed = 0;  ///< the analysis's work, for benchmarks
};

/// Every crossing of det D_ω = 0 along the path, found with certainty: on each stretch,
/// |d det D_ω/dt| ≤ 3 H |ω| and |d² det D_ω/dt²| ≤ H (3 |ω̇| + 9 |ω|²) (H = Π 2 |A_i| |B_i|,
/// |ω|, |ω̇| bounded by the parametrisation's turnBounds), so a stretch is cleared when its ends'
/// values are too large for a zero between, and holds exactly one zero when det D_ω has opposite
/// signs at its ends and its derivative cannot vanish on it; others are halved. Each crossing is
/// then bisected to 1e-9 in t.
///
/// The clearance along the path: computed where it matters and bounded elsewhere (it is
/// 1-Lipschitz, and the path moves at most Σ |ω| dt), so that no stretch of the path below
/// `margin` by more than 5e-5 rad is missed. A near miss is the least clearance of a stretch below
/// the margin that has no crossing (one per stretch; golden-section search about the least sample).
AnglePathReport analyseAnglePath(const Manipulator& m, const Parametrisation& p,
                                 const std::vector<PathRow>& rows, double margin);

/// The crossings alone (as analyseAnglePath finds them), for figures.
std::vector<PathCrossing> pathCrossings(const Manipulator& m, const Parametrisation& p,
                                        const std::vector<PathRow>& rows);

struct ModeEvent {
  enum class Kind { Singular, Lost };
  Kind kind;
  double t;
  Mat3 rotation;  ///< the followed mode there (the last one found, for Lost)
};

struct LengthPathReport {
  int modesAtStart = 0;
  std::vector<Mat3> rotations;  ///< the followed mode at each row (up to where it is lost)
  std::vector<ModeEvent> events;
  double minClearance = 0;  ///< radians: 0 at the first event, else over the rows
  double minClearanceT = 0;
};

/// The assembly mode `mode` (0-based, in forwardPosition's order at the first row) followed
/// along a path of lengths: at each row the forward-position mode nearest the one before,
/// unambiguously (nearer than half the distance to any other, and within 0.25 rad), the step
/// halved where it is not, to 1e-9 in t. Between accepted steps the mode is taken to go on
/// continuously: a heuristic, not a proof (two sign changes of det D_ω within one step go unseen).
/// The mode is Lost where no mode continues it (it has met another at a fold of the singular
/// surface and both are gone), Singular where it passes det D_ω = 0 and goes on. Throws
/// std::out_of_range when the first row has no mode `mode`.
LengthPathReport followModeAlongPath(const Manipulator& m, const std::vector<PathRow>& rows,
                                     int mode);

}  // namespace loci
