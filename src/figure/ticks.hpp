/// @file ticks.hpp
/// @brief Tick and label arithmetic for axes and colour bars: nice steps, tick positions, and
/// numbers written for figures (true minus signs, one format per axis).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace loci {

/// A "nice" tick step for a range: 1, 2, 2.5 or 5 × 10^k giving at most about `count` ticks.
double niceStep(double range, int count);

/// The multiples of `step` within [lo, hi] (ends included to 1e-9 of a step), −0 written 0.
std::vector<double> ticks(double lo, double hi, double step);

/// Ticks of an angle axis: every 60° over a range wider than 180°, every 30° over one wider than
/// 90°, otherwise a nice step.
std::vector<double> angleTicks(const std::array<double, 2>& range);

/// A number for a label, printf `format`, with a true minus sign (U+2212) rather than a hyphen.
std::string formatNumber(double x, const char* format = "%g");

/// n in superscript digits: −3 → "⁻³".
std::string superscript(int n);

}  // namespace loci
