/// @file worker_pool.hpp
/// @brief Rendering a batch of scenes: in this process, or in N forked worker processes, each
/// with its own OpenGL context; each figure's files written on a second thread while the next
/// one draws.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "figure/scene.hpp"

namespace loci {

/// Where a batch writes: DIR/NAME.png (and .pdf, .svg: `formats`), and with a data directory
/// DIR2/NAME.vti, .vtp and (for a plane) .csv.
struct BatchOutputs {
  std::string outputDir = "figures";
  std::optional<std::string> dataDir;
  std::vector<std::string> formats{"png"};  ///< of "png", "pdf", "svg", in the order written

  bool vectors() const;  ///< whether PDF or SVG are among the formats
};

/// Every file the batch writes for `scene`, in the order written.
std::vector<std::filesystem::path> outputFiles(const Scene& scene, const BatchOutputs& outputs);

/// The outcome of one scene, as a worker reports it.
struct SceneOutcome {
  std::size_t index = 0;  ///< in the scenes given
  bool ok = false;
  double seconds = 0;
  std::string message;             ///< the error, one line
  std::vector<std::string> notes;  ///< what the figure says in words (Figure::notes)
};

using OutcomeReport = std::function<void(const SceneOutcome&)>;

/// Renders `scenes` in figureOrder() in `jobs` forked processes (in this one for jobs = 1),
/// calling `report` once for each scene as its outcome arrives. A worker that dies reports its
/// unfinished scenes as failed, saying how it ended. Throws only when a worker cannot be
/// started (after stopping the ones that were).
void renderScenes(const std::vector<Scene>& scenes, const BatchOutputs& outputs, int jobs,
                  const OutcomeReport& report);

}  // namespace loci
