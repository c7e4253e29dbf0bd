/// @file render_command.cpp
#include "app/render_command.hpp"

#include <unistd.h>

#include <stdlib.h>
#include <CLI/CLI.hpp>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "app/arguments.hpp"
#include "app/cli.hpp"
#include "batch/stale_temporaries.hpp"
#include "batch/worker_pool.hpp"
#include "io/input_error.hpp"
#include "io/scene_file.hpp"
#include "render/figure.hpp"
#include "render/panel_kinds.hpp"

namespace loci {
namespace {

namespace fs = std::filesystem;

/// "361 x 361", "91 x 91 x 91": the samples along each axis of a domain.
std::string gridText(const Domain& domain) {
  if (const Plane* p = std::get_if<Plane>(&domain))
    return std::to_string(p->uCount()) + " x " + std::to_string(p->vCount());
  const Volume& v = std::get<Volume>(domain);
  return std::to_string(v.count(0)) + " x " + std::to_string(v.count(1)) + " x " +
         std::to_string(v.count(2));
}

/// Checks the output directory `dir` of `option` before any scene is read: a file, an image's
/// name (fig.png), or a path under a file is refused with the reason. Nothing is created.
void checkOutputPath(const std::string& dir, const char* option) {
  const std::string culprit = std::string(option) + " '" + dir + "'";
  // A name like fig.png is a file the user meant to write; loci writes DIR/NAME.png.
  const std::string extension = fs::path(dir).extension().string();
  for (const char* image :
       {".png", ".pdf", ".svg", ".eps", ".jpg", ".jpeg", ".tif", ".tiff", ".vti", ".vtp"})
    if (extension == image && !fs::is_directory(dir))
      throw InputError(culprit + ": names a " + extension.substr(1) + " file, but " + option +
                       " takes a directory: each NAME.toml is written to " +
                       (std::string(option) == "-o" ? "DIR/NAME.png" : "DIR/NAME.vti and .vtp"));
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(culprit + ": is a file, not a directory");
  // The nearest part of the path that exists must be a directory to make the rest in.
  for (fs::path p = fs::path(dir).parent_path(); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec))
        throw InputError(culprit + ": cannot create the directory: '" + p.string() + "' is a file");
      break;
    }
    if (p == p.parent_path()) break;
  }
}

/// Makes the output directory `dir` of `option` and checks that files can be written into it,
/// after the scenes are read and before any is sampled.
void makeOutputDirectory(const std::string& dir, const char* option) {
  const std::string culprit = std::string(option) + " '" + dir + "'";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(
        culprit + ": cannot create the directory: " + (ec ? ec.message() : "a file is in the way"));
  // Write access as the kernel will judge it (root passes access(2) on read-only mounts).
  std::string probe = (fs::path(dir) / ".loci-write-test-XXXXXX").string();
  const int fd = mkstemp(probe.data());
  if (fd < 0)
    throw InputError(culprit + ": cannot write into the directory: " + std::strerror(errno));
  close(fd);
  unlink(probe.c_str());
}

}  // namespace

CLI::App& addRenderCommand(CLI::App& app, RenderOptions& options) {
  CLI::App* render =
      app.add_subcommand("render", "Render scene files (TOML) into PNG figures, offscreen");
  render->add_option("scenes", options.scenes, "Scene files, NAME.toml → DIR/NAME.png")->required();
  render->add_option("-o,--output", options.outputDir, "Directory for the PNGs (default figures)");
  render->add_option("--data", options.dataDir,
                     "Also write DIR/NAME.vti (the sampled fields) and DIR/NAME.vtp (the curves)");
  render->add_option("-j,--jobs", options.jobs, "Render N scenes at a time, in N processes")
      ->check(CLI::Range(1, 64));
  render
      ->add_option("--memory-budget", options.memoryBudgetGiB,
                   "Refuse a scene estimated to need more memory than this, in GiB (default 2)")
      ->check(CLI::Range(0.1, 1024.0));
  return *render;
}

int runRender(const RenderOptions& options) {
  checkOutputPath(options.outputDir, "-o");
  if (options.dataDir) checkOutputPath(*options.dataDir, "--data");

  // Every scene is read first: bad ones are reported and skipped, the others rendered.
  std::vector<Scene> scenes;
  int badScenes = 0;
  for (const std::string& file : options.scenes) {
    try {
      LoadedScene loaded = loadSceneFile(file, panelKinds());
      Scene& scene = loaded.scene;
      const double bytes = estimateFigureBytes(scene);
      if (bytes > options.memoryBudgetGiB * (1 << 30)) {
        char message[256];
        std::snprintf(message, sizeof message,
                      ": a %s grid with a %d x %d image needs about %.2f GiB, more than the "
                      "memory budget of %g GiB (--memory-budget)",
                      gridText(scene.domain).c_str(), scene.size[0], scene.size[1],
                      bytes / (1 << 30), options.memoryBudgetGiB);
        throw InputError(file + message);
      }
      for (const std::string& note : loaded.notes) std::cerr << "loci: " << note << "\n";
      if (!scene.manipulatorFile.empty())
        warnAboutGeometry(scene.manipulator, file + ": manipulator " + scene.manipulatorFile);
      scenes.push_back(std::move(scene));
    } catch (const InputError& e) {
      std::cerr << "loci: " << e.what() << "\n";
      ++badScenes;
    }
  }

  // NAME.toml → DIR/NAME.png: two scenes of one name would overwrite each other's figure.
  for (std::size_t k = 0; k < scenes.size(); ++k)
    for (std::size_t j = 0; j < k; ++j)
      if (scenes[j].name == scenes[k].name)
        throw InputError("scenes '" + scenes[j].file + "' and '" + scenes[k].file +
                         "' would both write " + scenes[k].name + ".png; rename one");

  // The directories, made once the scenes are known to be worth writing.
  if (!scenes.empty()) {
    makeOutputDirectory(options.outputDir, "-o");
    if (options.dataDir) makeOutputDirectory(*options.dataDir, "--data");
  }

  // What a killed run left: temporaries of the files this run writes.
  for (const Scene& scene : scenes) {
    removeStaleTemporaries(fs::path(options.outputDir) / (scene.name + ".png"));
    if (options.dataDir)
      for (const char* extension : {".vti", ".vtp"})
        removeStaleTemporaries(fs::path(*options.dataDir) / (scene.name + extension));
  }

  const bool terminal = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  std::size_t done = 0, failed = 0;
  renderScenes(scenes, BatchOutputs{options.outputDir, options.dataDir}, options.jobs,
               [&](const SceneOutcome& o) {
                 ++done;
                 for (const std::string& note : o.notes)
                   std::cerr << "loci: " << scenes[o.index].name << ": " << note << "\n";
                 if (!o.ok) {
                   ++failed;
                   std::cerr << "loci: " << scenes[o.index].name << ": " << o.message << "\n";
                 } else if (terminal) {
                   char line[160];
                   std::snprintf(line, sizeof line, "[%zu/%zu] %s  %.2f s\n", done, scenes.size(),
                                 scenes[o.index].name.c_str(), o.seconds);
                   std::cerr << line;
                 }
               });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char summary[200];
  std::snprintf(summary, sizeof summary, "loci render: %zu of %zu figures written to %s in %.2f s",
                done - failed, scenes.size() + badScenes, options.outputDir.c_str(), seconds);
  std::cerr << summary;
  if (failed + badScenes > 0) std::cerr << "; " << failed + badScenes << " failed";
  std::cerr << "\n";
  if (badScenes > 0) return kExitBadInput;
  return failed > 0 ? kExitFailure : kExitSuccess;
}

}  // namespace loci
