/// @file figure_order.hpp
/// @brief The order a batch draws its figures in.
#pragma once

#include <cstddef>
#include <vector>

#include "figure/scene.hpp"

namespace loci {

/// The indices of `scenes` in drawing order: figures of one size one after the other, as each
/// change of size rebuilds the window's framebuffers; the largest first, while the heap is
/// still small (smallest first, the peak was 90 MB higher when measured: the new framebuffers
/// came on top of memory malloc had kept). Stable: scenes of one size keep their order.
std::vector<std::size_t> figureOrder(const std::vector<Scene>& scenes);

}  // namespace loci
