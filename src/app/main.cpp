/// @file main.cpp
/// @brief The loci executable: parse, run, map errors to exit statuses (0, 1, 2: docs/commands.md,
/// "Exit statuses").
#include "app/cli.hpp"

int main(int argc, char** argv) {
  return loci::runCli(argc, argv);
}
