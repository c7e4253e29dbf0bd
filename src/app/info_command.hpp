/// @file info_command.hpp
/// @brief `loci info FIGURE... [--json]`: what made each figure (its provenance).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace loci {

struct InfoOptions {
  std::vector<std::string> figures;
  bool json = false;
};

CLI::App& addInfoCommand(CLI::App& app, InfoOptions& options);

/// Prints each figure's provenance; a file that is not a figure of loci's throws InputError
/// before anything is printed.
void runInfo(const InfoOptions& options, std::ostream& out);

}  // namespace loci
