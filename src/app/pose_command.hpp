/// @file pose_command.hpp
/// @brief `loci pose θ1 θ2 θ3`: the kinematics of one pose, for people or as JSON; `loci pose -`
/// (or a file): of one pose a line (pose_stream.hpp).
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kinematics/mechanism.hpp"

namespace loci {

struct PoseOptions {
  std::vector<std::string> angles;  ///< θ1 θ2 θ3 in degrees, as typed; or one input: - or a file
  std::string convention = "xyz";
  std::optional<std::string> manipulatorFile;
  bool json = false;
  double tolerance = 1e-6;
  std::optional<std::string> workingMode;  ///< --working-mode: "+-+"
  bool allModes = false;                   ///< --all-modes
};

/// Runs it; throws InputError for bad input.
void runPose(const PoseOptions& options, std::ostream& out);

/// `loci pose --json` of a pose of a design of any family but the paper's: `mechanism`,
/// `coordinates`, `actuators` (in their units) and the paper's keys where they apply; out of the
/// working mode's reach (`reachable` false) the kinematic quantities are null.
nlohmann::json mechanismPoseJson(const MechanismPoseAnalysis& a, const Mechanism& m,
                                 const Parametrisation& convention);

/// `--all-modes`: the pose in each working mode (`modes`, in workingModesOf's order) as a JSON
/// array of {working_mode, reachable, actuators, det_C, det_D_omega, det_D_omega_normalised,
/// condition_number, singularity}.
nlohmann::json workingModesJson(const std::vector<MechanismPoseAnalysis>& modes, const Mechanism& m,
                                const Parametrisation& convention);

}  // namespace loci
