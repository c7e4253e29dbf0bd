/// @file shard.hpp
/// @brief Splitting a batch of scenes across machines: shard K of N gets a stable, balanced
/// share of the scene files given, the same on every machine for the same list.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace loci {

/// Shard `index` of `count`, 1-based: 1 ≤ index ≤ count.
struct Shard {
  int index = 1;
  int count = 1;
  bool operator==(const Shard&) const = default;
};

/// "K/N" as a shard. Throws InputError naming `culprit` ("--shard '4/3'") and saying why when
/// the text is not two whole numbers or K is not within 1..N.
Shard parseShard(const std::string& text, const std::string& culprit);

/// Reads an environment variable; nullopt when it is not set.
using Environment = std::function<std::optional<std::string>(const char* name)>;

/// Inside a Slurm array job (SLURM_ARRAY_TASK_ID set), the shard the task is: K =
/// SLURM_ARRAY_TASK_ID − SLURM_ARRAY_TASK_MIN + 1 of N = SLURM_ARRAY_TASK_COUNT; nullopt
/// outside one. Throws InputError naming the variables when they are missing, not whole
/// numbers, or give no shard within 1..N (an array with a step, --array=0-8:2).
std::optional<Shard> shardFromSlurm(const Environment& environment);

/// The positions in `sceneFiles` that shard `shard` renders, in the order of the share: the
/// files sorted by name (then by path), every N-th from the K-th. Every file is in exactly one
/// shard of N, shard sizes differ by at most one, and the share depends only on the files'
/// names and paths, not on their order (a shell's glob order is the locale's).
std::vector<std::size_t> shareOf(const std::vector<std::string>& sceneFiles, Shard shard);

}  // namespace loci
