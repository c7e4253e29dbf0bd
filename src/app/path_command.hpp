/// @file path_command.hpp
/// @brief `loci path FILE.csv`: a path of orientations or of actuator lengths checked against the
/// singularity loci, for people or as JSON.
#pragma once

#include <optional>
#include <string>

namespace loci {

struct PathOptions {
  std::string file;
  std::string convention = "xyz";
  std::optional<std::string> manipulatorFile;
  std::optional<std::string> margin;       ///< degrees, as typed (default 1)
  std::optional<std::string> mode;         ///< 1-based, as typed (paths of lengths only)
  std::optional<std::string> workingMode;  ///< spherical-3rrr: "+++" … "---" (default "+++")
  bool json = false;
};

/// Runs it: 0 when the path keeps clear of the loci by the margin, 1 when it does not (a
/// crossing, a near miss, a mode met or lost); throws InputError for bad input.
int runPath(const PathOptions& options, std::ostream& out);

}  // namespace loci
