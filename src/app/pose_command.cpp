/// @file pose_command.cpp
#include "app/pose_command.hpp"

#include <CLI/CLI.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/arguments.hpp"
#include "app/cli.hpp"
#include "app/json_output.hpp"
#include "app/pose_stream.hpp"
#include "app/subcommand.hpp"
#include "app/text_output.hpp"
#include "io/input_error.hpp"
#include "io/manipulator_file.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/mechanism.hpp"
#include "kinematics/pose.hpp"
#include "kinematics/singularity.hpp"

namespace loci {
namespace {

nlohmann::json poseJson(const PoseAnalysis& p, const Parametrisation& convention,
                        const Manipulator& m) {
  std::vector<Quantity> names;
  for (const Coordinate& k : convention.coordinates)
    names.push_back({std::string(k.key), std::string(k.label), Unit::Degree});
  return {
      {"mechanism", "spherical-3ups"},
      {"coordinates", coordinatesJson(names, p.anglesDeg)},
      {"angles_deg", vectorJson(p.anglesDeg)},
      {"convention", convention.name},
      {"lengths", vectorJson(p.lengths)},
      {"actuators", vectorJson(p.lengths)},
      {"C", matrixJson(p.c)},
      {"D", matrixJson(p.d)},
      {"det_C", p.detC},
      {"det_D", p.detD},
      {"D_omega", matrixJson(p.dOmega)},
      {"det_D_omega", p.detDOmega},
      {"det_D_omega_normalised", normalizedDetDOmega(m, p.detDOmega)},
      {"E", matrixJson(p.e)},
      {"det_E", p.detE},
      {"rotation", matrixJson(p.orientation.rotation)},
      {"quaternion", quaternionJson(p.orientation.rotation)},
      {"condition_number", numberJson(p.conditionNumber)},
      {"singularity", toString(p.singularity)},
      {"representation_singular", p.representationSingular},
  };
}

void printMatrix(std::ostream& out, const char* name, const Mat3& m) {
  for (int i = 0; i < 3; ++i) {
    out << (i == 0 ? name : "        ");
    for (int j = 0; j < 3; ++j) {
      const std::string number = scientific(m(i, j));
      out << std::string(15 - std::min<std::size_t>(number.size(), 14), ' ') << number;
    }
    out << '\n';
  }
}

void printHuman(std::ostream& out, const PoseAnalysis& p, const Parametrisation& convention,
                const Manipulator& m) {
  out << "pose          " << coordinatesText(convention, p.anglesDeg) << ", convention "
      << convention.name << ": " << convention.formula << "\n";
  out << "quaternion    (w, x, y, z) = " << quaternionText(p.orientation.rotation) << "\n";
  out << "lengths       L = (" << fixed(p.lengths[0], 4) << ", " << fixed(p.lengths[1], 4) << ", "
      << fixed(p.lengths[2], 4) << ") mm\n";
  out << "det C         " << scientific(p.detC) << " mm³\n";
  out << "det D         " << scientific(p.detD) << " mm⁶\n";
  out << "det D_ω       " << scientific(p.detDOmega) << " mm⁶  (det D = det E · det D_ω, "
      << "det E = " << fixed(p.detE, 6) << ")\n";
  out << "normalised    " << fixed(normalizedDetDOmega(m, p.detDOmega), 6)
      << "  (det D_ω / Π 2|Aᵢ||Bᵢ|, within [−1, 1])\n";
  out << "condition     " << conditionText(p.conditionNumber) << "  (of J = C⁻¹ D_ω)\n";
  out << "singularity   " << toString(p.singularity)
      << (p.representationSingular ? "; the angles are singular here (det E = 0)" : "") << "\n";
  printMatrix(out, "C       ", p.c);
  printMatrix(out, "D       ", p.d);
  printMatrix(out, "D_ω     ", p.dOmega);
}

nlohmann::json matrixJson(const SquareMatrix& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

void printMatrix(std::ostream& out, const char* name, const SquareMatrix& m) {
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    out << (i == 0 ? name : "        ");
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      const std::string number = scientific(m(i, j));
      out << std::string(15 - std::min<std::size_t>(number.size(), 14), ' ') << number;
    }
    out << '\n';
  }
}

/// Whether the pose's angles are a parametrisation's (--convention applies): every family with
/// three turning coordinates, the planar ones' single φ being their own.
bool anglesByConvention(const Mechanism& m) {
  return m.dof() - m.positionColumns() == 3;
}

/// "legs 1 and 3": the legs whose actuators are NaN (those that cannot reach the pose, or, where
/// it is reached, those free at it).
std::string legsOutOfReach(const PoseKinematics& k) {
  std::vector<std::string> legs;
  for (Eigen::Index i = 0; i < k.actuators.size(); ++i)
    if (std::isnan(k.actuators[i])) legs.push_back(std::to_string(i + 1));
  std::string text = legs.size() == 1 ? "leg " : "legs ";
  for (std::size_t n = 0; n < legs.size(); ++n)
    text += (n == 0 ? "" : n + 1 == legs.size() ? " and " : ", ") + legs[n];
  return text;
}

/// "a1 =  -90.471511°  a2 = …": the actuators by name, each in a column of its own.
std::string actuatorsText(const std::vector<Quantity>& names, const PoseVector& values) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    double value = values[static_cast<Eigen::Index>(i)];
    if (std::abs(value) < 5e-7) value = 0;  // never "-0.000000"
    char column[64];
    if (std::isnan(value))  // a free leg's: any angle holds the platform
      std::snprintf(column, sizeof column, "%s%s = %12s", i == 0 ? "" : "  ", names[i].name.c_str(),
                    "free");
    else
      std::snprintf(column, sizeof column, "%s%s = %11.6f%s", i == 0 ? "" : "  ",
                    names[i].name.c_str(), value, names[i].unit == Unit::Degree ? "°" : " mm");
    text += column;
  }
  return text;
}

