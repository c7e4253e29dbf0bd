/// @file cli.cpp
#include "app/cli.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/subcommand.hpp"
#include "io/input_error.hpp"

#ifdef LOCI_WITH_RENDERER
#include "batch/stop_signals.hpp"
#else
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#endif

namespace loci {

#ifndef LOCI_WITH_RENDERER
namespace {

/// Runs loci-render with loci's own arguments in place of this process, for a subcommand that
/// renders. It is found from this executable's path: PREFIX/bin/loci hands over to
/// PREFIX/libexec/loci/loci-render, build/loci to build/libexec/loci/loci-render. Returns only
/// when it cannot be run.
int handOver(char** argv) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path dir = self.parent_path();
  fs::path prefix = dir;  // the installation's: dir less the components of bin/
  for (const fs::path& component : fs::path(LOCI_BINDIR)) {
    (void)component;
    prefix = prefix.parent_path();
  }
  const fs::path renderer = fs::path(LOCI_LIBEXECDIR) / "loci" / "loci-render";
  std::string tried;
  for (const fs::path& candidate : {prefix / renderer, dir / renderer}) {
    if (ec || ::access(candidate.c_str(), X_OK) != 0) {
      tried += (tried.empty() ? "" : " nor ") + candidate.lexically_normal().string();
      continue;
    }
    ::execv(candidate.c_str(), argv);
    std::cerr << "loci: " << argv[1] << ": cannot run " << candidate.lexically_normal().string()
              << ": " << std::strerror(errno) << "\n";
    return kExitFailure;
  }
  std::cerr << "loci: " << argv[1] << " is run by loci-render, which is not installed beside loci"
            << (ec ? " (/proc/self/exe cannot be read)" : " (neither " + tried + " exists)")
            << "\n";
  return kExitFailure;
}

}  // namespace
#endif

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
#ifndef LOCI_WITH_RENDERER
    for (const Subcommand& row : subcommands())
      if (row.name == argv[1] && row.define == nullptr) return handOver(argv);
#endif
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

#ifdef LOCI_WITH_RENDERER
  installStopHandlers();  // before any output is written
#endif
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
