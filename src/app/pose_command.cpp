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
#include "kinematics/pose.hpp"
#include "kinematics/singularity.hpp"

namespace loci {
namespace {

nlohmann::json poseJson(const PoseAnalysis& p, const Parametrisation& convention,
                        const Manipulator& m) {
  return {
      {"angles_deg", vectorJson(p.anglesDeg)},
      {"convention", convention.name},
      {"lengths", vectorJson(p.lengths)},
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

}  // namespace

SubcommandRun poseCommand(CLI::App& command) {
  auto options = std::make_shared<PoseOptions>();
  CLI::App* pose = &command;
  pose->add_option("angles", options->angles,
                   "The three coordinates in degrees: θ1 θ2 θ3 (r1 r2 r3 for rotvec); or, for "
                   "one pose a line, - (standard input) or a file of lines θ1,θ2,θ3")
      ->required()
      ->expected(1, -1);  // counted by loci, which says how many it wants
  std::string conventionNames;
  for (const Parametrisation& c : parametrisations())
    conventionNames += "\n  " + std::string(c.name) + ": " + std::string(c.formula);
  pose->add_option("--convention", options->convention,
                   "Orientation convention (default xyz):" + conventionNames);
  pose->add_option("--manipulator", options->manipulatorFile,
                   "Manipulator TOML file (base, platform; mm); default: the paper's geometry");
  pose->add_flag("--json", options->json,
                 "Print one JSON object (with - or a file: JSON Lines, one object a line)");
  pose->add_option("--tolerance", options->tolerance,
                   "Dimensionless singularity tolerance (default 1e-6; see docs/poses.md)");
  return [options] {
    runPose(*options, std::cout);
    return kExitSuccess;
  };
}

void runPose(const PoseOptions& options, std::ostream& out) {
  const Parametrisation& convention = conventionArgument(options.convention);
  if (!std::isfinite(options.tolerance) || options.tolerance < 0)
    throw InputError("--tolerance: must be a finite number ≥ 0");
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
