/// @file clearance_command.cpp
#include "app/clearance_command.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/arguments.hpp"
#include "app/cli.hpp"
#include "app/json_output.hpp"
#include "app/subcommand.hpp"
#include "app/text_output.hpp"
#include "io/input_error.hpp"
#include "io/manipulator_file.hpp"
#include "io/path_csv.hpp"
#include "kinematics/clearance.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/mechanism_clearance.hpp"

namespace loci {
namespace {

/// --work-limit at most: each cell visited queues up to 2^k cells (40 bytes each for a hexapod's
/// orientations, k = 3), so ten million visits keep at most 2.8 GB of cells, about twice that
/// while the queue's storage grows.
constexpr long kMaxClearanceWorkLimit = 10'000'000;

/// `loci clearance` of a design of another family than the paper's (clearance_command.hpp).
void runMechanismClearance(const ClearanceCommandOptions& options, const Mechanism& m,
                           const Parametrisation& convention, std::ostream& out) {
  const std::string family(m.family());
  if (!m.capabilities().clearance)
    throw InputError("clearance: the family " + family + " has no clearance yet");
  const bool hasPosition = m.positionColumns() > 0, hasOrientation = m.dof() > m.positionColumns();
  if (!options.within && hasPosition && hasOrientation)
    throw InputError("clearance: a " + family +
                     " pose has a position and an orientation: say --within position (mm, at its "
                     "orientation) or --within orientation (degrees, at its position)");
  if (options.within && *options.within != "position" && *options.within != "orientation")
    throw InputError("--within '" + *options.within + "': must be position or orientation");
  const bool position = options.within ? *options.within == "position" : hasPosition;
  if (position ? !hasPosition : !hasOrientation)
    throw InputError("--within " + *options.within + ": a " + family + " pose has no " +
                     *options.within);
  const PoseVector q = mechanismCoordinatesArgument(options.angles, m, convention, "clearance");
  if (!m.kinematics(m.poseOf(convention, q).pose).reachable)
    throw InputError("clearance: the pose is out of reach of working mode " + m.workingMode() +
                     " (a leg cannot meet the platform's axis there); `loci pose --all-modes` "
                     "says which working modes reach it");
  // As a path's (io/path_csv.hpp): beyond these a determinant of the design's size overflows.
  const std::vector<Quantity> names = m.coordinates(convention);
  for (int j = 0; j < m.dof(); ++j) {
    const bool angle = names[j].unit == Unit::Degree;
    if (std::abs(q[j]) > (angle ? kMaxPathAngle : kMaxPathLength))
      throw InputError(names[j].name + " '" + options.angles[j] + "': beyond " +
                       (angle ? "±36000° (a hundred turns)" : "±1e9 mm"));
  }
  const long workLimit = options.workLimit.value_or(kDefaultClearanceWorkLimit);
  const std::string limitCells = std::to_string(workLimit) + (workLimit == 1 ? " cell" : " cells");
  const PoseClearance c = poseClearance(
      m, convention, q, position ? ClearanceWithin::Position : ClearanceWithin::Orientation, 1e-9,
      workLimit);
  const Pose pose = m.poseOf(convention, q).pose;
  const bool found = c.outcome == PoseClearance::Outcome::Found;
  // Distances in mm, or angles in degrees.
  const auto measure = [&](double d) { return position ? d : degrees(d); };
  const std::string unit = position ? " mm" : "°";
  const std::string part = position ? "position" : "orientation";
  const std::string where = position ? "at this orientation" : "at this position";
  std::string statement;
  if (c.outcome == PoseClearance::Outcome::NoneExists)
    statement = "no " + part + " " + where + " is singular (proved)";
  else if (c.outcome == PoseClearance::Outcome::NoneWithin)
    statement = "no " + part + " " + where + " within " + fixed(measure(c.searched), 6) + unit +
                " is singular (searched and certified); farther ones are not ruled out" +
                (c.settled ? "" : " (the search stopped at its work limit of " + limitCells + ")");
  else if (!c.settled)
    statement = "the search stopped at its work limit of " + limitCells + ": no " + part +
                " nearer than " + fixed(measure(c.lowerBound), 9) + unit +
                " is singular, and between that and " + fixed(measure(c.distance), 9) + unit +
                " it is undecided";
  const bool hasModes = !m.workingMode().empty();
  // What the nearest singular pose is, in words.
  const std::string nearestKind = c.reachLeg > 0
                                      ? "on the boundary of working mode " + m.workingMode() +
                                            "'s reach, where leg " + std::to_string(c.reachLeg) +
                                            " is stretched out or folded (type I)"
                                      : "where det D_ω = 0";
  if (options.json) {
    const std::string key = position ? "_mm" : "_deg";
    nlohmann::json nearest = nullptr;
    if (found) {
      const Pose at = m.poseOf(convention, c.nearest).pose;
      const PoseKinematics k = m.kinematics(at);
      nearest = {{"coordinates", coordinatesJson(names, c.nearest)},
                 {"det_D_omega", numberJson(k.detDOmega)},
                 {"det_D_omega_normalised", numberJson(m.normalisedDetDOmega(at))}};
      if (hasModes) {
        nearest["singularity"] = c.reachLeg > 0 ? "type I" : "type II";
        nearest["leg"] = c.reachLeg > 0 ? nlohmann::json(c.reachLeg) : nlohmann::json(nullptr);
        nearest["det_C"] = numberJson(k.detC);
      }
    }
    nlohmann::json j{
        {"mechanism", family},
        {"coordinates", coordinatesJson(names, q)},
        {"within", part},
        {"det_D_omega", m.kinematics(pose).detDOmega},
        {"det_D_omega_normalised", m.normalisedDetDOmega(pose)},
        {"clearance" + key, found ? nlohmann::json(measure(c.distance)) : nullptr},
        {"lower_bound" + key, measure(c.lowerBound)},
        {"settled", c.settled},
        {"cells_visited", c.cellsVisited},
        {"nearest", nearest},
        {"statement", statement.empty() ? nlohmann::json(nullptr) : nlohmann::json(statement)}};
    if (m.dof() - m.positionColumns() == 3) j["convention"] = convention.name;
    if (hasModes) j["working_mode"] = m.workingMode();
    out << jsonText(j) << '\n';
    return;
  }
  out << "pose          " << poseCoordinatesText(names, q) << "\n";
  out << "mechanism     " << family;
  if (m.dof() - m.positionColumns() == 3)
    out << ", convention " << convention.name << ": " << convention.formula;
  out << "\n";
  if (hasModes) out << "working mode  " << m.workingMode() << "\n";
  out << "within        the " << part << "s " << where << "\n";
  if (!found) {
    out << "clearance     none: " << statement << "\n";
    return;
  }
  out << "clearance     " << fixed(measure(c.distance), 9) << unit << " ("
      << (position ? "distance" : "geodesic angle") << " to the nearest " << part << " "
      << nearestKind << ")\n"
      << "nearest       " << poseCoordinatesText(names, c.nearest) << "\n";
  if (c.settled)
    out << "certified     no " << part << " nearer than " << fixed(measure(c.lowerBound), 9) << unit
        << " is singular\n";
  else
    out << "certified     " << statement << "\n";
}

}  // namespace

SubcommandRun clearanceCommand(CLI::App& command) {
  auto options = std::make_shared<ClearanceCommandOptions>();
  CLI::App* clearance = &command;
  clearance
      ->add_option("angles", options->angles,
                   "The pose's coordinates: three angles in degrees, θ1 θ2 θ3 (r1 r2 r3 for "
                   "rotvec); for a design of another family (--manipulator) its own, in mm and "
                   "degrees: x y phi (planar-3rpr), x y z and --convention's three angles "
                   "(gough-stewart)")
      ->required()
      ->expected(1, -1);  // counted by loci, which says how many it wants
  clearance->add_option("--convention", options->convention,
                        "Orientation convention (default xyz; as for pose)");
  clearance->add_option(
      "--manipulator", options->manipulatorFile,
      "Manipulator TOML file (its mechanism family and geometry, mm); default: the paper's "
      "geometry");
  clearance->add_option("--within", options->within,
                        "For a pose of a position and an orientation: position (the distance in "
                        "mm to the nearest singular position at its orientation) or orientation "
                        "(the geodesic angle to the nearest singular orientation at its "
                        "position); the paper's family: orientation");
  clearance
      ->add_option("--work-limit", options->workLimit,
                   "For a design of another family: the cells the certified search visits at "
                   "most before it stops and says what is undecided (default " +
                       std::to_string(kDefaultClearanceWorkLimit) + ", a few seconds; at most " +
                       std::to_string(kMaxClearanceWorkLimit) + ")")
      ->check(CLI::Range(1L, kMaxClearanceWorkLimit));
  clearance->add_option("--working-mode", options->workingMode,
                        "For a design with working modes (spherical-3rrr): which, +++ … --- "
                        "(default +++); its reach's boundary is singular too (type I)");
  clearance->add_flag("--json", options->json, "Print one JSON object");
  return [options] {
    runClearance(*options, std::cout);
    return kExitSuccess;
  };
}

void runClearance(const ClearanceCommandOptions& options, std::ostream& out) {
  const Parametrisation& convention = conventionArgument(options.convention);
  if (options.manipulatorFile) {
    DesignFile design = loadDesignFile(*options.manipulatorFile);
    if (!design.paper) {
      const std::unique_ptr<Mechanism> m =
          workingModeArgument(std::move(design.mechanism), options.workingMode);
      runMechanismClearance(options, *m, convention, out);
      return;
    }
  }
  refuseWorkingModeOfThePapers(options.workingMode);
  if (options.workLimit)
    throw InputError(
        "--work-limit: the paper's family's clearance always settles over all of "
        "SO(3); the work limit is for a design of another family");
  if (options.within && *options.within != "orientation")
    throw InputError("--within '" + *options.within +
                     "': a pose of the paper's family is an orientation: its clearance is "
                     "within the orientations (--within orientation)");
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
