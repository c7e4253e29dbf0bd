/// @file cli.cpp
#include "app/cli.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>

#include "app/clearance_command.hpp"
#include "app/compare_command.hpp"
#include "app/fk_command.hpp"
#include "app/info_command.hpp"
#include "app/merge_command.hpp"
#include "app/path_command.hpp"
#include "app/pose_command.hpp"
#include "app/render_command.hpp"
#include "batch/stop_signals.hpp"
#include "io/input_error.hpp"
#include "io/scene_file.hpp"
#include "render/panel_kinds.hpp"

namespace loci {

int runCli(int argc, char** argv) {
  CLI::App app{
      "loci: singularity loci of a 3-DOF spherical parallel manipulator "
      "(Alıcı & Shirinzadeh 2004). Angles in degrees, lengths in mm."};
  app.set_version_flag("--version", "loci " LOCI_VERSION);
  app.require_subcommand(1);

  PoseOptions pose;
  CLI::App& poseCommand = addPoseCommand(app, pose);
  FkOptions fk;
  CLI::App& fkCommand = addFkCommand(app, fk);
  ClearanceCommandOptions clearance;
  CLI::App& clearanceCommand = addClearanceCommand(app, clearance);
  PathOptions path;
  CLI::App& pathCommand = addPathCommand(app, path);
  CompareOptions compare;
  CLI::App& compareCommand = addCompareCommand(app, compare);
  RenderOptions render;
  CLI::App& renderCommand = addRenderCommand(app, render);
  InfoOptions info;
  CLI::App& infoCommand = addInfoCommand(app, info);
  MergeOptions merge;
  CLI::App& mergeCommand = addMergeCommand(app, merge);
  CLI::App& schemaCommand = *app.add_subcommand(
      "schema", "Print the scene file schema (every key, its type, default and meaning)");

  // CLI11 would call an unknown first word a stray positional; name it for what it is.
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      found = found || sub->get_name() == argv[1];
      known += (known.empty() ? "" : ", ") + sub->get_name();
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
    if (poseCommand.parsed()) runPose(pose, std::cout);
    if (fkCommand.parsed()) runFk(fk, std::cout);
    if (clearanceCommand.parsed()) runClearance(clearance, std::cout);
    if (pathCommand.parsed()) status = runPath(path, std::cout);
    if (schemaCommand.parsed()) std::cout << sceneSchemaMarkdown(panelKinds());
    if (renderCommand.parsed()) status = runRender(render);
    if (compareCommand.parsed()) status = runCompare(compare);
    if (infoCommand.parsed()) runInfo(info, std::cout);
    if (mergeCommand.parsed()) status = runMerge(merge, std::cout);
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
