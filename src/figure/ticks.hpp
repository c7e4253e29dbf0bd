/// @file ticks.hpp
/// @brief Tick and label arithmetic for axes and colour bars: nice steps, tick positions, and
/// numbers written for figures (true minus signs, one format per axis).
#pragma once

#include <array>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace loci {

/// A "nice" tick step for a range: 1, 2, 2.5 or 5 × 10^k giving at most about `count` ticks.
double niceStep(double range, int count);

/// The multiples of `step` within [lo, hi] (ends included to 1e-9 of a step), −0 written 0.
std::vector<double> ticks(double lo, double hi, double step);

/// The decimals that write every multiple of `step` exactly: 60 → 0, 2.5 → 1, 0.25 → 2.
int decimalsFor(double step);

/// An axis's ticks and their labels, all in one number format.
struct AxisTicks {
  double step = 1;
  std::vector<double> values;
  std::vector<std::string> labels;  ///< formatNumber with decimalsFor(step) decimals
};

/// The ticks of [lo, hi] at multiples of `step`, labelled in one format.
AxisTicks ticksWithStep(double lo, double hi, double step);

/// The ticks of an axis over [lo, hi] drawn `lengthPixels` long: the smallest step, among nice
/// steps (1, 2, 2.5, 5 × 10^k; for angles 1, 2, 5, 10, 15, 30, 45, 60, 90, 180, 360, then
/// multiples of 360), that gives at most `maxTicks` ticks and leaves `gapPixels` between
/// neighbouring labels, each `extent(label)` pixels long along the axis. When no step leaves
/// room, the largest step with a tick in the range.
AxisTicks chooseTicks(double lo, double hi, double lengthPixels, bool angles,
                      const std::function<double(const std::string&)>& extent, double gapPixels,
                      int maxTicks = 7);

/// Tick steps shared by a figure's axes over the same range (2D plots and 3D boxes alike): a
/// figure is drawn once with each axis's own choice recorded; where axes over one range chose
/// different steps, it is drawn again with the coarsest of them (which leaves every axis's labels
/// the room they needed) imposed on all of them.
class SharedTicks {
 public:
  /// chooseTicks', recorded; or, once imposed, the ticks at the coarsest step recorded for the
  /// range.
  AxisTicks choose(double lo, double hi, double lengthPixels, bool angles,
                   const std::function<double(const std::string&)>& extent, double gapPixels,
                   int maxTicks = 7);
  /// Whether some range's axes chose different steps.
  bool differ() const;
  /// From now on, each range's coarsest step recorded.
  void impose();

 private:
  using Range = std::tuple<double, double, bool>;
  std::map<Range, std::vector<double>> chosen_;
  std::map<Range, double> imposed_;
};

/// A number for a label, printf `format`, with a true minus sign (U+2212) rather than a hyphen.
std::string formatNumber(double x, const char* format = "%g");

}  // namespace loci
