/// @file merge_command.hpp
/// @brief `loci merge-manifests MANIFEST... [--check] [-o FILE]`: proves from the shards'
/// manifests that every scene of a batch was rendered exactly once.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace loci {

struct MergeOptions {
  std::vector<std::string> manifests;
  bool check = false;                 ///< also compare every output file with its SHA-256
  std::optional<std::string> output;  ///< the merged manifest, written when all is well
};

/// 0 when the manifests are of one list and hold every scene of it exactly once, rendered (and
/// with --check every file on disk as recorded); 1 otherwise, each problem printed. A file that
/// is not a manifest throws InputError (exit status 2).
int runMerge(const MergeOptions& options, std::ostream& out);

}  // namespace loci
