/// @file subcommand.hpp
/// @brief The table of loci's subcommands (subcommands.cpp): one row each, {name, description,
/// where it runs, how it reads its arguments}. A new subcommand is its own file, which defines
/// its row's function, and one row.
#pragma once

#include <functional>
#include <span>
#include <string_view>

namespace CLI {
class App;
}

namespace loci {

/// What runs a subcommand once its arguments are parsed: its exit status (cli.hpp); throws
/// InputError for bad input.
using SubcommandRun = std::function<int()>;

/// Adds a subcommand's arguments to `command` (already named and described) and returns what
/// runs it.
using SubcommandDefinition = SubcommandRun (*)(CLI::App& command);

/// One row of the table.
struct Subcommand {
  std::string_view name;
  std::string_view description;  ///< its line in `loci --help`
  bool renders;  ///< needs VTK: run by loci-render, to which the `loci` front hands it over
  /// Its arguments and run; nullptr in the front for a subcommand that renders.
  SubcommandDefinition define;
};

/// Every subcommand, in the order `loci --help` lists them.
std::span<const Subcommand> subcommands();

// Each defined in the file named after it (app/NAME_command.cpp).
SubcommandRun poseCommand(CLI::App& command);
SubcommandRun fkCommand(CLI::App& command);
SubcommandRun clearanceCommand(CLI::App& command);
SubcommandRun pathCommand(CLI::App& command);
SubcommandRun compareCommand(CLI::App& command);
SubcommandRun renderCommand(CLI::App& command);
SubcommandRun infoCommand(CLI::App& command);
SubcommandRun mergeManifestsCommand(CLI::App& command);
SubcommandRun schemaCommand(CLI::App& command);

}  // namespace loci
