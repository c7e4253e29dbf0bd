/// @file schema_command.cpp
/// @brief `loci schema`: the scene file schema as Markdown (io/scene_file.hpp), every key with
/// its type, default and meaning, and every panel kind's own keys.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/cli.hpp"
#include "app/subcommand.hpp"
#include "figure/panel_declarations.hpp"
#include "io/scene_file.hpp"

namespace loci {

SubcommandRun schemaCommand(CLI::App&) {
  return [] {
    std::cout << sceneSchemaMarkdown(panelDeclarations());
    return kExitSuccess;
  };
}

}  // namespace loci
