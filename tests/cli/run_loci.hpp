/// @file run_loci.hpp
/// @brief Runs the loci executable as a user would, with DISPLAY unset, and captures its
/// exit status, standard output and standard error.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace loci::test {

struct RunResult {
  int exitStatus;  ///< the process's exit status, or 128 + signal if it was killed
  std::string out;
  std::string err;
};

/// Runs LOCI_EXECUTABLE with `arguments` (no shell involved). With signal > 0, sends it that
/// signal `afterMs` milliseconds after the start. `environment` entries (NAME=VALUE) are added
/// to this process's environment, replacing a NAME already there. Standard input is the file
/// `input`.
RunResult runLoci(const std::vector<std::string>& arguments, int signal = 0, int afterMs = 0,
                  const std::vector<std::string>& environment = {},
                  const std::string& input = "/dev/null");

/// The whole of a file, byte for byte ("" when it cannot be read).
std::string readFile(const std::filesystem::path& path);

}  // namespace loci::test
