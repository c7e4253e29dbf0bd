/// @file info_command.hpp
/// @brief `loci info FIGURE... [--json]`: what made each figure (its provenance).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace loci {

struct InfoOptions {
  std::vector<std::string> figures;
  bool json = false;
};

/// Prints each figure's provenance; a file that is not a figure of loci's throws InputError
/// before anything is printed.
void runInfo(const InfoOptions& options, std::ostream& out);

}  // namespace loci
