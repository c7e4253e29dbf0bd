/// @file fk_command.hpp
/// @brief `loci fk L1 L2 L3`: every assembly mode of the given actuator lengths, for people or
/// as JSON.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "kinematics/clearance.hpp"
#include "kinematics/forward_position.hpp"
#include "kinematics/pose.hpp"

namespace loci {

struct FkOptions {
  std::vector<std::string> lengths;  ///< L1 L2 L3 in mm, as typed
  std::string convention = "xyz";
  std::optional<std::string> manipulatorFile;
  bool json = false;
  std::optional<std::string> workingMode;  ///< --working-mode: only the modes in it
};

/// One assembly mode, analysed at its coordinates in the convention, with its clearance.
struct FkMode {
  AssemblyMode mode;
  PoseAnalysis pose;
  Clearance clearance;
};

/// Every mode of `lengths`; InputError for a degenerate system (a continuum of orientations).
std::vector<FkMode> analyseModes(const Manipulator& m, const Parametrisation& c,
                                 const Vec3& lengths);

/// The object `loci fk --json` prints.
nlohmann::json modesJson(const Vec3& lengths, const std::vector<FkMode>& modes,
                         const Parametrisation& c);

/// Runs it; throws InputError for bad input.
void runFk(const FkOptions& options, std::ostream& out);

}  // namespace loci
