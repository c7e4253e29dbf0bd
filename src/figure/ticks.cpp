/// @file ticks.cpp
#include "figure/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace loci {

double niceStep(double range, int count) {
  if (!(range > 0) || !std::isfinite(range)) return 1;  // nothing to divide: any step will do
  const double raw = range / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude >= raw) return m * magnitude;
  return 10 * magnitude;
}

namespace {

/// The multiples k · step within [lo, hi] (ends included to 1e-9 of a step): first and last k.
std::pair<double, double> tickIndices(double lo, double hi, double step) {
  return {std::ceil(lo / step - 1e-9), std::floor(hi / step + 1e-9)};
}

}  // namespace

std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> t;
  const auto [first, last] = tickIndices(lo, hi, step);
  // A step below the numbers' resolution, or one that would give absurdly many, gives none.
  if (!(step > 0) || !(last - first < 1e6) || lo + step == lo || hi + step == hi) return t;
  for (double k = first; k <= last; ++k) {
    const double x = k * step;
    t.push_back(std::abs(x) < 1e-12 * step ? 0.0 : x);
  }
  return t;
}

int decimalsFor(double step) {
  for (int d = 0; d < 12; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) <= 1e-9 * scaled) return d;
  }
  return 12;
}

namespace {

/// Candidate steps for a range, ascending.
std::vector<double> candidateSteps(double span, bool angles) {
  std::vector<double> steps;
  if (!(span > 0) || !std::isfinite(span)) return {1.0};
  if (angles && span >= 1) {
    for (double s : {1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 45.0, 60.0, 90.0, 180.0}) steps.push_back(s);
    for (double s = 360; s <= 2 * span + 360; s *= 2) steps.push_back(s);
    return steps;
  }
  const double top = std::pow(10.0, std::ceil(std::log10(span)) + 1);
  for (double magnitude = top / 1e4; magnitude <= top; magnitude *= 10)
    for (double m : {1.0, 2.0, 2.5, 5.0}) steps.push_back(m * magnitude);
  return steps;
}

}  // namespace

AxisTicks ticksWithStep(double lo, double hi, double step) {
  AxisTicks t;
  t.step = step;
  t.values = ticks(lo, hi, step);
  char format[16];
  std::snprintf(format, sizeof format, "%%.%df", decimalsFor(step));
  for (double x : t.values) t.labels.push_back(formatNumber(x, format));
  return t;
}

AxisTicks chooseTicks(double lo, double hi, double lengthPixels, bool angles,
                      const std::function<double(const std::string&)>& extent, double gapPixels,
                      int maxTicks) {
  const double span = hi - lo;
  AxisTicks fallback;
  for (double step : candidateSteps(span, angles)) {
    // Counted before any label is made: a fine step over a wide range is skipped at once.
    const auto [first, last] = tickIndices(lo, hi, step);
    if (last - first + 1 > maxTicks && step < span) continue;
    AxisTicks t = ticksWithStep(lo, hi, step);
    if (t.values.empty()) {
      if (step > span) break;  // larger steps have no tick in the range either
      continue;                // finer than the numbers can tell apart
    }
    fallback = t;
    if (static_cast<int>(t.values.size()) > maxTicks) continue;
    const double spacing = lengthPixels * step / span;
    double widest = 0;
    for (const std::string& label : t.labels) widest = std::max(widest, extent(label));
    if (spacing >= widest + gapPixels) return t;
  }
  return fallback;
}

AxisTicks SharedTicks::choose(double lo, double hi, double lengthPixels, bool angles,
                              const std::function<double(const std::string&)>& extent,
                              double gapPixels, int maxTicks) {
  const Range range{lo, hi, angles};
  if (const auto it = imposed_.find(range); it != imposed_.end())
    return ticksWithStep(lo, hi, it->second);
  AxisTicks t = chooseTicks(lo, hi, lengthPixels, angles, extent, gapPixels, maxTicks);
  chosen_[range].push_back(t.step);
  return t;
}

bool SharedTicks::differ() const {
  for (const auto& [range, steps] : chosen_)
    if (*std::min_element(steps.begin(), steps.end()) !=
        *std::max_element(steps.begin(), steps.end()))
      return true;
  return false;
}

void SharedTicks::impose() {
  for (const auto& [range, steps] : chosen_)
    imposed_[range] = *std::max_element(steps.begin(), steps.end());
}

std::string formatNumber(double x, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, std::abs(x));
  // A number that prints as zero ("0", "0.0", "0e+00") has no sign.
  const std::string text(buffer);
  const bool zero = text.find_first_of("123456789") == std::string::npos ||
                    text.find_first_of("123456789") > text.find_first_of("eE");
  return (x < 0 && !zero ? "−" : "") + text;
}

}  // namespace loci
