/// @file titles.cpp
#include "figure/titles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "figure/panel_kind.hpp"
#include "figure/ticks.hpp"

namespace loci {

namespace {

/// A coordinate's value with its unit: "60°", "420 mm".
std::string valueText(const Quantity& q, double value) {
  return formatNumber(value) + (q.unit == Unit::Degree ? "°" : "\u00a0mm");
}

/// "θ₁ = 60°", with no-break spaces: a title wraps between coordinates, never inside one.
std::string fixedText(const Quantity& q, double value) {
  return q.label + "\u00a0=\u00a0" + valueText(q, value);
}

}  // namespace

std::string planeLabel(const Plane& p, const std::vector<Quantity>& coordinates) {
  const auto label = [&](int axis) { return coordinates[axis].label; };
  std::string fixed;
  for (int a = 0; a < static_cast<int>(coordinates.size()); ++a)
    if (a != p.uAxis() && a != p.vAxis())
      fixed += (fixed.empty() ? "" : ", ") + fixedText(coordinates[a], p.at[a]);
  return "over (" + label(p.uAxis()) + ", " + label(p.vAxis()) + ") at " + fixed;
}

std::string volumeLabel(const Volume& v, const std::vector<Quantity>& coordinates) {
  const auto range = [&](int k) {
    // No-break spaces: a title wraps between ranges, never inside one.
    const Quantity& q = coordinates[v.axes[k]];
    const std::string unit = q.unit == Unit::Degree ? "°" : "\u00a0mm";
    return "[" + formatNumber(v.ranges[k][0]) + unit + ",\u00a0" + formatNumber(v.ranges[k][1]) +
           unit + "]";
  };
  const bool wholeBall = v.ballRadiusDeg > 0 && v.ranges[0] == v.ranges[1] &&
                         v.ranges[1] == v.ranges[2] && v.ranges[0][0] <= -v.ballRadiusDeg &&
                         v.ranges[0][1] >= v.ballRadiusDeg;
  if (wholeBall) return "over the ball |r| ≤ " + formatNumber(v.ballRadiusDeg) + "°";
  const auto unitOf = [&](int k) { return coordinates[v.axes[k]].unit; };
  std::string text = "over (" + coordinates[v.axes[0]].label + ", " + coordinates[v.axes[1]].label +
                     ", " + coordinates[v.axes[2]].label + ") in ";
  if (v.ranges[0] == v.ranges[1] && v.ranges[1] == v.ranges[2] && unitOf(0) == unitOf(1) &&
      unitOf(1) == unitOf(2))
    text += range(0) + "³";
  else
    text += range(0) + "\u00a0× " + range(1) + "\u00a0× " + range(2);
  if (v.ballRadiusDeg > 0) text += " within |r| ≤ " + formatNumber(v.ballRadiusDeg) + "°";
  std::string fixed;
  for (int a = 0; a < static_cast<int>(coordinates.size()); ++a)
    if (a != v.axes[0] && a != v.axes[1] && a != v.axes[2])
      fixed += (fixed.empty() ? "" : ", ") + fixedText(coordinates[a], v.at[a]);
  if (!fixed.empty()) text += " at " + fixed;
  return text;
}

std::string coordinateAxisLabel(const std::vector<Quantity>& coordinates, int axis) {
  return coordinates[axis].label + (coordinates[axis].unit == Unit::Degree ? " (deg)" : " (mm)");
}

ValuesText valuesText(const Mechanism& mechanism, Field field, const std::vector<double>& values,
                      int significant) {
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
  if (const std::string unit = fieldUnit(field, mechanism); !unit.empty()) t.suffix += " " + unit;
  return t;
}

std::string levelsText(const Mechanism& mechanism, Field field, const std::vector<double>& levels) {
  const ValuesText t = valuesText(mechanism, field, levels);
  std::string text = fieldLabel(field, mechanism) + " = ";
  for (std::size_t k = 0; k < t.values.size(); ++k) text += (k == 0 ? "" : ", ") + t.values[k];
  return text + t.suffix;
}

std::string defaultTitle(const Scene& scene) {
  // Each panel's phrase once, in panel order: "det D, level curves of L₁ and L₂ = …".
  std::vector<std::string> phrases;
  for (const Panel& panel : scene.panels) {
    const std::string phrase = panel.kind->titlePhrase(panel, *scene.mechanism);
    if (std::find(phrases.begin(), phrases.end(), phrase) == phrases.end())
      phrases.push_back(phrase);
  }
  std::string what;
  for (std::size_t k = 0; k < phrases.size(); ++k)
    what += (k == 0 ? "" : k + 1 == phrases.size() ? " and " : ", ") + phrases[k];
  const std::string where = std::holds_alternative<Plane>(scene.domain)
                                ? planeLabel(scene.plane(), scene.coordinates())
                                : volumeLabel(std::get<Volume>(scene.domain), scene.coordinates());
  // The convention names the orientation of a pose that has three angles; a planar family's
  // φ is its own.
  const bool angles = scene.mechanism->dof() - scene.mechanism->positionColumns() == 3;
  const std::string family =
      scene.paperFamily() ? "" : " of a " + std::string(scene.mechanism->family()) + " design";
  return what + family + " " + where +
         (angles ? ", " + std::string(scene.parametrisation->name) : "");
}

}  // namespace loci
