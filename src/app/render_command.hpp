/// @file render_command.hpp
/// @brief `loci render SCENE... [-o DIR] [--data DIR] [-j N] [--shard K/N] [--list]
/// [--manifest FILE] [--format LIST]`: scene files to figures (PNG, PDF, SVG), all of them or
/// one shard's share.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace loci {

struct RenderOptions {
  std::vector<std::string> scenes;
  std::string outputDir = "figures";
  std::optional<std::string> dataDir;
  int jobs = 1;
  double memoryBudgetGiB = 2;           ///< a scene estimated to need more is refused up front
  std::optional<std::string> shard;     ///< "K/N"; without it, a Slurm array task's own
  bool list = false;                    ///< print the share, render nothing
  std::optional<std::string> manifest;  ///< where the manifest goes (default with a shard)
  std::string formats = "png";          ///< comma-separated: png, pdf, svg
};

/// Renders every scene; a bad or failing scene does not stop the others. Returns the exit
/// status: 2 if a scene file was bad, else 1 if a figure failed, else 0.
int runRender(const RenderOptions& options);

}  // namespace loci
