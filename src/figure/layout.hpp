/// @file layout.hpp
/// @brief The figure's scale: how large its text, lines and margins are.
#pragma once

#include <array>
#include <vector>

#include "figure/scene.hpp"

namespace loci {

/// Reference sizes at scale 1: a figure 1000 pixels wide, a panel at least 300 pixels high, a
/// title band of 100.
inline constexpr double kReferenceWidth = 1000;
inline constexpr double kPanelHeight = 300;
inline constexpr double kTitleHeight = 100;

/// The smallest scale: labels 15 × 0.5, drawn 8 pixels high. A figure narrower than 500 pixels
/// (or too low for 300 pixels a panel at its width's scale) keeps text, lines and margins at
/// this scale, and its panels lay out around text of that size.
inline constexpr double kSmallestScale = 0.5;

/// The smallest panel, in pixels of height: what a panel gets at the smallest scale.
inline constexpr double kSmallestPanel = kPanelHeight * kSmallestScale;

/// How many columns the panels are laid out in, row by row: one, unless two or three give the
/// smallest panel's shorter side at least 20 % more pixels (the title band taken as 100 pixels
/// at the width's scale). Two panels in a tall figure, the paper's, stay one column.
int panelColumns(const Scene& scene);

/// Each row's share of the height under the title: its tallest panel's `height` over the sum
/// of the rows' (one panel a row in one column).
std::vector<double> rowShares(const Scene& scene, int columns);

/// Each panel's part of the figure under a title band `band` pixels high: x0, y0, x1, y1 in
/// normalised viewport coordinates (y up), in the scene's order, row by row from the top.
std::vector<std::array<double, 4>> panelCells(const Scene& scene, double band);

/// The figure's width over 1000 pixels, or less if its height leaves a row of panels (by its
/// share of the height) under 300 pixels at that scale, and never under kSmallestScale; text, lines
/// and margins are multiplied by it.
double figureScale(const Scene& scene);

/// The height in pixels of the shortest panel: its share of what the title band (100 pixels at
/// scale 1) leaves at the figure's scale. A scene whose shortest panel would be under
/// kSmallestPanel is refused.
double shortestPanel(const Scene& scene);

/// The height in pixels at which every panel of the scene gets 300 pixels at `scale`.
double heightNeeded(const Scene& scene, double scale);

}  // namespace loci
