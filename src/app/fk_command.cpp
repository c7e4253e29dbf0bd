/// @file fk_command.cpp
#include "app/fk_command.hpp"

#include <CLI/CLI.hpp>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/arguments.hpp"
#include "app/cli.hpp"
#include "app/json_output.hpp"
#include "app/pose_stream.hpp"
#include "app/subcommand.hpp"
#include "app/text_output.hpp"
#include "io/input_error.hpp"
#include "io/manipulator_file.hpp"
#include "kinematics/clearance.hpp"
#include "kinematics/forward_position.hpp"
#include "kinematics/mechanism.hpp"
#include "kinematics/mechanism_clearance.hpp"
#include "kinematics/pose.hpp"

namespace loci {
namespace {

void printHuman(std::ostream& out, const Vec3& lengths, const std::vector<FkMode>& modes,
                const Parametrisation& c) {
  out << "lengths       L = (" << fixed(lengths[0], 4) << ", " << fixed(lengths[1], 4) << ", "
      << fixed(lengths[2], 4) << ") mm: ";
  if (modes.empty()) {
    out << "no orientation has these lengths (0 assembly modes)\n";
    return;
  }
  out << modes.size() << " assembly mode" << (modes.size() == 1 ? "" : "s")
      << ", nearest the identity first; convention " << c.name << ": " << c.formula << "\n";
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const PoseAnalysis& p = modes[k].pose;
    out << "mode " << k + 1 << "        " << rotationCoordinatesText(c, p.anglesDeg)
        << "; quaternion " << quaternionText(modes[k].mode.rotation) << "; det D_ω "
        << scientific(p.detDOmega) << " mm⁶; singularity " << toString(p.singularity)
        << "; condition " << conditionText(p.conditionNumber) << "; clearance "
        << clearanceText(modes[k].clearance)
        << (modes[k].mode.merged ? "; two modes meet here" : "") << "\n";
  }
}

/// The families whose designs have forward kinematics: "spherical-3ups", "planar-3rpr".
std::string familiesWithForwardKinematics() {
  std::string names;
  for (const MechanismFamily& f : mechanismFamilies())
    if (f.capabilities.forwardKinematics)
      names += (names.empty() ? "" : ", ") + std::string(f.name);
  return names;
}

/// The cells each mode's clearance visits at most in `loci fk` (a tenth of a second): past it
/// the lower bound is said, and `loci clearance` searches further.
constexpr long kFkClearanceWorkLimit = 20'000;

/// `loci fk` of a design of another family than the paper's: its every assembly mode, in its
/// own coordinates; for a family with working modes, each mode's (the one in which the pose has
/// these actuators), or only those of --working-mode.
void runMechanismFk(const FkOptions& options, const Mechanism& m, const Parametrisation& c,
                    std::ostream& out) {
  if (!m.capabilities().forwardKinematics)
    throw InputError("fk: loci has no forward kinematics for the family " +
                     std::string(m.family()) +
                     "; the families that have it: " + familiesWithForwardKinematics());
  if (options.lengths.size() == 1 && !parseNumberArgument(options.lengths[0]))
    throw InputError("fk: actuators from " + options.lengths[0] + " take the paper's family " +
                     "(spherical-3ups) only so far; give a " + std::string(m.family()) +
                     " design's actuators");
  const std::vector<Quantity> actuators = m.actuators();
  const bool lengthsOnly = actuators[0].unit == Unit::Millimetre;
  const std::string what = lengthsOnly ? "lengths (mm)" : "actuator angles (degrees)";
  if (options.lengths.size() != actuators.size())
    throw InputError("fk: a " + std::string(m.family()) + " design takes " +
                     std::to_string(actuators.size()) + " " + what + ", got " +
                     std::to_string(options.lengths.size()));
  PoseVector values(static_cast<Eigen::Index>(actuators.size()));
  for (std::size_t i = 0; i < actuators.size(); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    const std::string name = (lengthsOnly ? "length " : "actuator ") + actuators[i].name;
    values[k] = parseFiniteNumber(options.lengths[i], name);
    if (actuators[i].unit == Unit::Millimetre && !(values[k] > 0))
      throw InputError(name + ": must be > 0 mm, got " + options.lengths[i]);
  }
  const bool hasModes = !m.workingMode().empty();
  const std::vector<Quantity> names = m.coordinates(c);
  nlohmann::json list = nlohmann::json::array();
  std::string text;
  std::vector<PoseVector> modes;
  try {
    modes = m.assemblyModes(c, values);
  } catch (const std::runtime_error& e) {  // a continuum of poses for these actuators
    throw InputError("fk: " + std::string(e.what()));
  }
  int shown = 0;
  for (const PoseVector& mode : modes) {
    // The working mode the pose is in with these actuators, and the pose analysed in it.
    const Pose pose = m.poseOf(c, mode).pose;
    // --working-mode: the poses that have these actuators in that mode (on its boundary, or with
    // a free leg, another mode may have them too); else the first mode that does.
    const std::optional<std::string> workingMode =
        hasModes && options.workingMode
            ? (hasActuators(*m.inWorkingMode(*options.workingMode), pose, values, 1e-6)
                   ? options.workingMode
                   : std::nullopt)
            : workingModeWith(m, pose, values, 1e-6);
    if (hasModes && options.workingMode && !workingMode) continue;
    const std::unique_ptr<Mechanism> inMode =
        hasModes && workingMode ? m.inWorkingMode(*workingMode) : nullptr;
    const Mechanism& design = inMode ? *inMode : m;
    const MechanismPoseAnalysis a = analyseMechanismPose(design, c, mode);
    nlohmann::json coordinates = nlohmann::json::object();
    std::string poseText;
    for (std::size_t j = 0; j < names.size(); ++j) {
      const double value = mode[static_cast<Eigen::Index>(j)];
      coordinates[names[j].name] = value;
      poseText += (j == 0 ? "" : ", ") + names[j].label + " = " + fixed(value, 6) +
                  (names[j].unit == Unit::Degree ? "°" : " mm");
    }
    // Over the legs that are not free (a free leg's angle, NaN, is any).
    double residual = 0;
    std::string freeLegs;
    for (Eigen::Index i = 0; i < values.size(); ++i) {
      const double gap = a.kinematics.actuators[i] - values[i];
      if (std::isnan(gap)) {
        freeLegs += (freeLegs.empty() ? "" : ", ") + std::to_string(i + 1);
        continue;
      }
      residual = std::max(residual, std::abs(lengthsOnly ? gap : std::remainder(gap, 360.0)));
    }
    nlohmann::json entry{{"coordinates", coordinates},
                         {lengthsOnly ? "residual_mm" : "residual_deg", numberJson(residual)},
                         {"det_D_omega", numberJson(a.kinematics.detDOmega)},
                         {"det_D_omega_normalised", numberJson(a.normalised)},
                         {"singularity", toString(a.singularity)},
                         {"condition_number", numberJson(a.conditionNumber)}};
    if (hasModes) {
      entry["working_mode"] = workingMode ? nlohmann::json(*workingMode) : nullptr;
      entry["det_C"] = numberJson(a.kinematics.detC);
      entry["quaternion"] = quaternionJson(pose.rotation);
    }
    // The clearance within the orientations, for a pose that is an orientation, in the working
    // mode it is in (its reach's boundary singular too).
    std::string clearanceWords;
    if (design.capabilities().clearance && design.positionColumns() == 0 &&
        (!hasModes || workingMode)) {
      const PoseClearance clearance =
          poseClearance(design, c, mode, ClearanceWithin::Orientation, 1e-9, kFkClearanceWorkLimit);
      const bool found = clearance.outcome == PoseClearance::Outcome::Found;
      entry["clearance_deg"] = found ? nlohmann::json(degrees(clearance.distance)) : nullptr;
      entry["clearance_lower_bound_deg"] = degrees(clearance.lowerBound);
      entry["clearance_settled"] = clearance.settled;
      clearanceWords =
          "; clearance " +
          (found ? fixed(degrees(clearance.distance), 6) + "°" : std::string("none")) +
          (clearance.settled ? ""
                             : " (unsettled: at least " + fixed(degrees(clearance.lowerBound), 6) +
                                   "°; loci clearance searches on)");
    }
    list.push_back(entry);
    ++shown;
    text +=
        "mode " + std::to_string(shown) + "        " + poseText +
        (hasModes ? "; working mode " + workingMode.value_or("none that gives these angles back") +
                        (freeLegs.empty() ? ""
                         : freeLegs.size() == 1
                             ? " (leg " + freeLegs +
                                   " free: its axes in line, any angle holds the platform)"
                             : " (legs " + freeLegs +
                                   " free: their axes in line, any angles hold the platform)") +
                        "; det C " + scientific(a.kinematics.detC)
                  : "") +
        "; det D_ω " +
        (std::isnan(a.kinematics.detDOmega) ? std::string("undetermined")
                                            : scientific(a.kinematics.detDOmega)) +
        "; singularity " + std::string(toString(a.singularity)) + "; condition " +
        conditionText(a.conditionNumber) + clearanceWords + "\n";
  }
  if (options.json) {
    nlohmann::json typed = nlohmann::json::array();
    for (Eigen::Index i = 0; i < values.size(); ++i) typed.push_back(values[i]);
    nlohmann::json j{{"mechanism", m.family()}, {"actuators", typed}, {"modes", list}};
    if (lengthsOnly) j["lengths"] = typed;
    if (hasModes && options.workingMode) j["working_mode"] = *options.workingMode;
    out << jsonText(j) << '\n';
    return;
  }
  std::string typed;
  for (Eigen::Index i = 0; i < values.size(); ++i)
    typed += (i == 0 ? "" : ", ") + fixed(values[i], 4) + (lengthsOnly ? "" : "°");
  out << (lengthsOnly ? "lengths       L = (" + typed + ") mm: "
                      : "actuators     a = (" + typed + "): ");
  if (shown == 0) {
    out << "no pose has these " << (lengthsOnly ? "lengths" : "actuator angles")
        << (options.workingMode ? " in working mode " + *options.workingMode : "")
        << " (0 assembly modes)\n";
    return;
  }
  out << shown << " assembly mode" << (shown == 1 ? "" : "s") << " of the " << m.family()
      << " design" << (options.workingMode ? " in working mode " + *options.workingMode : "")
      << ", the least turned first\n"
      << text;
}

}  // namespace

