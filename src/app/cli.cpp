/// @file cli.cpp
#include "app/cli.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/subcommand.hpp"
#include "batch/stop_signals.hpp"
#include "io/input_error.hpp"

namespace loci {

int runCli(int argc, char** argv) {
  CLI::App app{
      "loci: singularity loci of a 3-DOF spherical parallel manipulator "
      "(Alıcı & Shirinzadeh 2004). Angles in degrees, lengths in mm."};
  app.set_version_flag("--version", "loci " LOCI_VERSION);
  app.require_subcommand(1);

  // One CLI11 subcommand a row of the table, and what runs it.
  std::vector<std::pair<CLI::App*, SubcommandRun>> commands;
  for (const Subcommand& row : subcommands()) {
    CLI::App* command = app.add_subcommand(std::string(row.name), std::string(row.description));
    commands.emplace_back(command, row.define ? row.define(*command) : SubcommandRun{});
  }

  // CLI11 would call an unknown first word a stray positional; name it for what it is.
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const Subcommand& row : subcommands()) {
      found = found || row.name == argv[1];
      known += (known.empty() ? "" : ", ") + std::string(row.name);
    }
    if (!found) {
      std::cerr << "loci: unknown subcommand '" << argv[1] << "' (known: " << known << ")\n"
                << "Run 'loci --help' for usage.\n";
      return kExitBadInput;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "loci: " << e.what() << "\n"
              << "Run 'loci --help' for usage.\n";
    return kExitBadInput;
  }

  installStopHandlers();  // before any output is written
  try {
    int status = kExitSuccess;
    for (const auto& [command, run] : commands)
      if (command->parsed()) status = run();
    std::cout.flush();
    if (!std::cout) {
      std::cerr << "loci: cannot write to standard output\n";
      return kExitFailure;
    }
    return status;
  } catch (const InputError& e) {
    std::cerr << "loci: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "loci: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace loci
