/// @file compare_command.cpp
#include "app/compare_command.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli.hpp"
#include "app/subcommand.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "render/png_image.hpp"

namespace loci {

SubcommandRun compareCommand(CLI::App& command) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* compare = &command;
  compare->add_option("image", options->image, "The rendered PNG")->required();
  compare->add_option("baseline", options->baseline, "The baseline PNG")->required();
  compare->add_option("--threshold", options->threshold,
                      "Largest share of changed pixels allowed in any 20 x 20 window "
                      "(default 0.02)");
  compare->add_option("--diff", options->diff, "Write a picture of the difference (PNG)");
  return [options] { return runCompare(*options); };
}

int runCompare(const CompareOptions& options) {
  if (!std::isfinite(options.threshold) || options.threshold < 0 || options.threshold > 1)
    throw InputError("--threshold: must be a number from 0 to 1");
  const RgbImage image = readPng(options.image);
  const RgbImage baseline = readPng(options.baseline);
  const CompareSettings settings;
  const ImageDifference d = compareImages(image, baseline, settings);

  char line[512];
  if (!d.sameSize) {
    std::snprintf(line, sizeof line, "%s: %d x %d, baseline %s: %d x %d: sizes differ",
                  options.image.c_str(), image.width, image.height, options.baseline.c_str(),
                  baseline.width, baseline.height);
    std::cout << line << "\n";
    return kExitFailure;
  }
  const bool match = d.localChange <= options.threshold;
  std::snprintf(line, sizeof line,
                "%s vs %s: local change %.4f %s threshold %.4f (worst %d x %d window at x %d, "
                "y %d); %ld pixels changed (%.3f %%), RMS %.2f",
                options.image.c_str(), options.baseline.c_str(), d.localChange, match ? "<=" : ">",
                options.threshold, settings.window, settings.window, d.worstX, d.worstY,
                d.changedPixels,
                100.0 * d.changedPixels / (static_cast<double>(image.width) * image.height), d.rms);
  std::cout << line << "\n";
  if (options.diff)
    writeFileAtomically(*options.diff, encodePng(differenceImage(baseline, d, settings)));
  return match ? kExitSuccess : kExitFailure;
}

}  // namespace loci
