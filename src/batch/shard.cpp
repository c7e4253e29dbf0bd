/// @file shard.cpp
#include "batch/shard.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <numeric>

#include "io/input_error.hpp"

namespace loci {
namespace {

/// A whole number of decimal digits only (no sign, no spaces), below 10⁹.
std::optional<long> wholeNumber(const std::string& text) {
  if (text.empty() || text.size() > 9 ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  long value = 0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

}  // namespace

Shard parseShard(const std::string& text, const std::string& culprit) {
  const std::size_t slash = text.find('/');
  const auto k = slash == std::string::npos ? std::nullopt : wholeNumber(text.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : wholeNumber(text.substr(slash + 1));
  if (!k || !n)
    throw InputError(culprit + ": expected K/N, shard K of N, two whole numbers (--shard 2/5)");
  if (*n < 1) throw InputError(culprit + ": N, the number of shards, must be at least 1");
  if (*k < 1 || *k > *n)
    throw InputError(culprit + ": K must be from 1 to N = " + std::to_string(*n) +
                     " (shards are counted from 1)");
  return {static_cast<int>(*k), static_cast<int>(*n)};
}

std::optional<Shard> shardFromSlurm(const Environment& environment) {
  const auto id = environment("SLURM_ARRAY_TASK_ID");
  if (!id) return std::nullopt;
  const auto number = [&](const char* name) {
    const auto text = environment(name);
    if (!text) throw InputError(std::string(name) + " is not set, but SLURM_ARRAY_TASK_ID is");
    const auto value = wholeNumber(*text);
    if (!value) throw InputError(std::string(name) + "='" + *text + "': not a whole number");
    return *value;
  };
  const long task = number("SLURM_ARRAY_TASK_ID");
  const long min = number("SLURM_ARRAY_TASK_MIN");
  const long count = number("SLURM_ARRAY_TASK_COUNT");
  const long k = task - min + 1;
  if (count < 1 || k < 1 || k > count)
    throw InputError("SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " with SLURM_ARRAY_TASK_MIN=" +
                     std::to_string(min) + " and SLURM_ARRAY_TASK_COUNT=" + std::to_string(count) +
                     " is shard " + std::to_string(k) + " of " + std::to_string(count) +
                     ": loci needs an array of consecutive task ids (--array=1-N, no step), or "
                     "--shard K/N");
  return Shard{static_cast<int>(k), static_cast<int>(count)};
}

std::vector<std::size_t> shareOf(const std::vector<std::string>& sceneFiles, Shard shard) {
  std::vector<std::size_t> sorted(sceneFiles.size());
  std::iota(sorted.begin(), sorted.end(), std::size_t{0});
  const auto key = [&](std::size_t k) {
    return std::pair(std::filesystem::path(sceneFiles[k]).filename().string(), sceneFiles[k]);
  };
  std::stable_sort(sorted.begin(), sorted.end(),
                   [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  std::vector<std::size_t> share;
  for (std::size_t p = static_cast<std::size_t>(shard.index - 1); p < sorted.size();
       p += static_cast<std::size_t>(shard.count))
    share.push_back(sorted[p]);
  return share;
}

}  // namespace loci
