/// @file titles.cpp
#include "figure/titles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "figure/panel_kind.hpp"
#include "figure/ticks.hpp"

namespace loci {

std::string planeLabel(const Plane& p, const Parametrisation& c) {
  const auto label = [&](int axis) { return std::string(c.coordinates[axis].label); };
  return "over (" + label(p.uAxis()) + ", " + label(p.vAxis()) + ") at " + label(p.fixedAxis) +
         " = " + formatNumber(p.fixedDeg) + "°";
}

std::string volumeLabel(const Volume& v, const Parametrisation& c) {
  const auto range = [&](int axis) {
    // No-break spaces: a title wraps between ranges, never inside one.
    return "[" + formatNumber(v.ranges[axis][0]) + "°,\u00a0" + formatNumber(v.ranges[axis][1]) +
           "°]";
  };
  const bool wholeBall = v.ballRadiusDeg > 0 && v.ranges[0] == v.ranges[1] &&
                         v.ranges[1] == v.ranges[2] && v.ranges[0][0] <= -v.ballRadiusDeg &&
                         v.ranges[0][1] >= v.ballRadiusDeg;
  if (wholeBall) return "over the ball |r| ≤ " + formatNumber(v.ballRadiusDeg) + "°";
  std::string text = "over (" + std::string(c.coordinates[0].label) + ", " +
                     std::string(c.coordinates[1].label) + ", " +
                     std::string(c.coordinates[2].label) + ") in ";
  if (v.ranges[0] == v.ranges[1] && v.ranges[1] == v.ranges[2])
    text += range(0) + "³";
  else
    text += range(0) + "\u00a0× " + range(1) + "\u00a0× " + range(2);
  if (v.ballRadiusDeg > 0) text += " within |r| ≤ " + formatNumber(v.ballRadiusDeg) + "°";
  return text;
}

std::string coordinateAxisLabel(const Parametrisation& c, int axis) {
  return std::string(c.coordinates[axis].label) + " (deg)";
}

ValuesText valuesText(Field field, const std::vector<double>& values, int significant) {
  double largest = 0;
  for (double x : values) largest = std::max(largest, std::abs(x));
  const int exponent = largest == 0 || (largest >= 1e-3 && largest < 1e5)
                           ? 0
                           : static_cast<int>(std::floor(std::log10(largest)));
  ValuesText t;
  // With a power of ten factored out, 4 significant digits, more if distinct values would
  // otherwise read the same (1.2 and 1.2004).
  for (int digits = exponent == 0 ? significant : 4; digits <= 12; ++digits) {
    char format[16];
    std::snprintf(format, sizeof format, "%%.%dg", digits);
    t.values.clear();
    for (double x : values) t.values.push_back(formatNumber(x / std::pow(10.0, exponent), format));
    bool distinct = true;
    for (std::size_t a = 0; a < values.size() && distinct; ++a)
      for (std::size_t b = a + 1; b < values.size() && distinct; ++b)
        distinct = values[a] == values[b] || t.values[a] != t.values[b];
    if (distinct) break;
  }
  if (exponent != 0) t.suffix = " ×10^{" + formatNumber(exponent) + "}";
  if (const std::string_view unit = describe(field).unit; !unit.empty())
    t.suffix += " " + std::string(unit);
  return t;
}

std::string levelsText(Field field, const std::vector<double>& levels) {
  const ValuesText t = valuesText(field, levels);
  std::string text = std::string(describe(field).label) + " = ";
  for (std::size_t k = 0; k < t.values.size(); ++k) text += (k == 0 ? "" : ", ") + t.values[k];
  return text + t.suffix;
}

std::string defaultTitle(const Scene& scene) {
  // Each panel's phrase once, in panel order: "det D, level curves of L₁ and L₂ = …".
  std::vector<std::string> phrases;
  for (const Panel& panel : scene.panels) {
    const std::string phrase = panel.kind->titlePhrase(panel);
    if (std::find(phrases.begin(), phrases.end(), phrase) == phrases.end())
      phrases.push_back(phrase);
  }
  std::string what;
  for (std::size_t k = 0; k < phrases.size(); ++k)
    what += (k == 0 ? "" : k + 1 == phrases.size() ? " and " : ", ") + phrases[k];
  const std::string where =
      std::holds_alternative<Plane>(scene.domain)
          ? planeLabel(scene.plane(), *scene.parametrisation)
          : volumeLabel(std::get<Volume>(scene.domain), *scene.parametrisation);
  return what + " " + where + ", " + std::string(scene.parametrisation->name);
}

}  // namespace loci