nlohmann::json modesJson(const Vec3& lengths, const std::vector<FkMode>& modes,
                         const Parametrisation& c) {
  nlohmann::json list = nlohmann::json::array();
  for (const FkMode& m : modes)
    list.push_back({
        {"angles_deg", vectorJson(m.pose.anglesDeg)},
        {"quaternion", quaternionJson(m.mode.rotation)},
        {"rotation", matrixJson(m.mode.rotation)},
        {"residual_mm", m.mode.residual},
        {"det_D_omega", m.pose.detDOmega},
        {"singularity", toString(m.pose.singularity)},
        {"condition_number", numberJson(m.pose.conditionNumber)},
        {"clearance_deg", clearanceJson(m.clearance)},
        {"merged", m.mode.merged},
    });
  return {{"lengths", vectorJson(lengths)}, {"convention", c.name}, {"modes", list}};
}

std::vector<FkMode> analyseModes(const Manipulator& m, const Parametrisation& c,
                                 const Vec3& lengths) {
  std::vector<AssemblyMode> found;
  try {
    found = forwardPosition(m, lengths);
  } catch (const std::runtime_error& e) {  // a design (or lengths) of no isolated modes
    throw InputError("fk: " + std::string(e.what()));
  }
  std::vector<FkMode> modes;
  for (const AssemblyMode& mode : found)
    modes.push_back({mode, analysePose(m, c, c.coordinatesInRangeDeg(mode.rotation)),
                     singularityClearance(m, mode.rotation)});
  return modes;
}

