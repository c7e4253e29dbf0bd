/// @file render_command.cpp
#include "app/render_command.hpp"

#include <unistd.h>
#include <memory>

#include <stdlib.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>

#include "app/arguments.hpp"
#include "app/cli.hpp"
#include "app/manifest.hpp"
#include "app/subcommand.hpp"
#include "batch/shard.hpp"
#include "batch/stale_temporaries.hpp"
#include "batch/worker_pool.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/scene_file.hpp"
#include "io/sha256.hpp"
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

SubcommandRun renderCommand(CLI::App& command) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* render = &command;
  render->add_option("scenes", options->scenes, "Scene files, NAME.toml → DIR/NAME.png")
      ->required();
  render->add_option("-o,--output", options->outputDir,
                     "Directory for the figures (default figures)");
  render->add_option(
      "--format", options->formats,
      "Comma-separated formats to write each figure in: png, pdf, svg (default png); "
      "PDF and SVG keep curves and text as vectors");
  render->add_option(
      "--data", options->dataDir,
      "Also write DIR/NAME.vti (the sampled fields), DIR/NAME.vtp (the curves) and, for a "
      "plane, DIR/NAME.csv (the curves' vertices)");
  render->add_option("-j,--jobs", options->jobs, "Render N scenes at a time, in N processes")
      ->check(CLI::Range(1, 64));
  render
      ->add_option("--memory-budget", options->memoryBudgetGiB,
                   "Refuse a scene estimated to need more memory than this, in GiB (default 2)")
      ->check(CLI::Range(0.1, 1024.0));
  render->add_option("--shard", options->shard,
                     "Render only shard K of N (1-based) of the scenes: every N-th of them sorted "
                     "by name, from the K-th. Default in a Slurm array job: its task's shard");
  render->add_flag("--list", options->list, "Print the scenes this run would render, and stop");
  render->add_option("--manifest", options->manifest,
                     "Write the manifest (the scenes, the files written, their SHA-256s) here; "
                     "default with a shard DIR/loci-manifest-K-of-N.json");
  return [options] { return runRender(*options); };
}

namespace {

/// The formats of --format, each once, in the order given.
std::vector<std::string> chosenFormats(const std::string& list) {
  std::vector<std::string> formats;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    const std::string format =
        list.substr(start, comma == std::string::npos ? comma : comma - start);
    if (format != "png" && format != "pdf" && format != "svg")
      throw InputError("--format '" + list + "': " +
                       (format.empty() ? std::string("an empty format")
                                       : "'" + format + "' is not a format of loci's") +
                       "; the formats are png, pdf and svg, comma-separated (--format png,pdf)");
    if (std::find(formats.begin(), formats.end(), format) == formats.end())
      formats.push_back(format);
    if (comma == std::string::npos) return formats;
    start = comma + 1;
  }
}

/// The shard this run renders: --shard, else a Slurm array task's, else none.
std::optional<Shard> chosenShard(const RenderOptions& options) {
  if (options.shard) return parseShard(*options.shard, "--shard '" + *options.shard + "'");
  return shardFromSlurm([](const char* name) -> std::optional<std::string> {
    const char* value = std::getenv(name);
    return value ? std::optional<std::string>(value) : std::nullopt;
  });
}

/// The manifest's path: --manifest, else DIR/loci-manifest-K-of-N.json for a shard.
std::optional<fs::path> manifestPath(const RenderOptions& options,
                                     const std::optional<Shard>& shard) {
  if (options.manifest) return fs::path(*options.manifest);
  if (!shard) return std::nullopt;
  return fs::path(options.outputDir) / ("loci-manifest-" + std::to_string(shard->index) + "-of-" +
                                        std::to_string(shard->count) + ".json");
}

}  // namespace

