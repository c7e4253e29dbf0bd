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
#include "kinematics/clearance.hpp"
#include "kinematics/forward_position.hpp"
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
                 "The three actuator lengths in mm: L1 L2 L3; or, for lengths a line, - "
                 "(standard input) or a file of lines L1,L2,L3")
      ->required()
      ->expected(1, -1);  // counted by loci, which says how many it wants
  fk->add_option("--convention", options->convention,
                 "The coordinates the modes are given in (default xyz; as for pose)");
  fk->add_option("--manipulator", options->manipulatorFile,
                 "Manipulator TOML file (base, platform; mm); default: the paper's geometry");
  fk->add_flag("--json", options->json,
               "Print one JSON object (with - or a file: JSON Lines, one object a line)");
  return [options] {
    runFk(*options, std::cout);
    return kExitSuccess;
  };
}

void runFk(const FkOptions& options, std::ostream& out) {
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
