/// @file clearance_command.hpp
/// @brief `loci clearance θ1 θ2 θ3`: the geodesic angle from a pose to the nearest singular
/// orientation, and that orientation, for people or as JSON.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace loci {

struct ClearanceCommandOptions {
  std::vector<std::string> angles;  ///< θ1 θ2 θ3 (or r1 r2 r3) in degrees, as typed
  std::string convention = "xyz";
  std::optional<std::string> manipulatorFile;
  bool json = false;
};

/// Runs it; throws InputError for bad input.
void runClearance(const ClearanceCommandOptions& options, std::ostream& out);

}  // namespace loci