/// " mm³", or "" for a dimensionless quantity.
std::string unitSuffix(std::string_view unit) {
  return unit.empty() ? "" : " " + std::string(unit);
}

/// The text `loci pose` prints of one pose's kinematics, or where the working mode cannot reach
/// it, that it cannot.
void printMechanismKinematics(std::ostream& out, const MechanismPoseAnalysis& a,
                              const Mechanism& m) {
  const PoseKinematics& k = a.kinematics;
  if (!k.reachable) {
    out << "reach         out of reach: " << legsOutOfReach(k)
        << " cannot close (the angle from u_i to v_i is beyond what the arcs alpha1_i and "
           "alpha2 span); no working mode reaches this pose\n";
    return;
  }
  const std::vector<Quantity> actuators = m.actuators();
  if (actuators[0].unit == Unit::Millimetre) {
    std::string lengths;
    for (Eigen::Index i = 0; i < k.actuators.size(); ++i)
      lengths += (i == 0 ? "" : ", ") + fixed(k.actuators[i], 4);
    out << "lengths       L = (" << lengths << ") mm\n";
  } else {
    out << "actuators     " << actuatorsText(actuators, k.actuators) << "\n";
  }
  out << "det C         " << scientific(k.detC) << unitSuffix(m.detCUnit()) << "\n";
  if (std::isnan(k.detDOmega)) {  // a free leg: D_ω depends on its angle
    out << "det D_ω       undetermined: the actuator of " << legsOutOfReach(k)
        << " is free here (its axes u_i and v_i in line: any angle holds the platform, type I), "
           "and D_ω depends on its angle\n";
    out << "singularity   " << toString(a.singularity) << "\n";
    printMatrix(out, "C       ", k.c);
    return;
  }
  out << "det D_ω       " << scientific(k.detDOmega) << unitSuffix(m.detDOmegaUnit()) << "\n";
  out << "normalised    " << fixed(a.normalised, 6) << "  (det D_ω over Hadamard's bound";
  if (m.positionColumns() > 0)
    out << ", its position columns × ℓ = " << fixed(m.characteristicLength(), 4) << " mm";
  out << "; within [−1, 1])\n";
  out << "condition     " << conditionText(a.conditionNumber) << "  (of J = C⁻¹ D_ω"
      << (m.positionColumns() > 0 ? ", its position columns × ℓ)" : ")") << "\n";
  out << "singularity   " << toString(a.singularity)
      << (a.representationSingular ? "; the angles are singular here (det E = 0)" : "") << "\n";
  printMatrix(out, "C       ", k.c);
  printMatrix(out, "D_ω     ", k.dOmega);
}

void printMechanismPose(std::ostream& out, const MechanismPoseAnalysis& a, const Mechanism& m,
                        const Parametrisation& convention) {
  out << "pose          " << poseCoordinatesText(m.coordinates(convention), a.coordinates) << "\n";
  out << "mechanism     " << m.family();
  if (anglesByConvention(m))
    out << ", convention " << convention.name << ": " << convention.formula;
  out << "\n";
  if (!m.workingMode().empty())
    out << "working mode  " << m.workingMode()
        << "  (character i for leg i: + where (u_i × w_i) · v_i > 0)\n";
  printMechanismKinematics(out, a, m);
}

