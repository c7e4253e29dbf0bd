/// @file assembly_mode_path.hpp
/// @brief A path of a design's actuators (any family with forward kinematics: the paper's
/// lengths have their own, kinematics/path.hpp), followed by one assembly mode: where the
/// platform goes as the actuators move, and where it meets a singularity on the way.
///
/// Method (docs/MATHEMATICS.md, "Paths of actuators"): the actuators move linearly between rows.
/// At each step every assembly mode of the actuators there (Mechanism::assemblyModes) is found,
/// and the followed one is the mode nearest the one before, in the distance angle + |Δp| / ℓ (the
/// geodesic angle between the orientations, radians, and the positions' distance in
/// characteristic lengths ℓ), when it is unambiguous: nearer than half the distance to any other
/// and within 0.25. Where it is not, the step is halved, to 1e-9 in t. Between accepted steps the
/// mode is taken to go on continuously: a heuristic, not a proof, as for the paper's lengths. On
/// the way:
/// - type II: det D_ω (of the legs as the actuators set them) changes sign, or the mode is
///   ambiguous down to 1e-9 in t and goes on: it passes a singularity;
/// - type I, for a family with working modes: the working mode in which the pose has these
///   actuators changes (a leg passes its stretched-out or folded pose, C_ii = 0);
/// - lost: no mode continues it (it met another at a fold of the actuators' map, det D_ω = 0).
/// Sign changes are bisected to 1e-9 in t.
#pragma once

#include <string>
#include <vector>

#include "kinematics/mechanism.hpp"
#include "kinematics/parametrisation.hpp"

namespace loci {

/// One row of a path of actuators: its time and the actuators' values (mm, degrees, in the
/// order of Mechanism::actuators).
struct ActuatorRow {
  double t;
  PoseVector actuators;
};

struct AssemblyModeEvent {
  enum class Kind {
    TypeII,  ///< det D_ω = 0: the mode passes a singularity
    TypeI,   ///< the working mode changes: leg `leg` stretched out or folded
    Lost,    ///< no mode continues the one followed
  };
  Kind kind;
  double t;
  PoseVector coordinates;   ///< the followed mode's pose there (mm, degrees)
  int leg = 0;              ///< TypeI: the first leg (1-based) whose sign changes
  std::string workingMode;  ///< TypeI: the working mode after it
};

struct ActuatorPathReport {
  int modesAtStart = 0;  ///< of the first row (in the working mode asked, when one is)
  /// The followed mode's pose at each row (mm, degrees), up to where it is lost.
  std::vector<PoseVector> coordinates;
  /// The working mode of each of those rows' poses ("" for a family with none, or where none
  /// has the actuators to 1e-6).
  std::vector<std::string> workingModes;
  std::vector<AssemblyModeEvent> events;
};

/// The least clearance (mechanism_clearance.hpp, within the orientations) of the followed
/// mode's poses at the rows, each in its working mode: a row is skipped where it cannot be
/// nearer than the least so far (the clearance is 1-Lipschitz in the turn since the last one
/// computed). Each search stops after `workLimit` cells; where one did, `settled` is false and
/// the least is a lower bound.
struct PathClearance {
  double least = 0;  ///< radians
  double t = 0;      ///< where
  bool settled = true;
};

/// For a design whose pose is an orientation (positionColumns() == 0) with clearance; 0 at the
/// first event where `report` has one.
PathClearance leastClearanceAlong(const Mechanism& m, const Parametrisation& c,
                                  const std::vector<ActuatorRow>& rows,
                                  const ActuatorPathReport& report, long workLimit);

/// How many assembly modes `actuators` have (in `workingMode`, when it is not empty): those
/// followAssemblyMode numbers at a path's first row.
int assemblyModeCount(const Mechanism& m, const Parametrisation& c, const PoseVector& actuators,
                      const std::string& workingMode = "");

/// Follows the assembly mode `mode` (0-based, in assemblyModes' order at the first row, counting
/// only those in `workingMode` when it is not empty, as `loci fk --working-mode` lists them)
/// along `rows`. Needs capabilities().forwardKinematics (std::logic_error otherwise); throws
/// std::invalid_argument for fewer than two rows, std::out_of_range when the first row has no
/// mode `mode`, std::runtime_error where a continuum of poses has the actuators.
ActuatorPathReport followAssemblyMode(const Mechanism& m, const Parametrisation& c,
                                      const std::vector<ActuatorRow>& rows, int mode,
                                      const std::string& workingMode = "");

}  // namespace loci