int runRender(const RenderOptions& options) {
  const BatchOutputs outputs{options.outputDir, options.dataDir, chosenFormats(options.formats)};
  // The share first: it depends only on the list of files, so every shard agrees on it.
  const std::optional<Shard> shard = chosenShard(options);
  // NAME.toml → DIR/NAME.png: two scenes of one name would overwrite each other's figure, in
  // one run or in two shards of one batch.
  std::map<std::string, std::size_t> byName;
  for (std::size_t k = 0; k < options.scenes.size(); ++k)
    if (const auto [it, fresh] = byName.emplace(fs::path(options.scenes[k]).stem().string(), k);
        !fresh)
      throw InputError("scenes '" + options.scenes[it->second] + "' and '" + options.scenes[k] +
                       "' would both write " + it->first + ".png; rename one");
  std::vector<std::size_t> share(options.scenes.size());
  for (std::size_t k = 0; k < share.size(); ++k) share[k] = k;
  if (shard) share = shareOf(options.scenes, *shard);
  if (shard && !options.shard && share.empty())
    std::cerr << "loci: shard " << shard->index << " of " << shard->count
              << " (from SLURM_ARRAY_TASK_*) has none of the " << options.scenes.size()
              << " scenes given: every task is to be given the whole list (--shard 1/1 renders "
                 "all that is given)\n";
  if (options.list) {
    for (std::size_t k : share) std::cout << options.scenes[k] << "\n";
    return kExitSuccess;
  }

  checkOutputPath(options.outputDir, "-o");
  if (options.dataDir) checkOutputPath(*options.dataDir, "--data");
  const std::optional<fs::path> manifestFile = manifestPath(options, shard);
  if (options.manifest) {
    if (fs::path(*options.manifest).extension() != ".json")
      throw InputError("--manifest '" + *options.manifest + "': a manifest is a .json file");
    const fs::path parent = fs::path(*options.manifest).parent_path();
    if (!parent.empty()) checkOutputPath(parent.string(), "--manifest");
  }
  if (std::error_code ec;
      manifestFile && fs::exists(*manifestFile, ec) && !fs::is_regular_file(*manifestFile, ec))
    throw InputError("'" + manifestFile->string() + "': the manifest cannot be written: it is " +
                     (fs::is_directory(*manifestFile, ec) ? "a directory" : "not a regular file"));

  // Every scene of the share is read first: bad ones are reported and skipped, the others
  // rendered.
  std::vector<Scene> scenes;
  std::vector<ManifestScene> record;  // one per scene of the share, in the share's order
  std::vector<std::size_t> recordOf;  // scenes[k] is record[recordOf[k]]
  int badScenes = 0;
  for (std::size_t index : share) {
    const std::string& file = options.scenes[index];
    ManifestScene& entry = record.emplace_back();
    entry.scene = file;
    entry.name = fs::path(file).stem().string();
    try {
      LoadedScene loaded = loadSceneFile(file, panelKinds());
      Scene& scene = loaded.scene;
      entry.sceneSha256 = scene.fileSha256;
      const double bytes = estimateFigureBytes(scene, outputs.vectors());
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
      recordOf.push_back(record.size() - 1);
    } catch (const InputError& e) {
      std::cerr << "loci: " << e.what() << "\n";
      entry.status = "bad";
      entry.message = e.what();
      ++badScenes;
    }
  }

  // A file to write that is there and cannot be replaced (a directory of its name): refused
  // before any work.
  for (const Scene& scene : scenes)
    for (const fs::path& file : outputFiles(scene, outputs))
      if (std::error_code ec; fs::exists(file, ec) && !fs::is_regular_file(file, ec))
        throw InputError("'" + file.string() + "': cannot be written: it is " +
                         (fs::is_directory(file, ec) ? "a directory" : "not a regular file"));

  // The directories, made once the scenes are known to be worth writing (or a manifest is due).
  if (!scenes.empty() || manifestFile) makeOutputDirectory(options.outputDir, "-o");
  if (!scenes.empty() && options.dataDir) makeOutputDirectory(*options.dataDir, "--data");
  if (options.manifest && !fs::path(*options.manifest).parent_path().empty())
    makeOutputDirectory(fs::path(*options.manifest).parent_path().string(), "--manifest");

  // What a killed run left: temporaries of the files this run writes.
  for (const Scene& scene : scenes)
    for (const fs::path& file : outputFiles(scene, outputs)) removeStaleTemporaries(file);
  if (manifestFile) removeStaleTemporaries(*manifestFile);

  const bool terminal = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  std::size_t done = 0, failed = 0;
  renderScenes(scenes, outputs, options.jobs, [&](const SceneOutcome& o) {
    ++done;
    for (const std::string& note : o.notes)
      std::cerr << "loci: " << scenes[o.index].name << ": " << note << "\n";
    ManifestScene& entry = record[recordOf[o.index]];
    entry.status = o.ok ? "written" : "failed";
    entry.message = o.message;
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

  if (manifestFile) {
    // Each file written, by its path from the manifest's directory and its digest.
    const fs::path base = fs::absolute(*manifestFile).parent_path();
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      ManifestScene& entry = record[recordOf[k]];
      if (entry.status != "written") continue;
      for (const fs::path& file : outputFiles(scenes[k], outputs))
        entry.outputs.push_back(
            {fs::absolute(file).lexically_normal().lexically_relative(base).string(),
             sha256OfFile(file)});
    }
    const Manifest manifest{LOCI_VERSION, shard, options.scenes.size(), listDigest(options.scenes),
                            record};
    writeFileAtomically(*manifestFile, manifestJson(manifest));
  }

  char summary[200];
  std::snprintf(summary, sizeof summary, "loci render: %zu of %zu figures written to %s in %.2f s",
                done - failed, scenes.size() + badScenes, options.outputDir.c_str(), seconds);
  std::cerr << summary;
  // A scene refused as bad input (exit 2) is told apart from one that failed while rendering.
  if (badScenes > 0) std::cerr << "; " << badScenes << " refused (bad input)";
  if (failed > 0) std::cerr << "; " << failed << " failed";
  if (shard)
    std::cerr << " (shard " << shard->index << " of " << shard->count << ", " << share.size()
              << " of " << options.scenes.size() << " scenes)";
  std::cerr << "\n";
  if (badScenes > 0) return kExitBadInput;
  return failed > 0 ? kExitFailure : kExitSuccess;
}

}  // namespace loci
