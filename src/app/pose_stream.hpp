/// @file pose_stream.hpp
/// @brief Many poses at once: `loci pose -` and `loci fk -` read one triple a line (from standard
/// input, or a file) and write one line for each as it comes — CSV with a header, or JSON Lines.
#pragma once

#include <ostream>
#include <string>

#include "kinematics/manipulator.hpp"
#include "kinematics/mechanism.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/singularity.hpp"

namespace loci {

struct StreamInput {
  std::string source;     ///< "-" for standard input, else a file
  bool json = false;      ///< JSON Lines rather than CSV
  bool allModes = false;  ///< every working mode of each pose (streamMechanismPoses)
};

/// Each line `q1,q2,q3` (or blank-separated; an optional first line naming the coordinates; blank
/// and `#` lines skipped) analysed as `loci pose` does, one output line each. Memory stays
/// bounded; output is flushed whenever the next input line is not yet there. Stops at the first
/// bad line with InputError naming it (the lines before it are written).
void streamPoses(const StreamInput& input, const Manipulator& m, const Parametrisation& c,
                 const SingularityTolerance& tolerance, std::ostream& out);

/// The same for `L1,L2,L3` lines and `loci fk`: every assembly mode of each line's lengths.
void streamForwardPositions(const StreamInput& input, const Manipulator& m,
                            const Parametrisation& c, std::ostream& out);

/// The same for a design of any family (`m`): each line the design's coordinates in its order
/// (mm, degrees; an optional first line naming them), analysed as `loci pose` does: CSV with the
/// coordinates, the actuators (L1 … Ln, or a1 … an) and the paper's columns, or JSON Lines of
/// `loci pose --json` objects. A family with working modes has a `working_mode` column, and with
/// `allModes` a row for each mode of each pose (JSON: `working_modes` in each object). Out of
/// reach, the kinematic columns are empty and `singularity` says "out of reach".
void streamMechanismPoses(const StreamInput& input, const Mechanism& m, const Parametrisation& c,
                          const SingularityTolerance& tolerance, std::ostream& out);

}  // namespace loci
