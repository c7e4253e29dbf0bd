/// @file clearance_command.hpp
/// @brief `loci clearance θ1 θ2 θ3`: the geodesic angle from a pose to the nearest singular
/// orientation, and that orientation, for people or as JSON; for a design of another family
/// (`--manipulator`), its coordinates and `--within position` (the distance in mm at the pose's
/// orientation) or `--within orientation` (the geodesic angle at its position).
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace loci {

struct ClearanceCommandOptions {
  std::vector<std::string> angles;    ///< the pose's coordinates, as typed
  std::optional<std::string> within;  ///< "position" or "orientation"
  std::string convention = "xyz";
  std::optional<std::string> manipulatorFile;
  std::optional<long> workLimit;           ///< cells; another family's search (default 250000)
  std::optional<std::string> workingMode;  ///< spherical-3rrr: "+++" … "---" (default "+++")
  bool json = false;
};

/// Runs it; throws InputError for bad input.
void runClearance(const ClearanceCommandOptions& options, std::ostream& out);

}  // namespace loci
