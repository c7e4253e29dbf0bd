/// @file figure_order.cpp
#include "batch/figure_order.hpp"

#include <algorithm>
#include <numeric>

namespace loci {

std::vector<std::size_t> figureOrder(const std::vector<Scene>& scenes) {
  std::vector<std::size_t> order(scenes.size());
  std::iota(order.begin(), order.end(), 0);
  const auto area = [&](std::size_t k) { return 1.0 * scenes[k].size[0] * scenes[k].size[1]; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return area(a) != area(b) ? area(a) > area(b) : scenes[a].size > scenes[b].size;
  });
  return order;
}

}  // namespace loci
