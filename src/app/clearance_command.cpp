/// @file clearance_command.cpp
#include "app/clearance_command.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/arguments.hpp"
#include "app/cli.hpp"
#include "app/json_output.hpp"
#include "app/subcommand.hpp"
#include "app/text_output.hpp"
#include "kinematics/clearance.hpp"
#include "kinematics/jacobians.hpp"

namespace loci {

SubcommandRun clearanceCommand(CLI::App& command) {
  auto options = std::make_shared<ClearanceCommandOptions>();
  CLI::App* clearance = &command;
  clearance
      ->add_option("angles", options->angles,
                   "The three coordinates in degrees: θ1 θ2 θ3 (r1 r2 r3 for rotvec)")
      ->required()
      ->expected(1, -1);  // counted by loci, which says how many it wants
  clearance->add_option("--convention", options->convention,
                        "Orientation convention (default xyz; as for pose)");
  clearance->add_option(
      "--manipulator", options->manipulatorFile,
      "Manipulator TOML file (base, platform; mm); default: the paper's geometry");
  clearance->add_flag("--json", options->json, "Print one JSON object");
  return [options] {
    runClearance(*options, std::cout);
    return kExitSuccess;
  };
}

void runClearance(const ClearanceCommandOptions& options, std::ostream& out) {
  const Parametrisation& convention = conventionArgument(options.convention);
  const Vec3 angles = coordinatesArgument(options.angles, convention, "clearance");
  const Manipulator manipulator = manipulatorArgument(options.manipulatorFile);

  const Mat3 rotation = convention.orientation(radians(angles)).rotation;
  const Clearance c = singularityClearance(manipulator, rotation);
  const Vec3 nearestAngles = convention.coordinatesInRangeDeg(c.nearest);
  if (options.json) {
    nlohmann::json nearest = nullptr;
    if (c.found)
      nearest = {{"angles_deg", vectorJson(nearestAngles)},
                 {"quaternion", quaternionJson(c.nearest)},
                 {"rotation", matrixJson(c.nearest)},
                 {"det_D_omega", jacobianDOmega(manipulator, c.nearest).determinant()}};
    out << jsonText({{"angles_deg", vectorJson(angles)},
                     {"convention", convention.name},
                     {"det_D_omega", jacobianDOmega(manipulator, rotation).determinant()},
                     {"clearance_deg", clearanceJson(c)},
                     {"lower_bound_deg", degrees(c.lowerBound)},
                     {"nearest", nearest}})
        << '\n';
    return;
  }
  out << "pose          " << coordinatesText(convention, angles) << ", convention "
      << convention.name << ": " << convention.formula << "\n";
  if (!c.found) {
    out << "clearance     none: det D_ω ≠ 0 at every orientation (checked over all of SO(3))\n";
    return;
  }
  out << "clearance     " << clearanceText(c)
      << " (geodesic angle to the nearest orientation where det D_ω = 0)\n"
      << "nearest       " << rotationCoordinatesText(convention, nearestAngles)
      << "; quaternion (w, x, y, z) = " << quaternionText(c.nearest) << "\n"
      << "certified     no orientation nearer than " << fixed(degrees(c.lowerBound), 9)
      << "° is singular\n";
}

}  // namespace loci