/// `--all-modes`: the actuators and determinants of the pose in each working mode, one a line.
void printWorkingModes(std::ostream& out, const std::vector<MechanismPoseAnalysis>& modes,
                       const std::vector<std::string>& names, const Mechanism& m) {
  out << "working modes (actuators in degrees; det C, det D_ω; singularity)\n";
  const std::vector<Quantity> actuators = m.actuators();
  for (std::size_t n = 0; n < modes.size(); ++n) {
    const PoseKinematics& k = modes[n].kinematics;
    out << "  " << names[n] << "  ";
    if (!k.reachable) {
      out << "out of reach: " << legsOutOfReach(k) << "\n";
      continue;
    }
    char numbers[96];
    // det D_ω is NaN where a leg is free (its angle, on which D_ω depends, undetermined).
    std::snprintf(numbers, sizeof numbers, "%14s %14s  ", scientific(k.detC).c_str(),
                  std::isnan(k.detDOmega) ? "undetermined" : scientific(k.detDOmega).c_str());
    out << actuatorsText(actuators, k.actuators) << "  " << numbers
        << toString(modes[n].singularity) << "\n";
  }
}

}  // namespace

nlohmann::json mechanismPoseJson(const MechanismPoseAnalysis& a, const Mechanism& m,
                                 const Parametrisation& convention) {
  const PoseKinematics& k = a.kinematics;
  nlohmann::json j{
      {"mechanism", m.family()},
      {"coordinates", coordinatesJson(m.coordinates(convention), a.coordinates)},
      {"position", vectorJson(a.pose.pose.position)},
      {"reachable", k.reachable},
      {"characteristic_length", m.characteristicLength()},
      {"E", matrixJson(a.pose.e)},
      {"det_E", a.detE},
      {"rotation", matrixJson(a.pose.pose.rotation)},
      {"quaternion", quaternionJson(a.pose.pose.rotation)},
      {"representation_singular", a.representationSingular},
  };
  // Out of reach: the kinematic quantities are null, never NaN; an actuator that does reach
  // keeps its value.
  const auto orNull = [&](const nlohmann::json& value) {
    return k.reachable ? value : nlohmann::json(nullptr);
  };
  nlohmann::json actuators = nlohmann::json::array();
  for (Eigen::Index i = 0; i < k.actuators.size(); ++i)
    actuators.push_back(numberJson(k.actuators[i]));
  j["actuators"] = actuators;
  if (m.actuators()[0].unit == Unit::Millimetre) j["lengths"] = actuators;
  j["C"] = orNull(matrixJson(k.c));
  j["det_C"] = numberJson(k.detC);
  j["D_omega"] = orNull(matrixJson(k.dOmega));
  j["det_D_omega"] = numberJson(k.detDOmega);
  j["det_D_omega_normalised"] = numberJson(a.normalised);
  j["det_D"] = numberJson(a.detD);
  j["condition_number"] = orNull(numberJson(a.conditionNumber));
  j["singularity"] = orNull(std::string(toString(a.singularity)));
  if (!m.workingMode().empty()) j["working_mode"] = m.workingMode();
  if (anglesByConvention(m)) j["convention"] = convention.name;  // the angles' convention
  return j;
}

nlohmann::json workingModesJson(const std::vector<MechanismPoseAnalysis>& modes, const Mechanism& m,
                                const Parametrisation& convention) {
  nlohmann::json list = nlohmann::json::array();
  const std::vector<std::string> names = workingModesOf(m);
  for (std::size_t n = 0; n < modes.size(); ++n) {
    const nlohmann::json all = mechanismPoseJson(modes[n], m, convention);
    nlohmann::json mode{{"working_mode", names[n]}};
    for (const char* key : {"reachable", "actuators", "det_C", "det_D_omega",
                            "det_D_omega_normalised", "condition_number", "singularity"})
      mode[key] = all[key];
    list.push_back(mode);
  }
  return list;
}

namespace {

/// The pose in every working mode of `m`'s design, in workingModesOf's order.
std::vector<MechanismPoseAnalysis> analyseEveryWorkingMode(const Mechanism& m,
                                                           const Parametrisation& convention,
                                                           const PoseVector& q,
                                                           const SingularityTolerance& tolerance) {
  std::vector<MechanismPoseAnalysis> modes;
  for (const std::string& mode : workingModesOf(m))
    modes.push_back(analyseMechanismPose(*m.inWorkingMode(mode), convention, q, tolerance));
  return modes;
}

}  // namespace

