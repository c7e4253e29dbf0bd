/// @file ticks.cpp
#include "figure/ticks.hpp"

#include <cmath>
#include <cstdio>

namespace loci {

double niceStep(double range, int count) {
  const double raw = range / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude >= raw) return m * magnitude;
  return 10 * magnitude;
}

std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> t;
  for (double x = std::ceil(lo / step - 1e-9) * step; x <= hi + 1e-9 * step; x += step)
    t.push_back(std::abs(x) < 1e-12 * step ? 0.0 : x);
  return t;
}

std::vector<double> angleTicks(const std::array<double, 2>& range) {
  const double span = range[1] - range[0];
  const double step = span > 180 ? 60 : span > 90 ? 30 : niceStep(span, 6);
  return ticks(range[0], range[1], step);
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

std::string superscript(int n) {
  static const char* const digits[10] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string s = n < 0 ? "⁻" : "";
  for (char ch : std::to_string(std::abs(n))) s += digits[ch - '0'];
  return s;
}

}  // namespace loci