SubcommandRun fkCommand(CLI::App& command) {
  auto options = std::make_shared<FkOptions>();
  CLI::App* fk = &command;
  fk->add_option("lengths", options->lengths,
                 "The actuators' values: the three lengths in mm, L1 L2 L3, or, for lengths a "
                 "line, - (standard input) or a file of lines L1,L2,L3; for a design of another "
                 "family (--manipulator) its own: lengths (mm), or a1 a2 a3 in degrees "
                 "(spherical-3rrr)")
      ->required()
      ->expected(1, -1);  // counted by loci, which says how many it wants
  fk->add_option("--convention", options->convention,
                 "The coordinates the modes are given in (default xyz; as for pose)");
  fk->add_option("--manipulator", options->manipulatorFile,
                 "Manipulator TOML file (its mechanism family and geometry, mm); default: the "
                 "paper's geometry. A planar-3rpr design gives its modes as x y phi");
  fk->add_flag("--json", options->json,
               "Print one JSON object (with - or a file: JSON Lines, one object a line)");
  fk->add_option("--working-mode", options->workingMode,
                 "Only the assembly modes in this working mode (spherical-3rrr: +++ … ---)");
  return [options] {
    runFk(*options, std::cout);
    return kExitSuccess;
  };
}

void runFk(const FkOptions& options, std::ostream& out) {
  if (options.manipulatorFile) {
    DesignFile design = loadDesignFile(*options.manipulatorFile);
    // The modes of every working mode are found; this checks the one --working-mode names.
    design.mechanism = workingModeArgument(std::move(design.mechanism), options.workingMode);
    if (!design.paper) {
      runMechanismFk(options, *design.mechanism, conventionArgument(options.convention), out);
      return;
    }
  }
  if (!options.manipulatorFile)  // the paper's design: one working mode
    refuseWorkingModeOfThePapers(options.workingMode);
  if (options.lengths.size() == 1 && !parseNumberArgument(options.lengths[0])) {
    const Parametrisation& convention = conventionArgument(options.convention);
    streamForwardPositions({options.lengths[0], options.json},
                           manipulatorArgument(options.manipulatorFile), convention, out);
    return;
  }
  if (options.lengths.size() != 3)
    throw InputError("fk: expected three lengths, L1 L2 L3 (mm), got " +
                     std::to_string(options.lengths.size()));
  Vec3 lengths;
  for (int i = 0; i < 3; ++i) {
    lengths[i] = parseFiniteNumber(options.lengths[i], "length L" + std::to_string(i + 1));
    if (!(lengths[i] > 0))
      throw InputError("length L" + std::to_string(i + 1) + ": must be > 0 mm, got " +
                       options.lengths[i]);
  }
  const Parametrisation& convention = conventionArgument(options.convention);
  const Manipulator manipulator = manipulatorArgument(options.manipulatorFile);

  const std::vector<FkMode> modes = analyseModes(manipulator, convention, lengths);
  if (options.json)
    out << jsonText(modesJson(lengths, modes, convention)) << '\n';
  else
    printHuman(out, lengths, modes, convention);
}

}  // namespace loci
