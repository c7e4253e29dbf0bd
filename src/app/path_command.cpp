/// @file path_command.cpp
#include "app/path_command.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>

#include "app/arguments.hpp"
#include "app/cli.hpp"
#include "app/json_output.hpp"
#include "app/subcommand.hpp"
#include "app/text_output.hpp"
#include "io/input_error.hpp"
#include "io/manipulator_file.hpp"
#include "io/path_csv.hpp"
#include "kinematics/assembly_mode_path.hpp"
#include "kinematics/forward_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/mechanism_path.hpp"

namespace loci {
namespace {

std::string timeText(double t) {
  return fixed(t, 9);
}

std::string_view eventName(ModeEvent::Kind kind) {
  return kind == ModeEvent::Kind::Lost ? "lost" : "singular";
}

int reportAngles(const PathFile& path, const std::string& name, const Parametrisation& c,
                 const Manipulator& m, double margin, bool json, std::ostream& out) {
  const AnglePathReport r = analyseAnglePath(m, c, path.rows, margin);
  const bool clear = r.crossings.empty() && r.nearMisses.empty() && r.minClearance >= margin;
  if (json) {
    nlohmann::json crossings = nlohmann::json::array(), nearMisses = nlohmann::json::array();
    for (const PathCrossing& x : r.crossings)
      crossings.push_back(
          {{"t", x.t}, {"angles_deg", vectorJson(x.anglesDeg)}, {"touch", x.touch}});
    for (const PathNearMiss& n : r.nearMisses)
      nearMisses.push_back({{"t", n.t},
                            {"angles_deg", vectorJson(n.anglesDeg)},
                            {"clearance_deg", degrees(n.clearance)}});
    out << jsonText({{"file", name},
                     {"rows", path.rows.size()},
                     {"convention", c.name},
                     {"margin_deg", degrees(margin)},
                     {"min_clearance_deg", degrees(r.minClearance)},
                     {"min_clearance_t", r.minClearanceT},
                     {"crossings", crossings},
                     {"near_misses", nearMisses},
                     {"clear", clear}})
        << '\n';
    return clear ? kExitSuccess : kExitFailure;
  }
  out << "path          " << name << ": " << path.rows.size() << " rows of coordinates, t from "
      << shortest(path.rows.front().t) << " to " << shortest(path.rows.back().t) << ", convention "
      << c.name << ": " << c.formula << "\n";
  out << "clearance     least " << fixed(degrees(r.minClearance), 6)
      << "° at t = " << timeText(r.minClearanceT) << "\n";
  out << "crossings     " << r.crossings.size() << " of det D_ω = 0\n";
  for (const PathCrossing& x : r.crossings)
    out << "  t = " << timeText(x.t) << "  " << coordinatesText(c, x.anglesDeg)
        << (x.touch ? "  (touches: det D_ω does not change sign)" : "") << "\n";
  out << "near misses   " << r.nearMisses.size() << " below the margin of "
      << fixed(degrees(margin), 6) << "°\n";
  for (const PathNearMiss& n : r.nearMisses)
    out << "  t = " << timeText(n.t) << "  " << coordinatesText(c, n.anglesDeg) << "  clearance "
        << fixed(degrees(n.clearance), 6) << "°\n";
  out << (clear
              ? "clear         the path keeps clear of the singularity loci by the margin\n"
              : "not clear     the path crosses the singularity loci or comes within the margin\n");
  return clear ? kExitSuccess : kExitFailure;
}

int reportLengths(const PathFile& path, const std::string& name, const Parametrisation& c,
                  const Manipulator& m, double margin, int mode, bool json, std::ostream& out) {
  LengthPathReport r;
  try {
    r = followModeAlongPath(m, path.rows, mode);
  } catch (const std::out_of_range&) {
    throw InputError("--mode " + std::to_string(mode + 1) + ": the first row of " + name + " has " +
                     std::to_string(forwardPosition(m, path.rows.front().values).size()) +
                     " assembly modes");
  } catch (const std::runtime_error& e) {
    throw InputError(name + ": " + e.what());
  }
  const bool clear = r.events.empty() && r.minClearance >= margin;
  const auto anglesOf = [&](const Mat3& rotation) { return c.coordinatesInRangeDeg(rotation); };
  if (json) {
    nlohmann::json events = nlohmann::json::array();
    for (const ModeEvent& e : r.events)
      events.push_back({{"t", e.t},
                        {"event", eventName(e.kind)},
                        {"angles_deg", vectorJson(anglesOf(e.rotation))},
                        {"quaternion", quaternionJson(e.rotation)},
                        {"det_D_omega", jacobianDOmega(m, e.rotation).determinant()}});
    out << jsonText({{"file", name},
                     {"rows", path.rows.size()},
                     {"convention", c.name},
                     {"margin_deg", degrees(margin)},
                     {"mode", mode + 1},
                     {"modes_at_start", r.modesAtStart},
                     {"rows_followed", r.rotations.size()},
                     {"min_clearance_deg", degrees(r.minClearance)},
                     {"min_clearance_t", r.minClearanceT},
                     {"mode_events", events},
                     {"clear", clear}})
        << '\n';
    return clear ? kExitSuccess : kExitFailure;
  }
  out << "path          " << name << ": " << path.rows.size() << " rows of lengths, t from "
      << shortest(path.rows.front().t) << " to " << shortest(path.rows.back().t) << "\n";
  out << "mode          " << mode + 1 << " of the " << r.modesAtStart
      << " assembly modes at the first row, followed through " << r.rotations.size()
      << " rows; convention " << c.name << "\n";
  out << "clearance     least " << fixed(degrees(r.minClearance), 6)
      << "° at t = " << timeText(r.minClearanceT)
      << (r.events.empty() ? " (over the rows)\n" : " (an event)\n");
  out << "events        " << r.events.size() << "\n";
  for (const ModeEvent& e : r.events)
    out << "  t = " << timeText(e.t) << "  "
        << (e.kind == ModeEvent::Kind::Lost
                ? "the mode is lost: it meets another at a fold and no orientation continues it"
                : "the mode passes a singularity (det D_ω = 0)")
        << "  " << rotationCoordinatesText(c, anglesOf(e.rotation)) << "\n";
  out << (clear ? "clear         the mode keeps clear of the singularity loci by the margin at "
                  "every row\n"
                : "not clear     the mode meets the singularity loci or comes within the margin\n");
  return clear ? kExitSuccess : kExitFailure;
}

/// `loci path` of a design of another family than the paper's: every crossing of
/// det D_ω = 0 along a path of its coordinates.
int reportPoses(const PosePathFile& path, const std::string& name, const Parametrisation& c,
                const Mechanism& m, bool json, std::ostream& out) {
  const std::vector<PoseCrossing> crossings = poseCrossings(m, c, path.rows);
  const std::vector<std::array<double, 2>> away = outOfReach(m, c, path.rows, crossings);
  const std::vector<Quantity> names = m.coordinates(c);
  const bool clear = crossings.empty() && away.empty();
  const bool angles = m.dof() - m.positionColumns() == 3;
  const bool hasModes = !m.workingMode().empty();
  // What each crossing is, in words.
  const auto kind = [&](const PoseCrossing& x) -> std::string {
    if (x.reachLeg == 0)
      return x.touch    ? "touches: det D_ω does not change sign"
             : hasModes ? "type II: det D_ω changes sign"
                        : "";
    const std::string leg = "leg " + std::to_string(x.reachLeg);
    const std::string both = x.alsoTypeII ? ", and det D_ω = 0 there too" : "";
    return "type I: " + leg +
           (x.touch ? (x.outside ? " at the boundary of its reach for an instant, the path out "
                                   "of reach on either side"
                                 : " stretched out or folded, the path staying in reach") +
                          both
                    : " at the boundary of its reach" + both);
  };
  if (json) {
    nlohmann::json list = nlohmann::json::array();
    for (const PoseCrossing& x : crossings) {
      nlohmann::json entry{
          {"t", x.t}, {"coordinates", coordinatesJson(names, x.coordinates)}, {"touch", x.touch}};
      if (hasModes) {
        entry["singularity"] = x.reachLeg == 0 ? "type II"
                               : x.alsoTypeII  ? "type I and II"
                                               : "type I";
        entry["leg"] = x.reachLeg > 0 ? nlohmann::json(x.reachLeg) : nlohmann::json(nullptr);
      }
      list.push_back(entry);
    }
    nlohmann::json j{{"file", name},
                     {"rows", path.rows.size()},
                     {"mechanism", m.family()},
                     {"crossings", list},
                     {"clear", clear}};
    if (angles) j["convention"] = c.name;
    if (hasModes) {
      j["working_mode"] = m.workingMode();
      nlohmann::json stretches = nlohmann::json::array();
      for (const auto& [from, to] : away) stretches.push_back({from, to});
      j["out_of_reach"] = stretches;
    }
    out << jsonText(j) << '\n';
    return clear ? kExitSuccess : kExitFailure;
  }
  std::string columns;
  for (const Quantity& q : names) columns += "," + q.name;
  out << "path          " << name << ": " << path.rows.size() << " rows of t" << columns
      << ", t from " << shortest(path.rows.front().t) << " to " << shortest(path.rows.back().t)
      << "\n";
  out << "mechanism     " << m.family();
  if (angles) out << ", convention " << c.name << ": " << c.formula;
  out << "\n";
  if (hasModes) out << "working mode  " << m.workingMode() << "\n";
  out << "crossings     " << crossings.size()
      << (hasModes ? " of det D_ω = 0 (type II) or of the boundary of reach (type I)\n"
                   : " of det D_ω = 0\n");
  for (const PoseCrossing& x : crossings) {
    const std::string words = kind(x);
    out << "  t = " << timeText(x.t) << "  " << poseCoordinatesText(names, x.coordinates)
        << (words.empty() ? "" : "  (" + words + ")") << "\n";
  }
  for (const auto& [from, to] : away)
    out << "out of reach  t = " << timeText(from) << " to " << timeText(to) << ": working mode "
        << m.workingMode() << " cannot reach these poses\n";
  out << (clear ? "clear         the path does not cross the singularity loci (its clearance "
                  "along the way is not computed for this family)\n"
          : crossings.empty() ? "not clear     the path is out of the working mode's reach\n"
                              : "not clear     the path crosses the singularity loci\n");
  return clear ? kExitSuccess : kExitFailure;
}

/// The cells each row's clearance visits at most along a path of actuators (some 25 ms a row): past
/// it the lower bound is taken, and said.
constexpr long kActuatorPathClearanceWorkLimit = 5'000;

/// --mode's value, 0-based (default the first).
int modeArgument(const std::optional<std::string>& text) {
  if (!text) return 0;
  const double k = parseFiniteNumber(*text, "--mode");
  if (k < 1 || k > 1000 || k != std::floor(k))
    throw InputError("--mode '" + *text + "': must be a whole number from 1");
  return static_cast<int>(k) - 1;
}

/// `loci path` of a path of actuators of a design of another family than the paper's: one
/// assembly mode followed along it (kinematics/assembly_mode_path.hpp).
int reportActuators(const PosePathFile& path, const PathOptions& options, const Parametrisation& c,
                    const Mechanism& m, std::ostream& out) {
  const std::string& name = options.file;
  const std::string family(m.family());
  const std::vector<Quantity> names = m.coordinates(c), actuators = m.actuators();
  if (!m.capabilities().forwardKinematics) {
    std::string header = "t";
    for (const Quantity& q : names) header += "," + q.name;
    throw InputError(name + ": a path of actuators is followed by forward kinematics, which loci " +
                     "has not for the family " + family + "; give the pose's coordinates (" +
                     header + ")");
  }
  // The clearance along the rows, where the pose is an orientation (the paper's and the 3-RRR's).
  const bool clearance = m.positionColumns() == 0 && m.capabilities().clearance;
  if (options.margin && !clearance)
    throw InputError("--margin: a path of a " + family +
                     " design's actuators is checked for its events only (no clearance along it)");
  const double margin = radians(parseFiniteNumber(options.margin.value_or("1"), "--margin"));
  if (margin < 0 || margin > radians(180.0))
    throw InputError("--margin '" + *options.margin + "': must be within 0 to 180 degrees");
  const int mode = modeArgument(options.mode);
  const std::string workingMode = options.workingMode.value_or("");
  std::vector<ActuatorRow> rows;
  for (const PoseRow& r : path.rows) rows.push_back({r.t, r.coordinates});
  // The first row's modes, counted first: a --mode beyond them is the argument's fault.
  int count = 0;
  try {
    count = assemblyModeCount(m, c, rows.front().actuators, workingMode);
  } catch (const std::runtime_error& e) {  // a continuum of poses for its actuators
    throw InputError(name + ": " + e.what());
  }
  const std::string inMode = workingMode.empty() ? "" : " in working mode " + workingMode;
  if (count == 0)
    throw InputError(name + ": no pose of the " + family + " design has the actuators of its " +
                     "first row (t = " + shortest(rows.front().t) + ")" + inMode +
                     ": no assembly mode to follow");
  if (mode >= count)
    throw InputError("--mode " + std::to_string(mode + 1) + ": the first row of " + name + " has " +
                     std::to_string(count) + " assembly mode" + (count == 1 ? "" : "s") + inMode);
  ActuatorPathReport r;
  try {
    r = followAssemblyMode(m, c, rows, mode, workingMode);
  } catch (const std::runtime_error& e) {  // a continuum of poses for a row's actuators
    throw InputError(name + ": " + e.what());
  }
  const PathClearance least =
      clearance ? leastClearanceAlong(m, c, rows, r, kActuatorPathClearanceWorkLimit)
                : PathClearance{};
  const bool clear = r.events.empty() && (!clearance || least.least >= margin);
  const bool hasModes = !m.workingMode().empty();
  const auto kindName = [](AssemblyModeEvent::Kind k) {
    return k == AssemblyModeEvent::Kind::TypeII  ? "type II"
           : k == AssemblyModeEvent::Kind::TypeI ? "type I"
                                                 : "lost";
  };
  if (options.json) {
    nlohmann::json events = nlohmann::json::array();
    for (const AssemblyModeEvent& e : r.events) {
      nlohmann::json entry{{"t", e.t},
                           {"event", kindName(e.kind)},
                           {"coordinates", coordinatesJson(names, e.coordinates)}};
      if (e.kind == AssemblyModeEvent::Kind::TypeI) {
        entry["leg"] = e.leg;
        entry["working_mode"] = e.workingMode;
      }
      events.push_back(entry);
    }
    nlohmann::json j{{"file", name},
                     {"rows", path.rows.size()},
                     {"mechanism", family},
                     {"mode", mode + 1},
                     {"modes_at_start", r.modesAtStart},
                     {"rows_followed", r.coordinates.size()},
                     {"start", coordinatesJson(names, r.coordinates.front())},
                     {"end", coordinatesJson(names, r.coordinates.back())},
                     {"events", events},
                     {"clear", clear}};
    if (m.dof() - m.positionColumns() == 3) j["convention"] = c.name;
    if (hasModes) {
      j["working_mode_at_start"] = r.workingModes.front();
      j["working_mode_at_end"] = r.workingModes.back();
    }
    if (clearance) {
      j["margin_deg"] = degrees(margin);
      j["min_clearance_deg"] = degrees(least.least);
      j["min_clearance_t"] = least.t;
      j["min_clearance_settled"] = least.settled;
    }
    out << jsonText(j) << '\n';
    return clear ? kExitSuccess : kExitFailure;
  }
  std::string columns;
  for (const Quantity& q : actuators) columns += "," + q.name;
  out << "path          " << name << ": " << path.rows.size() << " rows of t" << columns << " ("
      << (actuators.front().unit == Unit::Degree ? "degrees" : "mm") << "), t from "
      << shortest(path.rows.front().t) << " to " << shortest(path.rows.back().t) << "\n";
  out << "mechanism     " << family;
  if (m.dof() - m.positionColumns() == 3) out << ", convention " << c.name << ": " << c.formula;
  out << "\n";
  out << "mode          " << mode + 1 << " of the " << r.modesAtStart
      << " assembly modes at the first row"
      << (workingMode.empty() ? "" : " in working mode " + workingMode)
      << " (as `loci fk` numbers them), followed through " << r.coordinates.size() << " of the "
      << path.rows.size() << " rows\n";
  out << "start         " << poseCoordinatesText(names, r.coordinates.front())
      << (hasModes ? "; working mode " + r.workingModes.front() : "") << "\n";
  out << "end           " << poseCoordinatesText(names, r.coordinates.back())
      << (hasModes ? "; working mode " + r.workingModes.back() : "") << "\n";
  if (clearance)
    out << "clearance     least " << fixed(degrees(least.least), 6)
        << "° at t = " << timeText(least.t)
        << (!r.events.empty() ? " (an event)"
            : least.settled   ? " (over the rows)"
                            : " (over the rows; a lower bound: a search stopped at its work limit)")
        << "\n";
  out << "events        " << r.events.size() << "\n";
  for (const AssemblyModeEvent& e : r.events)
    out << "  t = " << timeText(e.t) << "  "
        << (e.kind == AssemblyModeEvent::Kind::TypeII
                ? std::string("type II: the mode passes a singularity (det D_ω = 0)")
            : e.kind == AssemblyModeEvent::Kind::TypeI
                ? "type I at leg " + std::to_string(e.leg) + " (" + std::string(m.typeIMeaning()) +
                      "); working mode " + e.workingMode + " after"
                : std::string(
                      "the mode is lost: it meets another at a fold and no pose continues it"))
        << "  " << poseCoordinatesText(names, e.coordinates) << "\n";
  out << (clear ? (clearance ? "clear         the mode keeps clear of the singularity loci by the "
                               "margin at every row\n"
                             : "clear         the mode meets no singularity (its clearance along "
                               "the way is not computed for this family)\n")
                : "not clear     the mode meets the singularity loci" +
                      std::string(clearance ? " or comes within the margin\n" : "\n"));
  return clear ? kExitSuccess : kExitFailure;
}

}  // namespace

SubcommandRun pathCommand(CLI::App& command) {
  auto options = std::make_shared<PathOptions>();
  CLI::App* path = &command;
  path->add_option("file", options->file,
                   "The path, a CSV file with a header: t and the pose's coordinates (t,theta1,"
                   "theta2,theta3 as --convention names them; for a design of another family "
                   "its own, t,x,y,phi or t,x,y,z,theta1,theta2,theta3), or t and the actuators "
                   "(t,L1,L2,L3, or t,a1,a2,a3 for every family), along which one assembly mode "
                   "is followed")
      ->required();
  path->add_option("--convention", options->convention,
                   "The coordinates of the path and of the output (default xyz; as for pose)");
  path->add_option("--manipulator", options->manipulatorFile,
                   "Manipulator TOML file (its mechanism family and geometry, mm); default: the "
                   "paper's geometry");
  path->add_option("--margin", options->margin,
                   "Clearance (degrees) below which the path counts as a near miss (default 1)");
  path->add_option("--mode", options->mode,
                   "For a path of actuators (lengths): the assembly mode at the first row to "
                   "follow, as `loci fk` numbers them (default 1: for the paper's family the one "
                   "nearest the identity)");
  path->add_option("--working-mode", options->workingMode,
                   "For a design with working modes (spherical-3rrr): which, +++ … --- (default "
                   "+++); where a path of coordinates leaves its reach is said (type I); for a "
                   "path of actuators, the first row's assembly modes in it, as `loci fk "
                   "--working-mode` numbers them (default: all)");
  path->add_flag("--json", options->json, "Print one JSON object");
  return [options] { return runPath(*options, std::cout); };
}

int runPath(const PathOptions& options, std::ostream& out) {
  const Parametrisation& convention = conventionArgument(options.convention);
  if (options.manipulatorFile) {
    DesignFile design = loadDesignFile(*options.manipulatorFile);
    if (!design.paper) {
      const std::unique_ptr<Mechanism> mode =
          workingModeArgument(std::move(design.mechanism), options.workingMode);
      const Mechanism& m = *mode;
      const std::string family(m.family());
      if (!m.capabilities().paths)
        throw InputError("path: the family " + family + " has no paths yet");
      const PosePathFile path = readPosePathCsv(options.file, m, convention);
      if (path.columns == PathColumns::Actuators)
        return reportActuators(path, options, convention, m, out);
      if (options.mode || options.margin)
        throw InputError(std::string(options.mode && options.margin ? "--mode, --margin"
                                     : options.mode                 ? "--mode"
                                                                    : "--margin") +
                         ": a path of a " + family +
                         " design's coordinates is checked for its crossings of the loci only (no "
                         "clearance along it, no assembly mode to follow" +
                         (m.capabilities().forwardKinematics
                              ? std::string(": those are for a path of its actuators)")
                              : std::string(")")));
      return reportPoses(path, options.file, convention, m, options.json, out);
    }
  }
  refuseWorkingModeOfThePapers(options.workingMode);
  const std::string margin = options.margin.value_or("1");
  const double marginDeg = parseFiniteNumber(margin, "--margin");
  if (marginDeg < 0 || marginDeg > 180)
    throw InputError("--margin '" + margin + "': must be within 0 to 180 degrees");
  int mode = 0;
  if (options.mode) {
    const double k = parseFiniteNumber(*options.mode, "--mode");
    if (k < 1 || k > 8 || k != std::floor(k))
      throw InputError("--mode '" + *options.mode + "': must be a whole number from 1 to 8");
    mode = static_cast<int>(k) - 1;
  }
  const Manipulator manipulator = manipulatorArgument(options.manipulatorFile);
  const PathFile path = readPathCsv(options.file, convention);
  if (path.columns == PathColumns::Coordinates) {
    if (options.mode)
      throw InputError("--mode: only for a path of lengths (t,L1,L2,L3); " + options.file +
                       " has coordinates");
    return reportAngles(path, options.file, convention, manipulator, radians(marginDeg),
                        options.json, out);
  }
  return reportLengths(path, options.file, convention, manipulator, radians(marginDeg), mode,
                       options.json, out);
}

}  // namespace loci
