/// @file compare_command.hpp
/// @brief `loci compare IMAGE BASELINE [--threshold T] [--diff OUT.png]`.
#pragma once

#include <optional>
#include <string>

namespace loci {

struct CompareOptions {
  std::string image, baseline;
  double threshold = 0.02;  ///< tests/README.md gives the measurements behind it
  std::optional<std::string> diff;
};

/// 0 when the images match within the threshold, 1 when they differ; bad files throw
/// InputError (exit status 2).
int runCompare(const CompareOptions& options);

}  // namespace loci
