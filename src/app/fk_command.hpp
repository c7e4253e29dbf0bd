/// @file fk_command.hpp
/// @brief `loci fk L1 L2 L3`: every assembly mode of the given actuator lengths, for people or
/// as JSON.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace loci {

struct FkOptions {
  std::vector<std::string> lengths;  ///< L1 L2 L3 in mm, as typed
  std::string convention = "xyz";
  std::optional<std::string> manipulatorFile;
  bool json = false;
};

/// Adds the `fk` subcommand to `app`, filling `options`.
CLI::App& addFkCommand(CLI::App& app, FkOptions& options);

/// Runs it; throws InputError for bad input.
void runFk(const FkOptions& options, std::ostream& out);

}  // namespace loci
