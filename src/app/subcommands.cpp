/// @file subcommands.cpp
/// @brief The table of subcommands: one row each. `loci --help`, the check of an unknown
/// subcommand, the hand-over to loci-render and the bad-input case that lists every name
/// (tests/CMakeLists.txt reads the names from the rows below) all come from it.
#include <array>

#include "app/subcommand.hpp"

// The `loci` front is built without the subcommands that render (LOCI_WITH_RENDERER unset):
// their rows keep name and description, and loci-render runs them.
#ifdef LOCI_WITH_RENDERER
#define LOCI_RENDERER(definition) &definition
#else
#define LOCI_RENDERER(definition) nullptr
#endif

namespace loci {

std::span<const Subcommand> subcommands() {
  static const std::array rows{
      // clang-format off
      Subcommand{"pose", "Kinematics of one pose: lengths, Jacobians, determinants, condition "
                 "number, singularity", false, &poseCommand},
      Subcommand{"fk", "Forward position: every orientation (assembly mode) with the given "
                 "actuator lengths", false, &fkCommand},
      Subcommand{"clearance", "Distance to singularity: the geodesic angle from a pose to the "
                 "nearest orientation where det D_ω = 0, found globally (docs/poses.md, \"Clearance\")",
                 false, &clearanceCommand},
      Subcommand{"path", "Check a path (CSV: t,theta1,theta2,theta3, or actuators t,L1,L2,L3 or t,a1,a2,a3) against the "
                 "singularity loci: crossings, clearance, near misses, the assembly mode followed",
                 false, &pathCommand},
      Subcommand{"compare", "Compare a rendered PNG with its baseline: exit 0 if they match, 1 if "
                 "not", true, LOCI_RENDERER(compareCommand)},
      Subcommand{"render", "Render scene files (TOML) into PNG figures, offscreen", true,
                 LOCI_RENDERER(renderCommand)},
      Subcommand{"info", "Print what made a figure: loci's version, the scene and its SHA-256, "
                 "the manipulator, the parametrisation, the sampling", false, &infoCommand},
      Subcommand{"merge-manifests", "Check the manifests of a sharded loci render: exit 0 when "
                 "every scene of the list was rendered exactly once, 1 if not", true,
                 LOCI_RENDERER(mergeManifestsCommand)},
      Subcommand{"schema", "Print the scene file schema (every key, its type, default and "
                 "meaning)", false, &schemaCommand},
      // clang-format on
  };
  return rows;
}

}  // namespace loci
