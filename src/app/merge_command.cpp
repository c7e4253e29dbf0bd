/// @file merge_command.cpp
#include "app/merge_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <ostream>

#include "app/cli.hpp"
#include "app/manifest.hpp"
#include "app/subcommand.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/sha256.hpp"

namespace loci {
namespace {

namespace fs = std::filesystem;

std::string shardText(const Manifest& m) {
  return m.shard
             ? "shard " + std::to_string(m.shard->index) + " of " + std::to_string(m.shard->count)
             : "the unsharded run";
}

}  // namespace

SubcommandRun mergeManifestsCommand(CLI::App& command) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* merge = &command;
  merge->add_option("manifests", options->manifests, "The shards' manifests (JSON)")->required();
  merge->add_flag("--check", options->check,
                  "Also read every file the manifests list and compare it with its SHA-256");
  merge->add_option("-o,--output", options->output,
                    "Write the merged manifest here when the check passes");
  return [options] { return runMerge(*options, std::cout); };
}

int runMerge(const MergeOptions& options, std::ostream& out) {
  if (options.output) {
    const fs::path output = *options.output;
    std::error_code ec;
    if (output.extension() != ".json")
      throw InputError("-o '" + *options.output + "': a manifest is a .json file");
    if (fs::exists(output, ec) && !fs::is_regular_file(output, ec))
      throw InputError("-o '" + *options.output + "': is not a file that can be replaced");
    if (const fs::path parent = output.parent_path();
        !parent.empty() && !fs::is_directory(parent, ec))
      throw InputError("-o '" + *options.output + "': no directory '" + parent.string() + "'");
  }
  std::vector<Manifest> manifests;
  for (const std::string& file : options.manifests) manifests.push_back(readManifest(file));

  std::vector<std::string> problems;
  const Manifest& first = manifests.front();
  // One list, split into N shards, each shard once.
  const int count = first.shard ? first.shard->count : 1;
  std::map<int, std::string> shardFiles;
  std::vector<bool> repeated(manifests.size(), false);  // a shard given again: not read twice
  for (std::size_t k = 0; k < manifests.size(); ++k) {
    const Manifest& m = manifests[k];
    const std::string& file = options.manifests[k];
    if (m.listSha256 != first.listSha256 || m.scenesInList != first.scenesInList)
      problems.push_back(file + ": a manifest of another list of scenes than " +
                         options.manifests[0] + "'s (" + std::to_string(m.scenesInList) +
                         " scenes, list SHA-256 " + m.listSha256.substr(0, 12) + "…)");
    if ((m.shard ? m.shard->count : 1) != count) {
      problems.push_back(file + ": " + shardText(m) + ", but " + options.manifests[0] + " is " +
                         shardText(first));
      continue;
    }
    const int index = m.shard ? m.shard->index : 1;
    if (const auto [it, fresh] = shardFiles.emplace(index, file); !fresh) {
      problems.push_back(shardText(m) + " given twice: " + it->second + " and " + file);
      repeated[k] = true;
    }
  }
  for (int index = 1; index <= count; ++index)
    if (!shardFiles.count(index))
      problems.push_back("shard " + std::to_string(index) + " of " + std::to_string(count) +
                         ": no manifest given");

  // Every scene exactly once, written; with --check, every file as recorded.
  std::map<std::string, std::string> renderedIn;  // scene name → the shard that has it
  std::size_t checked = 0;
  Manifest merged{first.version, std::nullopt, first.scenesInList, first.listSha256, {}};
  const fs::path mergedBase =
      options.output ? fs::absolute(*options.output).parent_path() : fs::current_path();
  for (std::size_t k = 0; k < manifests.size(); ++k) {
    if (repeated[k]) continue;
    const fs::path base = fs::absolute(options.manifests[k]).parent_path();
    for (const ManifestScene& s : manifests[k].scenes) {
      const std::string where = shardText(manifests[k]) + " (" + options.manifests[k] + ")";
      if (const auto [it, fresh] = renderedIn.emplace(s.name, where); !fresh) {
        problems.push_back(s.name + ": in " + it->second + " and again in " + where);
        continue;
      }
      if (s.status != "written") {
        problems.push_back(s.name + ": " + s.status + " in " + where +
                           (s.message.empty() ? "" : ": " + s.message));
        continue;
      }
      ManifestScene moved = s;
      for (ManifestOutput& o : moved.outputs) {
        const fs::path file = (base / o.file).lexically_normal();
        if (options.check) {
          ++checked;
          std::error_code ec;
          if (!fs::is_regular_file(file, ec)) {
            problems.push_back(s.name + ": " + file.string() + " is missing");
          } else if (sha256OfFile(file) != o.sha256) {
            problems.push_back(s.name + ": " + file.string() +
                               " is not the file written (its SHA-256 differs)");
          }
        }
        o.file = file.lexically_relative(mergedBase).string();
      }
      merged.scenes.push_back(std::move(moved));
    }
  }
  // The scenes found are the list's, not merely as many: the digest of their names is the one
  // every shard recorded (manifests of one loci version, which byte identity depends on).
  if (renderedIn.size() == first.scenesInList) {
    std::vector<std::string> found;
    for (std::size_t k = 0; k < manifests.size(); ++k)
      if (!repeated[k])
        for (const ManifestScene& s : manifests[k].scenes) found.push_back(s.scene);
    if (listDigest(found) != first.listSha256)
      problems.push_back(
          "the scenes in the manifests are not those of the list the shards were "
          "given (its digest differs)");
  }
  if (renderedIn.size() > first.scenesInList)
    problems.push_back(std::to_string(renderedIn.size()) +
                       " scenes in the manifests, but the list has " +
                       std::to_string(first.scenesInList));
  for (std::size_t k = 0; k < manifests.size(); ++k)
    if (manifests[k].version != first.version)
      problems.push_back(options.manifests[k] + ": written by loci " + manifests[k].version + ", " +
                         options.manifests[0] + " by loci " + first.version);
  std::sort(merged.scenes.begin(), merged.scenes.end(),
            [](const ManifestScene& a, const ManifestScene& b) { return a.name < b.name; });
  if (renderedIn.size() < first.scenesInList)
    problems.push_back(std::to_string(first.scenesInList - renderedIn.size()) + " of the list's " +
                       std::to_string(first.scenesInList) + " scenes are in no manifest");

  if (!problems.empty()) {
    for (const std::string& p : problems) out << p << "\n";
    out << "loci merge-manifests: " << problems.size()
        << (problems.size() == 1 ? " problem" : " problems") << "\n";
    return kExitFailure;
  }
  out << "loci merge-manifests: " << first.scenesInList << " scenes in " << count
      << (count == 1 ? " shard" : " shards") << ", each rendered exactly once";
  if (options.check) out << "; " << checked << " files as written (SHA-256)";
  out << "\n";
  if (options.output) writeFileAtomically(*options.output, manifestJson(merged));
  return kExitSuccess;
}

}  // namespace loci