SubcommandRun poseCommand(CLI::App& command) {
  auto options = std::make_shared<PoseOptions>();
  CLI::App* pose = &command;
  pose->add_option("angles", options->angles,
                   "The pose's coordinates: for the paper's family three angles in degrees, "
                   "θ1 θ2 θ3 (r1 r2 r3 for rotvec), or, for one pose a line, - (standard input) "
                   "or a file of lines θ1,θ2,θ3; for a design of another family (--manipulator) "
                   "its own, in mm and degrees: x y phi (planar-3rpr), x y z and --convention's "
                   "three angles (gough-stewart); - or a file of such lines too")
      ->required()
      ->expected(1, -1);  // counted by loci, which says how many it wants
  std::string conventionNames;
  for (const Parametrisation& c : parametrisations())
    conventionNames += "\n  " + std::string(c.name) + ": " + std::string(c.formula);
  pose->add_option("--convention", options->convention,
                   "Orientation convention (default xyz):" + conventionNames);
  pose->add_option("--manipulator", options->manipulatorFile,
                   "Manipulator TOML file (its mechanism family and geometry, mm); default: the "
                   "paper's geometry");
  pose->add_flag("--json", options->json,
                 "Print one JSON object (with - or a file: JSON Lines, one object a line)");
  pose->add_option("--tolerance", options->tolerance,
                   "Dimensionless singularity tolerance (default 1e-6; see docs/poses.md)");
  pose->add_option("--working-mode", options->workingMode,
                   "The design's working mode, one character a leg, + or - (spherical-3rrr: + "
                   "where (u_i x w_i) . v_i > 0; default +++)");
  pose->add_flag("--all-modes", options->allModes,
                 "Also give the pose in every working mode (+++, ++-, ..., ---): its actuators, "
                 "determinants and singularity");
  return [options] {
    runPose(*options, std::cout);
    return kExitSuccess;
  };
}

namespace {

/// The design in --working-mode's mode; InputError where the family has one and --working-mode
/// or --all-modes asks for more.
std::unique_ptr<Mechanism> workingModesArgument(std::unique_ptr<Mechanism> m,
                                                const PoseOptions& options) {
  m = workingModeArgument(std::move(m), options.workingMode);
  if (options.allModes && m->workingMode().empty())
    throw InputError("--all-modes: a " + std::string(m->family()) +
                     " design has one working mode (each leg's inverse kinematics has one "
                     "solution)");
  return m;
}

}  // namespace

void runPose(const PoseOptions& options, std::ostream& out) {
  const Parametrisation& convention = conventionArgument(options.convention);
  if (!std::isfinite(options.tolerance) || options.tolerance < 0)
    throw InputError("--tolerance: must be a finite number ≥ 0");
  const SingularityTolerance tolerance{.length = options.tolerance,
                                       .determinant = options.tolerance};
  if (!options.manipulatorFile)  // the paper's design: one working mode
    workingModesArgument(findMechanismFamily("spherical-3ups")->makeDefault(), options);
  // A design of another family than the paper's: its own coordinates.
  if (options.manipulatorFile) {
    DesignFile design = loadDesignFile(*options.manipulatorFile);
    design.mechanism = workingModesArgument(std::move(design.mechanism), options);
    if (!design.paper) {
      if (const auto why = design.mechanism->architecturalSingularity())
        std::cerr << "loci: warning: " << *options.manipulatorFile << ": " << *why << "\n";
      if (options.angles.size() == 1 && !parseNumberArgument(options.angles[0])) {
        streamMechanismPoses({options.angles[0], options.json, options.allModes}, *design.mechanism,
                             convention, tolerance, out);
        return;
      }
      const Mechanism& m = *design.mechanism;
      const PoseVector q = mechanismCoordinatesArgument(options.angles, m, convention, "pose");
      const MechanismPoseAnalysis a = analyseMechanismPose(m, convention, q, tolerance);
      const std::vector<MechanismPoseAnalysis> modes =
          options.allModes ? analyseEveryWorkingMode(m, convention, q, tolerance)
                           : std::vector<MechanismPoseAnalysis>{};
      if (options.json) {
        nlohmann::json j = mechanismPoseJson(a, m, convention);
        if (options.allModes) j["working_modes"] = workingModesJson(modes, m, convention);
        out << jsonText(j) << '\n';
      } else {
        printMechanismPose(out, a, m, convention);
        if (options.allModes) printWorkingModes(out, modes, workingModesOf(m), m);
      }
      return;
    }
  }
  if (options.angles.size() == 1 && !parseNumberArgument(options.angles[0])) {
    const Manipulator manipulator = manipulatorArgument(options.manipulatorFile);
    streamPoses({options.angles[0], options.json}, manipulator, convention,
                {.length = options.tolerance, .determinant = options.tolerance}, out);
    return;
  }
  const Vec3 angles = coordinatesArgument(options.angles, convention, "pose");
  const Manipulator manipulator = manipulatorArgument(options.manipulatorFile);

  const PoseAnalysis p =
      analysePose(manipulator, convention, angles,
                  {.length = options.tolerance, .determinant = options.tolerance});
  if (options.json)
    out << jsonText(poseJson(p, convention, manipulator)) << '\n';
  else
    printHuman(out, p, convention, manipulator);
}

}  // namespace loci
