/// @file cli.cpp
#include "app/cli.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <regex>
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

namespace {

/// A number as the user would write it: 0.1, not CLI11's 0.100000.
std::string shortNumber(const std::string& text) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') return text;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", x);
  return buffer;
}

template <class Error>
bool isA(const CLI::ParseError& e) {
  return dynamic_cast<const Error*>(&e) != nullptr;
}

/// "'a'", "'a', 'b'": arguments as a message quotes them.
std::string quoted(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "'" : ", '") + w + "'";
  return out;
}

/// A CLI11 parse error in loci's words, naming the subcommand and the argument at fault:
/// CLI11 words its messages for programmers ("angles: At Most 3 required but received 4").
std::string inLociWords(const CLI::ParseError& e, CLI::App& app) {
  const std::string what = e.what();
  CLI::App* command = nullptr;
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->parsed()) command = sub;
  const std::string where = command ? command->get_name() + ": " : "";
  std::smatch m;
  if (isA<CLI::ExtrasError>(e) && std::regex_search(what, m, std::regex(": (.*)$"))) {
    std::vector<std::string> words, options;
    std::string rest = m[1];
    for (std::size_t at = 0; at <= rest.size();) {  // CLI11 lists them last first
      const std::size_t space = std::min(rest.find(' ', at), rest.size());
      if (space > at) {
        const std::string w = rest.substr(at, space - at);
        (w[0] == '-' ? options : words).insert((w[0] == '-' ? options : words).begin(), w);
      }
      at = space + 1;
    }
    if (!options.empty())
      return where + (options.size() == 1 ? "unknown option " : "unknown options ") +
             quoted(options);
    return where + (words.size() == 1 ? "unexpected argument " : "unexpected arguments ") +
           quoted(words) + (command ? " (it takes none more)" : "");
  }
  if (isA<CLI::RequiredError>(e)) {
    if (what.rfind("A subcommand", 0) == 0) {
      std::string known;
      for (const Subcommand& row : subcommands())
        known += (known.empty() ? "" : ", ") + std::string(row.name);
      return "a subcommand is required (known: " + known + ")";
    }
    if (std::regex_search(what, m, std::regex("^(\\S+) is required$")) && command)
      for (const CLI::Option* option : command->get_options())
        if (option->check_name(m[1]))
          return where + "missing " + (option->get_positional() ? "argument " : "option ") +
                 std::string(m[1]) + ": " + option->get_description();
  }
  if (isA<CLI::ArgumentMismatch>(e)) {
    if (std::regex_search(
            what, m, std::regex("^(\\S+): At (least|Most) (\\d+) required but received (\\d+)")))
      return where + std::string(m[1]) + ": at " + (m[2] == "least" ? "least " : "most ") +
             std::string(m[3]) + " values, got " + std::string(m[4]);
    if (std::regex_search(what, m, std::regex("^(\\S+): \\d+ required \\S+ missing")))
      return where + std::string(m[1]) + ": needs a value";
  }
  if (isA<CLI::ConversionError>(e) &&
      std::regex_search(what, m, std::regex("^Could not convert: (\\S+) = (.*)$")))
    return where + std::string(m[1]) + " '" + std::string(m[2]) + "': not a number";
  if (isA<CLI::ValidationError>(e) &&
      std::regex_search(what, m, std::regex("^(\\S+): Value (.*) not in range (\\S+) to (\\S+)$")))
    return where + std::string(m[1]) + " '" + std::string(m[2]) + "': must be a number from " +
           shortNumber(m[3]) + " to " + shortNumber(m[4]);
  return where + what;
}

}  // namespace

int runCli(int argc, char** argv) {
#ifndef LOCI_WITH_RENDERER
  // A subcommand that renders goes to loci-render before anything else is set up here.
  if (argc > 1)
    for (const Subcommand& row : subcommands())
      if (row.name == argv[1] && row.define == nullptr) return handOver(argv);
#endif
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

  // CLI11 would call an unknown first option a missing subcommand; name it for what it is.
  if (argc > 1 && argv[1][0] == '-') {
    const std::string option(argv[1]);
    if (app.get_option_no_throw(option.substr(0, option.find('='))) == nullptr) {
      std::cerr << "loci: unknown option '" << option << "' (before any subcommand: --help, "
                << "--version)\nRun 'loci --help' for usage.\n";
      return kExitBadInput;
    }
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
    std::cerr << "loci: " << inLociWords(e, app) << "\n"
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
