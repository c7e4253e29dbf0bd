/// @file layout.hpp
/// @brief The figure's scale: how large its text, lines and margins are.
#pragma once

#include "figure/scene.hpp"

namespace loci {

/// Reference sizes at scale 1: a figure 1000 pixels wide, a panel at least 300 pixels high, a
/// title band of 100.
inline constexpr double kReferenceWidth = 1000;
inline constexpr double kPanelHeight = 300;
inline constexpr double kTitleHeight = 100;

/// Below this scale, labels would be under 8 pixels high: such a scene is refused.
inline constexpr double kSmallestScale = 0.5;

/// The figure's width over 1000 pixels, or less if its height leaves a panel (by its share of
/// the height) under 300 pixels at that scale; text, lines and margins are multiplied by it.
double figureScale(const Scene& scene);

/// The height in pixels at which every panel of the scene gets 300 pixels at `scale`.
double heightNeeded(const Scene& scene, double scale);

}  // namespace loci
