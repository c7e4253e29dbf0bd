/// @file parallel.hpp
/// @brief Work split over the machine's cores, one contiguous block per thread.
#pragma once

#include <algorithm>
#include <thread>
#include <vector>

namespace loci {

/// Threads used for sampling and refinement: the machine's cores.
int samplingThreads();

/// Runs work(begin, end) over [0, count) split into one contiguous block per thread. Every
/// item is computed alone, so the result does not depend on the number of threads.
template <typename Work>
void inParallel(int count, Work work) {
  const int threads = std::min(samplingThreads(), std::max(1, count));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(work, count * t / threads, count * (t + 1) / threads);
  work(0, count / threads);
  for (std::thread& th : pool) th.join();
}

}  // namespace loci
