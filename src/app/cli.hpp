/// @file cli.hpp
/// @brief The command line of loci: subcommands, their arguments, and exit statuses.
#pragma once

namespace loci {

/// Exit statuses (docs/commands.md, "Exit statuses"): success, a failure while doing valid work,
/// bad input or usage.
enum ExitStatus : int { kExitSuccess = 0, kExitFailure = 1, kExitBadInput = 2 };

/// Runs loci with the process's arguments; every error goes to stderr.
int runCli(int argc, char** argv);

}  // namespace loci
