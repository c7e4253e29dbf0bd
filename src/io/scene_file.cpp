/// @file scene_file.cpp
#include "io/scene_file.hpp"
#include "io/sha256.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <span>

#include "figure/layout.hpp"
#include "figure/markup.hpp"
#include "io/input_error.hpp"
#include "io/manipulator_file.hpp"
#include "io/path_csv.hpp"
#include "io/toml_diagnostics.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/mechanism.hpp"

namespace loci {
namespace {

constexpr std::array kSchema{
    SceneKey{"", "title", KeyType::String, "\"\"",
             "Figure title; empty: made from every panel's fields, the domain and the "
             "parametrisation."},
    SceneKey{"", "convention", KeyType::String, "\"xyz\"",
             "Rotation parametrisation: `xyz` (R = Rx(θ1) Ry(θ2) Rz(θ3), paper eq. 4), `zyx` "
             "(R = Rz(θ3) Ry(θ2) Rx(θ1), roll-pitch-yaw), `intrinsic-abc` (R = R_a(θ1) R_b(θ2) "
             "R_c(θ3)) or `extrinsic-abc` (R = R_c(θ3) R_b(θ2) R_a(θ1)) for the twelve axis "
             "sequences abc (`xyz` = `intrinsic-xyz`, `zyx` = `extrinsic-xyz`), `tilt-torsion` "
             "(R = Rz(φ) Ry(θ) Rz(σ − φ); coordinates `phi`, `theta`, `sigma`) or `rotvec` "
             "(R = exp([r]×), the rotation vector in degrees; coordinates `r1`, `r2`, `r3`)."},
    SceneKey{"", "manipulator", KeyType::String, "\"\"",
             "Manipulator file (TOML; its keys below), relative to the scene file; empty: the "
             "paper's geometry. A design of any family; one of another family than the paper's "
             "(`spherical-3ups`) is drawn over a domain that names its free coordinates (`free`)."},
    SceneKey{"", "working_mode", KeyType::String, "\"+++\"",
             "A design whose legs' inverse kinematics has two solutions each (`spherical-3rrr`): "
             "which one, one character a leg, `+` or `-` (`+` where (u_i × w_i) · v_i > 0); "
             "every figure belongs to one working mode. Not for the other families."},
    SceneKey{"", "size", KeyType::IntegerPair, "[1000, 1400]",
             "Image width and height in pixels, each 200 to 8000. Text, lines and margins scale "
             "with the width over 1000 pixels (less when the height leaves a panel under 300 "
             "pixels at that scale), but never below half (labels 8 pixels high); each panel "
             "needs 150 pixels of height (its share of what the title leaves)."},
    SceneKey{"", "aspect", KeyType::String, "\"equal\"",
             "Contour panels: `equal`, one degree (or one mm) the same length on both axes, or "
             "`free`, the plot filling its panel; axes of two units are drawn free."},
    SceneKey{"", "colormap", KeyType::String, "\"cool-warm\"",
             "Colours of determinant surfaces, diverging about zero and colour-blind-safe: "
             "`cool-warm` (Moreland's blue–white–red) or `purple-orange` (ColorBrewer PuOr)."},
    SceneKey{"", "plane", KeyType::Table, "(plane or volume)",
             "A plane of coordinates: one fixed, the other two sampled. A scene has a `[plane]` "
             "or a `[volume]`, as its panels' kinds need."},
    SceneKey{"", "volume", KeyType::Table, "(plane or volume)",
             "A volume of coordinates: all three sampled."},
    SceneKey{"", "panels", KeyType::TableArray, "required",
             "The panels, top to bottom (row by row in a grid: `height`), one `[[panels]]` table "
             "each; 1 to 6."},
    SceneKey{"plane", "fixed", KeyType::String, "required without `free`",
             "The paper's family: the fixed coordinate, `theta1`, `theta2` or `theta3` (`phi`, "
             "`theta`, `sigma` for `tilt-torsion`; `r1`, `r2`, `r3` for `rotvec`). The free "
             "coordinates (u, v) are the other two, in increasing index order."},
    SceneKey{"plane", "value", KeyType::Number, "required without `free`",
             "The fixed coordinate's value (degrees); `rotvec`: within [−180, 180]."},
    SceneKey{"plane", "free", KeyType::StringList, "(the `fixed` form)",
             "The other form, for every family: the two free coordinates (u, v), by name in the "
             "mechanism's coordinates (`gough-stewart`: x, y, z then the convention's angles; "
             "`planar-3rpr`: x, y, phi; `spherical-3ups`: the convention's angles). Each is given "
             "its range by a key of its name (`x = [-150, 150]`, in its unit), every other "
             "coordinate its value in `at`; not with `fixed`, `value`, `u` or `v`."},
    SceneKey{"plane", "at", KeyType::Table, "required with `free`",
             "With `free`: the value of every coordinate that is not free, in its unit (mm, "
             "degrees): `at = { z = 420, theta1 = 0, theta2 = 0, theta3 = 0 }`."},
    SceneKey{"plane", "u", KeyType::NumberPair, "[0, 360]",
             "Range of the first free coordinate (degrees), increasing; `rotvec`: [−180, 180], "
             "and within it."},
    SceneKey{"plane", "v", KeyType::NumberPair, "[0, 360]",
             "Range of the second free coordinate (degrees), increasing; `rotvec`: [−180, 180], "
             "and within it."},
    SceneKey{"plane", "step", KeyType::NumberOrPair, "1",
             "Sampling step (degrees; with `free`, in the free coordinates' unit, and a list of "
             "two where their units differ), > 0; at most 4001 samples along an axis. A step "
             "that does not divide a range is reported (stderr), and the range sampled at the "
             "nearest spacing that does."},
    SceneKey{"volume", "q1", KeyType::NumberPair, "[0, 360]",
             "Range of the first coordinate (degrees), increasing; `rotvec`: [−180, 180], and "
             "within it."},
    SceneKey{"volume", "q2", KeyType::NumberPair, "[0, 360]",
             "Range of the second coordinate (degrees), increasing; `rotvec`: [−180, 180], and "
             "within it."},
    SceneKey{"volume", "q3", KeyType::NumberPair, "[0, 360]",
             "Range of the third coordinate (degrees), increasing; `rotvec`: [−180, 180], and "
             "within it."},
    SceneKey{"volume", "free", KeyType::StringList, "(q1, q2, q3)",
             "As for planes: the three free coordinates by name, each with its range in a key of "
             "its name, the others in `at`; not with `q1`, `q2` or `q3`. Without it, the paper's "
             "three angles."},
    SceneKey{"volume", "at", KeyType::Table, "required with `free`",
             "With `free`: the value of every coordinate that is not free (none when all three "
             "of a three-coordinate family are)."},
    SceneKey{"volume", "step", KeyType::NumberOrTriple, "4",
             "Sampling step (degrees; with `free`, in the free coordinates' units), > 0: one for "
             "all three coordinates, or one each (one each where their units differ); at most "
             "721 samples along an axis; reported as for planes when it does not divide a range. "
             "`rotvec`: the domain is the ball |r| ≤ 180° inside the box; samples outside it are "
             "outside the domain (hidden points in `--data`'s .vti: `vtkGhostType`)."},
    SceneKey{"panels", "kind", KeyType::String, "required",
             "The panel's kind (below: each kind's own keys and what it draws)."},
    SceneKey{"panels", "fields", KeyType::StringList, "required",
             "The fields drawn, by name (below: the fields)."},
    SceneKey{"panels", "height", KeyType::Number, "1",
             "The panel's share of the figure's height, relative to the other panels; > 0. "
             "Panels are laid out row by row in one column, or in two or three when that gives "
             "the smallest panel's shorter side 20 % more pixels; a row is as high as its "
             "tallest panel's share."},
};

constexpr int kMaxPlaneSamples = 4001;
constexpr int kMaxVolumeSamples = 721;

/// A number for a message, as short as it reads ("0.001", "360").
std::string shortNumber(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

std::string orList(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t k = 0; k < names.size(); ++k)
    s += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
  return s;
}

bool hasType(const toml::node& n, KeyType t) {
  const auto allOf = [&](auto&& predicate, std::optional<std::size_t> size) {
    const toml::array* a = n.as_array();
    if (a == nullptr || (size && a->size() != *size)) return false;
    return std::all_of(a->begin(), a->end(), predicate);
  };
  const auto isNumber = [](const toml::node& e) { return e.is_number(); };
  const auto isInteger = [](const toml::node& e) { return e.is_integer(); };
  const auto isString = [](const toml::node& e) { return e.is_string(); };
  switch (t) {
    case KeyType::String:
      return n.is_string();
    case KeyType::Number:
      return n.is_number();
    case KeyType::Integer:
      return n.is_integer();
    case KeyType::NumberPair:
      return allOf(isNumber, 2);
    case KeyType::IntegerPair:
      return allOf(isInteger, 2);
    case KeyType::NumberTriple:
      return allOf(isNumber, 3);
    case KeyType::NumberOrPair:
      return n.is_number() || allOf(isNumber, 2);
    case KeyType::NumberOrTriple:
      return n.is_number() || allOf(isNumber, 3);
    case KeyType::StringList:
      return allOf(isString, std::nullopt);
    case KeyType::NumberList:
      return allOf(isNumber, std::nullopt);
    case KeyType::PoseList:  // each pose's size is checked against the scene's coordinates
      return allOf([&](const toml::node& e) { return hasType(e, KeyType::NumberList); },
                   std::nullopt);
    case KeyType::PathFile:
      return n.is_string();
    case KeyType::Boolean:
      return n.is_boolean();
    case KeyType::Table:
      return n.is_table();
    case KeyType::TableArray:  // an empty array too: the reader says it has no tables
      return n.is_array() && (n.as_array()->empty() || n.is_array_of_tables());
  }
  return false;
}

std::vector<SceneKey> commonKeys(std::string_view table) {
  std::vector<SceneKey> keys;
  for (const SceneKey& k : kSchema)
    if (k.table == table) keys.push_back(k);
  return keys;
}

/// Checks one table's keys against `allowed`: unknown keys, wrong types, non-finite numbers,
/// missing required keys. `path` is the table's path in messages ("plane", "panels[1]").
/// `elsewhere(key)` may say where an unknown key belongs instead.
void checkKeys(const toml::table& table, std::span<const SceneKey> allowed, const std::string& path,
               const toml::source_region& where, TomlDiagnostics& d,
               const std::function<std::string(std::string_view)>& elsewhere = {}) {
  const auto fullName = [&](std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  };
  for (const auto& [key, value] : table) {
    const std::string_view name = key.str();
    const auto spec = std::find_if(allowed.begin(), allowed.end(),
                                   [&](const SceneKey& k) { return k.key == name; });
    if (spec == allowed.end()) {
      if (const std::string instead = elsewhere ? elsewhere(name) : ""; !instead.empty()) {
        d.error(key.source(), fullName(name) + ": " + instead);
        continue;
      }
      std::string known;
      for (const SceneKey& k : allowed) known += (known.empty() ? "" : ", ") + std::string(k.key);
      d.error(key.source(), "unknown key '" + fullName(name) + "' (known here: " + known + ")");
      continue;
    }
    if (!hasType(value, spec->type)) {
      d.error(value.source(), fullName(name) + ": expected " + std::string(typeText(spec->type)) +
                                  ", got " + std::string(typeName(value)));
      continue;
    }
    const auto checkFinite = [&](const toml::node& n, const std::string& what) {
      if (const auto x = n.value<double>(); n.is_floating_point() && x && !std::isfinite(*x))
        d.error(n.source(), what + ": must be finite");
    };
    if (const toml::array* a = value.as_array(); a && spec->type != KeyType::TableArray) {
      for (std::size_t k = 0; k < a->size(); ++k)
        checkFinite(*a->get(k), fullName(name) + "[" + std::to_string(k) + "]");
    } else {
      checkFinite(value, fullName(name));
    }
  }
  for (const SceneKey& k : allowed)
    if (k.defaultValue == "required" && !table.contains(k.key))
      d.error(where, "missing key '" + fullName(k.key) + "' (" + std::string(k.meaning) + ")");
}

/// The keys `keys` of a table that has them all in one of its forms: each missing one reported
/// with its meaning from the schema.
void requireKeys(const toml::table& table, const std::string& path,
                 std::initializer_list<std::string_view> keys, TomlDiagnostics& d) {
  for (std::string_view key : keys)
    if (!table.contains(key))
      for (const SceneKey& k : kSchema)
        if (k.table == path && k.key == key)
          d.error(table.source(), "missing key '" + path + "." + std::string(key) + "' (" +
                                      std::string(k.meaning) + ")");
}

double number(const toml::node* n, double fallback) {
  return n ? n->value<double>().value_or(fallback) : fallback;
}

std::array<double, 2> pair(const toml::node* n, std::array<double, 2> fallback) {
  if (n == nullptr || !n->is_array() || n->as_array()->size() != 2) return fallback;
  const toml::array& a = *n->as_array();
  return {a[0].value<double>().value_or(fallback[0]), a[1].value<double>().value_or(fallback[1])};
}

SourcePosition positionOf(const toml::source_region& r) {
  return {static_cast<int>(r.begin.line), static_cast<int>(r.begin.column)};
}

/// Checks a range `r` of table key `name` ("plane.u") and its grid at `step`: increasing, at
/// most `maxSamples` samples; notes a step that does not divide it.
/// A parametrisation confined to a ball (`rotvec`) takes ranges within ±its radius.
void checkRange(const toml::table& t, const std::string& table, const char* key,
                const std::array<double, 2>& r, double step, int maxSamples,
                const Parametrisation& c, TomlDiagnostics& d, std::vector<std::string>& notes,
                std::string_view unit = "°") {
  const std::string name = table + "." + key;
  const toml::node* rangeNode = t.get(key);
  const std::string given = "[" + shortNumber(r[0]) + ", " + shortNumber(r[1]) + "]";
  if (rangeNode && std::isfinite(r[0]) && std::isfinite(r[1]) && !(r[1] > r[0])) {
    d.error(rangeNode->source(), name + ": the range must increase, got " + given);
    return;
  }
  if (const double radius = c.ballRadiusDeg();
      rangeNode && radius > 0 && (r[0] < -radius || r[1] > radius)) {
    d.error(rangeNode->source(), name + ": " + std::string(c.name) + " coordinates lie within [" +
                                     shortNumber(-radius) + ", " + shortNumber(radius) +
                                     "] (|r| ≤ " + shortNumber(radius) + "°), got " + given);
    return;
  }
  if (!(step > 0) || !(r[1] > r[0])) return;
  const double samples = std::round((r[1] - r[0]) / step) + 1;  // as samplesAlong counts them
  const toml::node* stepNode = t.get("step");
  if (!(samples <= maxSamples)) {  // true for nan and inf too
    const toml::node* at = stepNode ? stepNode : rangeNode;
    d.error(at ? at->source() : t.source(),
            name + " at a step of " + shortNumber(step) + std::string(unit) + " gives " +
                (samples < 1e15 ? shortNumber(samples) : std::string("more than 1e15")) +
                " samples; at most " + std::to_string(maxSamples) + " along an axis");
    return;
  }
  const int count = samplesAlong(r, step);
  const double spacing = (r[1] - r[0]) / (count - 1);
  if (std::abs(spacing - step) > 1e-9 * step) {
    const std::string u(unit);
    char note[256];
    std::snprintf(note, sizeof note,
                  "%s: %d samples at %.6g%s, as %g%s is not a multiple of the step %g%s",
                  name.c_str(), count, spacing, u.c_str(), r[1] - r[0], u.c_str(), step, u.c_str());
    notes.push_back(note);
  }
}

void readPlane(const toml::table& t, const Parametrisation& c, Plane& plane, TomlDiagnostics& d,
               std::vector<std::string>& notes) {
  int fixedAxis = 0;
  if (const toml::node* fixed = t.get("fixed"); fixed && fixed->is_string()) {
    const std::string name = fixed->value<std::string>().value_or("");
    std::vector<std::string> keys;
    for (const Coordinate& q : c.coordinates) keys.emplace_back(q.key);
    const auto it = std::find(keys.begin(), keys.end(), name);
    if (it == keys.end())
      d.error(fixed->source(), "plane.fixed: expected " + orList(keys) + ", got '" + name + "'" +
                                   (c.name == defaultParametrisation().name
                                        ? ""
                                        : " (convention " + std::string(c.name) + ")"));
    else
      fixedAxis = static_cast<int>(it - keys.begin());
  }
  plane.fix(fixedAxis, number(t.get("value"), 0));
  if (const toml::node* value = t.get("value"); value && value->is_number()) {
    if (const double radius = c.ballRadiusDeg();
        radius > 0 && std::abs(plane.fixedValue()) > radius)
      d.error(value->source(), "plane.value: " + std::string(c.name) + " coordinates lie within [" +
                                   shortNumber(-radius) + ", " + shortNumber(radius) + "] (|r| ≤ " +
                                   shortNumber(radius) + "°), got " +
                                   shortNumber(plane.fixedValue()));
  }
  plane.uRange = pair(t.get("u"), c.coordinates[plane.uAxis()].defaultRangeDeg);
  plane.vRange = pair(t.get("v"), c.coordinates[plane.vAxis()].defaultRangeDeg);
  const toml::node* stepNode = t.get("step");
  const std::array<double, 2> steps =
      stepNode && stepNode->is_array() ? pair(stepNode, {1, 1}) : std::array{1.0, 1.0};
  plane.step = stepNode && stepNode->is_array() ? steps[0] : number(stepNode, 1);
  if (stepNode && stepNode->is_array()) plane.vStep = steps[1];
  if (stepNode && hasType(*stepNode, KeyType::NumberOrPair) &&
      !(plane.step > 0 && (plane.vStep > 0 || !stepNode->is_array()))) {
    d.error(stepNode->source(), "plane.step: must be > 0 degrees, got " +
                                    (stepNode->is_array() ? "[" + shortNumber(steps[0]) + ", " +
                                                                shortNumber(steps[1]) + "]"
                                                          : shortNumber(plane.step)));
    return;
  }
  checkRange(t, "plane", "u", plane.uRange, plane.step, kMaxPlaneSamples, c, d, notes);
  checkRange(t, "plane", "v", plane.vRange, plane.vStep > 0 ? plane.vStep : plane.step,
             kMaxPlaneSamples, c, d, notes);
  // A chart confined to a ball: the plane's domain is the disc in which it meets the ball.
  if (const double radius = c.ballRadiusDeg();
      radius > 0 && std::abs(plane.fixedValue()) <= radius) {
    plane.discRadiusDeg = std::sqrt(radius * radius - plane.fixedValue() * plane.fixedValue());
    // The nearest point of the box to the centre must lie inside the disc, strictly: a plane
    // that meets the ball in a point, or a box beyond the disc, has no domain to draw.
    const double nu = std::clamp(0.0, plane.uRange[0], plane.uRange[1]);
    const double nv = std::clamp(0.0, plane.vRange[0], plane.vRange[1]);
    bool sampleInside = false;
    for (int j = 0; j < plane.vCount() && !sampleInside; ++j)
      for (int i = 0; i < plane.uCount() && !sampleInside; ++i)
        sampleInside = plane.contains(plane.u(i), plane.v(j));
    if (!(nu * nu + nv * nv < plane.discRadiusDeg * plane.discRadiusDeg) || !sampleInside)
      d.error(t.source(), "plane: the plane " + std::string(c.coordinates[plane.fixedAxis()].key) +
                              " = " + shortNumber(plane.fixedValue()) + " meets the ball |r| ≤ " +
                              shortNumber(radius) + "° in a disc of radius " +
                              shortNumber(plane.discRadiusDeg) +
                              "°, which holds no sample of the plane's ranges");
  }
}

void readVolume(const toml::table& t, const Parametrisation& c, Volume& volume, TomlDiagnostics& d,
                std::vector<std::string>& notes) {
  const char* const keys[3] = {"q1", "q2", "q3"};
  for (int k = 0; k < 3; ++k)
    volume.ranges[k] = pair(t.get(keys[k]), c.coordinates[k].defaultRangeDeg);
  volume.ballRadiusDeg = c.ballRadiusDeg();
  // One step for all three, or one each.
  const toml::node* stepNode = t.get("step");
  if (const toml::array* steps = stepNode ? stepNode->as_array() : nullptr) {
    if (steps->size() == 3)
      for (int k = 0; k < 3; ++k) volume.step[k] = steps->get(k)->value<double>().value_or(4);
  } else {
    volume.step.fill(number(stepNode, 4));
  }
  if (stepNode && hasType(*stepNode, KeyType::NumberOrTriple)) {
    bool positive = true;
    for (int k = 0; k < 3; ++k) positive = positive && volume.step[k] > 0;
    if (!positive) {
      std::string given = stepNode->is_number() ? shortNumber(volume.step[0]) : "[";
      if (!stepNode->is_number())
        for (int k = 0; k < 3; ++k) given += shortNumber(volume.step[k]) + (k < 2 ? ", " : "]");
      d.error(stepNode->source(), "volume.step: must be > 0 degrees, got " + given);
      return;
    }
  }
  for (int k = 0; k < 3; ++k)
    checkRange(t, "volume", keys[k], volume.ranges[k], volume.step[k], kMaxVolumeSamples, c, d,
               notes);
}

/// A domain's free form (`free`, ranges by name, `at`), read for any family: the free
/// coordinates' indices in the mechanism's order, every other one's value, each free one's range
/// and step. `ok` is false when something was reported.
struct FreeDomain {
  std::vector<int> axes;
  std::array<double, kMaxDof> at{};
  std::vector<std::array<double, 2>> ranges;
  std::vector<double> steps;
  bool ok = false;
};

std::string unitText(Unit u) {
  return u == Unit::Degree ? "°" : " mm";
}

std::string unitName(Unit u) {
  return u == Unit::Degree ? "degrees" : "mm";
}

FreeDomain readFreeDomain(const toml::table& t, const std::string& table, int freeCount,
                          const Scene& scene, int maxSamples, double defaultStep,
                          TomlDiagnostics& d, std::vector<std::string>& notes) {
  FreeDomain out;
  const std::vector<Quantity> coordinates = scene.coordinates();
  std::vector<std::string> names;
  for (const Quantity& q : coordinates) names.push_back(q.name);
  const std::string known = " (the coordinates of a " + std::string(scene.mechanism->family()) +
                            " design: " + orList(names) + ")";
  const auto indexOf = [&](std::string_view name) {
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  bool ok = true;
  // The other form's keys.
  const std::vector<std::string> otherForm =
      table == "plane" ? std::vector<std::string>{"fixed", "value", "u", "v"}
                       : std::vector<std::string>{"q1", "q2", "q3"};
  for (const std::string& k : otherForm)
    if (const toml::node* n = t.get(k); n && indexOf(k) == static_cast<int>(names.size())) {
      d.error(n->source(), table + "." + k + ": a [" + table +
                               "] that names its free coordinates (`free`) gives each its range "
                               "by name and every other coordinate's value in `at`, not `" +
                               k + "`");
      ok = false;
    }
  const toml::node* freeNode = t.get("free");
  if (!hasType(*freeNode, KeyType::StringList)) {
    d.error(freeNode->source(), table +
                                    ".free: expected [string, ...] (the free coordinates' "
                                    "names), got " +
                                    std::string(typeName(*freeNode)) + known);
    return out;
  }
  const toml::array& free = *freeNode->as_array();
  if (static_cast<int>(free.size()) != freeCount) {
    d.error(freeNode->source(), table + ".free: a " + table + " has " + std::to_string(freeCount) +
                                    " free coordinates, got " + std::to_string(free.size()) +
                                    known);
    return out;
  }
  for (std::size_t k = 0; k < free.size(); ++k) {
    const std::string name = free[k].value<std::string>().value_or("");
    const int axis = indexOf(name);
    if (axis == static_cast<int>(names.size())) {
      d.error(free[k].source(), table + ".free[" + std::to_string(k) + "]: '" + name +
                                    "' is not a coordinate" + known);
      ok = false;
    } else if (std::find(out.axes.begin(), out.axes.end(), axis) != out.axes.end()) {
      d.error(free[k].source(),
              table + ".free[" + std::to_string(k) + "]: '" + name + "' is named twice");
      ok = false;
    } else {
      out.axes.push_back(axis);
    }
  }
  if (!ok) return out;
  // The keys of this form: free, at, step and the free coordinates' ranges.
  for (const auto& [key, value] : t) {
    const std::string_view name = key.str();
    if (name == "free" || name == "at" || name == "step" ||
        std::find(otherForm.begin(), otherForm.end(), name) != otherForm.end())
      continue;
    const int axis = indexOf(name);
    if (std::find(out.axes.begin(), out.axes.end(), axis) == out.axes.end()) {
      std::string here = "free, at, step";
      for (int a : out.axes) here += ", " + names[a];
      d.error(key.source(),
              "unknown key '" + table + "." + std::string(name) + "' (known here: " + here +
                  (axis < static_cast<int>(names.size())
                       ? "; " + std::string(name) + " is not free: its value goes in `at`"
                       : "") +
                  ")");
      ok = false;
    }
  }
  for (int a : out.axes) {
    const toml::node* n = t.get(names[a]);
    if (n == nullptr) {
      d.error(t.source(), "missing key '" + table + "." + names[a] +
                              "' (the range of the free "
                              "coordinate " +
                              names[a] + ", in " + unitName(coordinates[a].unit) + ")");
      ok = false;
    } else if (!hasType(*n, KeyType::NumberPair)) {
      d.error(n->source(), table + "." + names[a] + ": expected [number, number], got " +
                               std::string(typeName(*n)));
      ok = false;
    } else {
      const std::array<double, 2> r = pair(n, {0, 0});
      if (!std::isfinite(r[0]) || !std::isfinite(r[1])) {
        d.error(n->source(), table + "." + names[a] + ": must be finite");
        ok = false;
      }
      out.ranges.push_back(r);
    }
  }
  // Every other coordinate's value.
  const toml::node* atNode = t.get("at");
  const bool allFree = static_cast<int>(names.size()) == freeCount;
  if (atNode == nullptr && allFree) {
    // Every coordinate free (a volume of a three-coordinate family): nothing to fix.
  } else if (atNode == nullptr || !atNode->is_table()) {
    std::string others;
    for (std::size_t a = 0; a < names.size(); ++a)
      if (std::find(out.axes.begin(), out.axes.end(), static_cast<int>(a)) == out.axes.end())
        others += (others.empty() ? "" : ", ") + names[a];
    if (atNode == nullptr)
      d.error(t.source(), "missing key '" + table +
                              ".at' (the value of every coordinate that is "
                              "not free: " +
                              others + ")");
    else
      d.error(atNode->source(), table + ".at: expected a table, as { " + names[0] +
                                    " = 0, … }, got " + std::string(typeName(*atNode)));
    return out;
  }
  std::vector<bool> given(names.size(), false);
  const toml::table empty;
  for (const auto& [key, value] : atNode ? *atNode->as_table() : empty) {
    const std::string name(key.str());
    const int axis = indexOf(name);
    const std::string where = table + ".at." + name;
    if (axis == static_cast<int>(names.size())) {
      d.error(key.source(), where + ": '" + name + "' is not a coordinate" + known);
      ok = false;
    } else if (std::find(out.axes.begin(), out.axes.end(), axis) != out.axes.end()) {
      d.error(key.source(), where + ": " + name +
                                " is free (named in `free`): give it a range, "
                                "not a value");
      ok = false;
    } else if (!value.is_number()) {
      d.error(value.source(), where + ": expected a number (" + unitName(coordinates[axis].unit) +
                                  "), got " + std::string(typeName(value)));
      ok = false;
    } else if (const double x = value.value<double>().value_or(0); !std::isfinite(x)) {
      d.error(value.source(), where + ": must be finite");
      ok = false;
    } else {
      out.at[axis] = x;
      given[axis] = true;
    }
  }
  for (std::size_t a = 0; a < names.size(); ++a)
    if (!given[a] &&
        std::find(out.axes.begin(), out.axes.end(), static_cast<int>(a)) == out.axes.end() && ok) {
      d.error(atNode ? atNode->source() : t.source(),
              table + ".at: missing " + names[a] +
                  " (every coordinate that is not free has its value here)");
      ok = false;
    }
  // The steps: one for all, or one each; one each where the units differ.
  const toml::node* stepNode = t.get("step");
  out.steps.assign(freeCount, defaultStep);
  bool unitsDiffer = false;
  for (int a : out.axes)
    unitsDiffer = unitsDiffer || coordinates[a].unit != coordinates[out.axes[0]].unit;
  std::string each;
  for (int a : out.axes)
    each += (each.empty() ? "" : ", ") + names[a] + " in " + unitName(coordinates[a].unit);
  if (stepNode && !stepNode->is_number() &&
      !hasType(*stepNode, freeCount == 2 ? KeyType::NumberOrPair : KeyType::NumberOrTriple)) {
    d.error(stepNode->source(), table + ".step: expected a number or a list of " +
                                    std::to_string(freeCount) + " numbers, got " +
                                    std::string(typeName(*stepNode)));
    return out;
  }
  if (stepNode == nullptr && unitsDiffer) {
    d.error(t.source(), "missing key '" + table + ".step': the free coordinates' units differ (" +
                            each + "): give one step each, as a list of " +
                            std::to_string(freeCount));
    ok = false;
  } else if (stepNode && stepNode->is_number()) {
    out.steps.assign(freeCount, stepNode->value<double>().value_or(0));
    if (unitsDiffer) {
      d.error(stepNode->source(), table + ".step: the free coordinates' units differ (" + each +
                                      "): give one step each, as a list of " +
                                      std::to_string(freeCount));
      ok = false;
    }
  } else if (stepNode && stepNode->is_array()) {
    const toml::array& a = *stepNode->as_array();
    if (static_cast<int>(a.size()) != freeCount) {
      d.error(stepNode->source(),
              table + ".step: one step for all free coordinates, or one each (" +
                  std::to_string(freeCount) + "), got " + std::to_string(a.size()));
      return out;
    }
    for (int k = 0; k < freeCount; ++k) out.steps[k] = a[k].value<double>().value_or(0);
  }
  for (int k = 0; k < freeCount && ok; ++k)
    if (!(out.steps[k] > 0)) {
      d.error(stepNode ? stepNode->source() : t.source(),
              table + ".step: must be > 0, got " + shortNumber(out.steps[k]) +
                  unitText(coordinates[out.axes[k]].unit));
      ok = false;
    }
  if (!ok || out.ranges.size() != out.axes.size()) return out;
  for (int k = 0; k < freeCount; ++k) {
    const std::string name = names[out.axes[k]];
    checkRange(t, table, name.c_str(), out.ranges[k], out.steps[k], maxSamples,
               defaultParametrisation(), d, notes, unitText(coordinates[out.axes[k]].unit));
  }
  out.ok = true;
  return out;
}

/// The value of a kind's own key, as the Panel keeps it.
PanelValue panelValue(const toml::node& n, KeyType type) {
  PanelValue v;
  v.at = positionOf(n.source());
  switch (type) {
    case KeyType::String:
      v.value = n.value<std::string>().value_or("");
      break;
    case KeyType::Boolean:
      v.value = n.value<bool>().value_or(false);
      break;
    case KeyType::NumberPair:
    case KeyType::NumberTriple:
    case KeyType::NumberList: {
      std::vector<double> numbers;
      for (const toml::node& e : *n.as_array()) numbers.push_back(e.value<double>().value_or(0));
      v.value = numbers;
      break;
    }
    case KeyType::StringList: {
      std::vector<std::string> texts;
      for (const toml::node& e : *n.as_array())
        texts.push_back(e.value<std::string>().value_or(""));
      v.value = texts;
      break;
    }
    case KeyType::PoseList: {
      std::vector<double> numbers;
      v.rows = n.as_array()->size();
      for (const toml::node& pose : *n.as_array())
        for (const toml::node& e : *pose.as_array())
          numbers.push_back(e.value<double>().value_or(0));
      v.value = numbers;
      break;
    }
    default:
      v.value = n.value<double>().value_or(0);
      break;
  }
  return v;
}

/// Whether every pose of a list of poses (`marks`) has as many coordinates as the scene's
/// mechanism; each one that has not is reported, naming the coordinates.
bool posesOfTheScene(const toml::node& n, const std::string& path, const Scene& scene,
                     TomlDiagnostics& d) {
  const std::vector<Quantity> names = scene.coordinates();
  std::string list;
  for (const Quantity& q : names) list += (list.empty() ? "" : " ") + q.name;
  bool all = true;
  std::size_t k = 0;
  for (const toml::node& pose : *n.as_array()) {
    const std::size_t size = pose.as_array()->size();
    if (size != names.size()) {
      d.error(pose.source(), path + "[" + std::to_string(k) + "]: a pose of " +
                                 std::to_string(names.size()) + " coordinates (" + list +
                                 "), got " + std::to_string(size));
      all = false;
    }
    ++k;
  }
  return all;
}

/// A path file named by a panel's key, read with the scene's convention, relative to the scene
/// file, and kept as its rows (t and the scene's coordinates, flat) and, for the figure's
/// provenance, as the file and its SHA-256 in scene.pathFiles; false (reported) when it cannot be.
bool readPathOption(const toml::node& n, const std::string& path, Scene& scene, Panel& panel,
                    TomlDiagnostics& d) {
  const std::string name = n.value<std::string>().value_or("");
  const std::filesystem::path file =
      std::filesystem::path(scene.file).parent_path() / std::filesystem::path(name);
  try {
    // Rows of t and the scene's coordinates, flat.
    PosePathFile loaded;
    if (scene.paperFamily()) {
      const PathFile paper = readPathCsv(file, *scene.parametrisation);
      loaded.columns = paper.columns;
      for (const PathRow& row : paper.rows) loaded.rows.push_back({row.t, row.values});
    } else {
      loaded = readPosePathCsv(file, *scene.mechanism, *scene.parametrisation);
    }
    if (loaded.columns != PathColumns::Coordinates) {
      d.error(n.source(), path + ": " + file.string() + " is a path of " +
                              (loaded.columns == PathColumns::Lengths ? "lengths" : "actuators") +
                              "; a figure draws a path of coordinates "
                              "(its poses do not depend on an assembly mode)");
      return false;
    }
    PanelValue v;
    v.at = positionOf(n.source());
    std::vector<double> rows;
    for (const PoseRow& row : loaded.rows) {
      rows.push_back(row.t);
      rows.insert(rows.end(), row.coordinates.data(),
                  row.coordinates.data() + row.coordinates.size());
    }
    v.value = rows;
    panel.options.emplace(path.substr(path.rfind('.') + 1), v);
    scene.pathFiles.push_back({path, file.string(), sha256OfFile(file)});
    return true;
  } catch (const std::runtime_error& e) {  // an InputError, or sha256OfFile's: gone since read
    d.error(n.source(), path + ": " + e.what());
    return false;
  }
}

/// The poses of a panel's marks and paths lie in the scene's domain: in a plane, at its fixed
/// coordinate's value (a path that left the plane would cross loci the panel does not show)
/// and within its ranges; in a volume, within its ranges (and the rotation vector's ball).
void checkPointsInDomain(const toml::table& t, const std::string& path, const Scene& scene,
                         const Panel& panel, TomlDiagnostics& d) {
  std::vector<std::string> names;
  for (const Quantity& q : scene.coordinates()) names.push_back(q.name);
  const std::size_t count = names.size();
  for (const SceneKey& k : panel.declaration->keys) {
    if (k.type != KeyType::PoseList && k.type != KeyType::PathFile) continue;
    const auto it = panel.options.find(k.key);
    if (it == panel.options.end()) continue;
    const std::vector<double>& flat = std::get<std::vector<double>>(it->second.value);
    const std::size_t stride = k.type == KeyType::PathFile ? 1 + count : count;
    const std::size_t offset = stride - count;
    const toml::node* n = t.get(k.key);
    for (std::size_t at = 0; at + stride <= flat.size(); at += stride) {
      const std::span<const double> q(&flat[at + offset], count);
      const std::string which =
          path + "." + std::string(k.key) +
          (k.type == KeyType::PathFile
               ? " (row " + std::to_string(at / stride + 1) + ", t = " + shortNumber(flat[at]) + ")"
               : "[" + std::to_string(at / stride) + "]");
      std::string pose = "(";
      for (std::size_t j = 0; j < count; ++j) pose += (j ? ", " : "") + shortNumber(q[j]);
      pose += ")";
      std::string problem;
      const auto outside = [&](int axis, const std::array<double, 2>& range) {
        const double slack = 1e-9 * (1 + std::abs(range[1] - range[0]));
        if (q[axis] < range[0] - slack || q[axis] > range[1] + slack)
          problem = names[axis] + " = " + shortNumber(q[axis]) + " is outside the range " +
                    shortNumber(range[0]) + " to " + shortNumber(range[1]);
      };
      // Every coordinate the domain holds fixed at its value.
      const auto offTheSlice = [&](const auto& free, const std::array<double, kMaxDof>& values,
                                   const char* what) {
        for (std::size_t j = 0; j < count && problem.empty(); ++j) {
          if (std::find(free.begin(), free.end(), static_cast<int>(j)) != free.end()) continue;
          if (std::abs(q[j] - values[j]) > 1e-9 * (1 + std::abs(values[j])))
            problem = names[j] + " = " + shortNumber(q[j]) + ", not the " + what + "'s " +
                      shortNumber(values[j]) +
                      (k.type == KeyType::PathFile
                           ? std::string(": a path drawn on a ") + what + " must lie in it" +
                                 (std::string(what) == "plane" ? " (draw it on a volume)" : "")
                           : std::string(": a mark must lie in the ") + what);
        }
      };
      if (const Plane* p = std::get_if<Plane>(&scene.domain)) {
        offTheSlice(p->axes, p->at, "plane");
        if (problem.empty()) outside(p->uAxis(), p->uRange), outside(p->vAxis(), p->vRange);
        if (problem.empty() && count == 3 &&
            !p->contains(q[p->uAxis()] * (1 - 1e-12), q[p->vAxis()] * (1 - 1e-12)))
          problem = "|r| = " + shortNumber(Vec3(q[0], q[1], q[2]).norm()) +
                    "° is outside the ball of radius " +
                    shortNumber(std::hypot(p->discRadiusDeg, p->fixedValue())) + "°";
      } else if (const Volume* v = std::get_if<Volume>(&scene.domain)) {
        offTheSlice(v->axes, v->at, "volume");
        for (int k = 0; k < 3 && problem.empty(); ++k) outside(v->axes[k], v->ranges[k]);
        const double norm = count == 3 ? Vec3(q[0], q[1], q[2]).norm() : 0;
        if (problem.empty() && v->ballRadiusDeg > 0 && norm > v->ballRadiusDeg * (1 + 1e-12))
          problem = "|r| = " + shortNumber(norm) + "° is outside the ball of radius " +
                    shortNumber(v->ballRadiusDeg) + "°";
      }
      if (!problem.empty()) {
        d.error(n ? n->source() : t.source(), which + ": " + pose + ": " + problem);
        return;
      }
    }
  }
}

/// One [[panels]] table. `designRead`: whether the scene's manipulator file was read (when it was
/// not, its problem is reported, and the poses of marks and paths, which are of its coordinates,
/// are not read).
void readPanel(const toml::table& t, const std::string& path, Scene& scene, PanelDeclarations kinds,
               Panel& panel, TomlDiagnostics& d, bool designRead) {
  panel.at = positionOf(t.source());
  const toml::node* kindNode = t.get("kind");
  if (kindNode && kindNode->is_string()) {
    const std::string k = kindNode->value<std::string>().value_or("");
    std::vector<std::string> names;
    for (const PanelDeclaration* kind : kinds) {
      names.emplace_back(kind->name);
      if (kind->name == k) panel.declaration = kind;
    }
    if (panel.declaration == nullptr)
      d.error(kindNode->source(), path + ".kind: expected " + orList(names) + ", got '" + k + "'");
    // A design with working modes has zeros without a sign change and poses out of reach,
    // which loci finds and draws over planes (contour panels) and volumes (isosurface panels):
    // a surface panel's height field would hide them.
    if (panel.declaration && k == "surface" && designRead &&
        !scene.mechanism->workingMode().empty())
      d.error(kindNode->source(),
              path + ".kind: a " + std::string(scene.mechanism->family()) +
                  " design is drawn in contour and isosurface panels, not in a surface panel: "
                  "its determinants touch zero without changing sign (the Agile Eye's singular "
                  "points) and some poses are out of its reach, which a height field would not "
                  "show");
  }
  // The keys allowed here: the common ones and, once the kind is known, its own.
  std::vector<SceneKey> allowed = commonKeys("panels");
  if (panel.declaration)
    for (const SceneKey& k : panel.declaration->keys) allowed.push_back(k);
  const auto elsewhere = [&](std::string_view key) -> std::string {
    if (panel.declaration == nullptr) return "";
    for (const PanelDeclaration* other : kinds)
      for (const SceneKey& k : other->keys)
        if (k.key == key)
          return "only " + std::string(other->name) + " panels have " + std::string(key) +
                 " (this is a " + std::string(panel.declaration->name) + " panel)";
    return "";
  };
  checkKeys(t, allowed, path, t.source(), d, elsewhere);

  bool fieldsRead = false;
  if (const toml::node* fields = t.get("fields"); fields && hasType(*fields, KeyType::StringList)) {
    const toml::array& a = *fields->as_array();
    for (std::size_t k = 0; k < a.size(); ++k) {
      const std::string name = a[k].value<std::string>().value_or("");
      if (const auto f = fieldFromName(name); f && !hasField(*scene.mechanism, *f))
        d.error(a[k].source(), path + ".fields[" + std::to_string(k) + "]: a " +
                                   std::string(scene.mechanism->family()) + " design has no " +
                                   name + " (its fields: " + fieldNamesOf(*scene.mechanism) + ")");
      else if (f)
        panel.fields.push_back(*f);
      else
        d.error(a[k].source(), path + ".fields[" + std::to_string(k) + "]: unknown field '" + name +
                                   "' (known: " + fieldNames() + ")");
    }
    if (panel.fields.size() == a.size() && a.empty())
      d.error(fields->source(), path + ".fields: at least one field");
    fieldsRead = panel.fields.size() == a.size() && !a.empty();
  }
  panel.height = number(t.get("height"), 1);
  if (const toml::node* n = t.get("height"); n && n->is_number() && !(panel.height > 0))
    d.error(n->source(), path + ".height: must be > 0");
  if (panel.declaration == nullptr) return;
  bool optionsRead = true;
  for (const SceneKey& k : panel.declaration->keys)
    if (const toml::node* n = t.get(k.key)) {
      if (!hasType(*n, k.type)) {
        optionsRead = false;
      } else if (!designRead && (k.type == KeyType::PathFile || k.type == KeyType::PoseList)) {
        optionsRead = false;  // poses of coordinates the scene cannot know
      } else if (k.type == KeyType::PathFile) {
        optionsRead =
            readPathOption(*n, path + "." + std::string(k.key), scene, panel, d) && optionsRead;
      } else if (k.type == KeyType::PoseList &&
                 !posesOfTheScene(*n, path + "." + std::string(k.key), scene, d)) {
        optionsRead = false;
      } else {
        panel.options.emplace(std::string(k.key), panelValue(*n, k.type));
      }
    }
  if (!fieldsRead || !optionsRead) return;  // already reported
  if (!scene.paperFamily()) {
    // What figures of the other families draw so far: the fields, levels, paths and marks; the
    // rest is the paper's family's alone.
    const std::string family(scene.mechanism->family());
    const auto refuse = [&](std::string_view key, const std::string& why) {
      const toml::node* n = t.get(key);
      d.error(n ? n->source() : t.source(), path + "." + std::string(key) + ": " + why);
    };
    if (panel.fields == std::vector<Field>{Field::L1, Field::L2, Field::L3})
      refuse("fields", "the three lengths' common points are found for the paper's family only");
    if (panel.text("space", "coordinates") == "lengths")
      refuse("space", "surfaces at their actuator lengths are drawn for the paper's family only");
  }
  panel.declaration->check(panel, [&](std::string_view key, const std::string& message) {
    const toml::node* n = key.empty() ? nullptr : t.get(key);
    d.error(n ? n->source() : t.source(),
            path + (key.empty() ? "" : "." + std::string(key)) + ": " + message);
  });
}

/// The number of UTF-8 code points in `text` (toml++ counts columns in code points).
std::size_t codePoints(std::string_view text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

/// A string drawn as markup (figure/markup.hpp) whose braces do not balance is refused, at the
/// line and column of the offending character. The column is exact for a string on one line
/// written without escapes (its source as long as its text and two quotes); otherwise the
/// string's own position is given, and the character's place in it.
void checkMarkup(const toml::node& node, std::string_view key, TomlDiagnostics& d) {
  const std::string text = node.value<std::string>().value_or("");
  const std::optional<MarkupProblem> problem = markupProblem(text);
  if (!problem) return;
  const toml::source_region& at = node.source();
  const std::size_t before = codePoints(std::string_view(text).substr(0, problem->offset));
  const bool verbatim =
      at.begin.line == at.end.line && at.end.column - at.begin.column == codePoints(text) + 2;
  toml::source_region where = at;
  std::string place;
  if (verbatim)
    where.begin.column = static_cast<toml::source_index>(at.begin.column + 1 + before);
  else
    place = " (character " + std::to_string(before + 1) + " of the string)";
  d.error(where, std::string(key) + ": unbalanced markup" + place + ": " + problem->message +
                     " in \"" + text + "\" (scenes/README.md, \"Markup\")");
}

/// The height a scene needs, for a message: sizes above 8000 pixels are not allowed.
std::string heightText(double needed) {
  if (!(needed <= 8000))  // nan too
    return "more than the 8000 pixels of height allowed (the panels' heights are too unequal)";
  return std::to_string(static_cast<int>(std::ceil(needed))) + " of height";
}

LoadedScene readScene(const toml::table& root, const std::filesystem::path& file,
                      PanelDeclarations kinds, TomlDiagnostics& d) {
  checkKeys(root, commonKeys(""), "", toml::source_region{}, d);

  LoadedScene loaded;
  Scene& scene = loaded.scene;
  scene.file = file.string();
  scene.name = file.stem().string();
  scene.title = root["title"].value<std::string>().value_or("");
  if (const toml::node* title = root.get("title"); title && title->is_string())
    checkMarkup(*title, "title", d);

  if (const toml::node* c = root.get("convention"); c && c->is_string()) {
    const std::string name = c->value<std::string>().value_or("");
    if (const Parametrisation* parametrisation = findParametrisation(name))
      scene.parametrisation = parametrisation;
    else
      d.error(c->source(), "convention: unknown convention '" + name +
                               "' (known: " + parametrisationNames() + ")");
  }

  if (const toml::node* c = root.get("colormap"); c && c->is_string()) {
    const std::string name = c->value<std::string>().value_or("");
    if (name == "cool-warm")
      scene.colourMap = ColourMap::CoolWarm;
    else if (name == "purple-orange")
      scene.colourMap = ColourMap::PurpleOrange;
    else
      d.error(c->source(),
              "colormap: unknown colour map '" + name + "' (known: cool-warm, purple-orange)");
  }

  if (const toml::node* a = root.get("aspect"); a && a->is_string()) {
    const std::string name = a->value<std::string>().value_or("");
    if (name == "equal" || name == "free")
      scene.equalAspect = name == "equal";
    else
      d.error(a->source(), "aspect: expected equal or free, got '" + name + "'");
  }

  if (const toml::node* n = root.get("size"); n && hasType(*n, KeyType::IntegerPair)) {
    const toml::array& a = *n->as_array();
    for (int k = 0; k < 2; ++k) {
      const int64_t pixels = a[k].value<int64_t>().value_or(0);
      if (pixels < 200 || pixels > 8000)
        d.error(a[k].source(), "size[" + std::to_string(k) + "]: must be 200 to 8000 pixels, got " +
                                   std::to_string(pixels));
      else
        scene.size[k] = static_cast<int>(pixels);
    }
  }

  // The design, before the domain that names its coordinates (its problems are reported with
  // the scene's own: when it cannot be read, the domain's names are not checked).
  bool designRead = true;
  if (const toml::node* m = root.get("manipulator"); m && m->is_string()) {
    const std::string name = m->value<std::string>().value_or("");
    if (!name.empty()) {
      const std::filesystem::path path = file.parent_path() / name;
      try {
        // Parsed from the bytes its digest is of.
        const std::string text = TomlDiagnostics(path).read();
        DesignFile design = parseDesignText(text, path);
        if (design.paper) scene.manipulator = *design.paper;
        scene.mechanism = std::move(design.mechanism);
        scene.manipulatorFile = path.string();
        scene.manipulatorSha256 = sha256Hex(text);
      } catch (const InputError& e) {
        d.error(m->source(), "manipulator: " + std::string(e.what()));
        designRead = false;
      }
    }
  }

  if (const toml::node* n = root.get("working_mode"); n && n->is_string() && designRead) {
    try {
      scene.mechanism = scene.mechanism->inWorkingMode(n->value<std::string>().value_or(""));
    } catch (const std::invalid_argument& e) {
      d.error(n->source(), "working_mode: " + std::string(e.what()));
    }
  }

  // The domain: a [plane] or a [volume], in the paper's form (`fixed`; q1, q2, q3) or naming
  // its free coordinates (`free`, for every family).
  const toml::table* plane = root["plane"].as_table();
  const toml::table* volume = root["volume"].as_table();
  const toml::table* domain = plane ? plane : volume;
  const bool freeForm = domain && domain->contains("free");
  const std::string domainName = plane ? "plane" : "volume";
  if (plane && volume) {
    d.error(volume->source(), "volume: a scene has a [plane] or a [volume], not both");
  } else if (domain && scene.parametrisation->ballRadiusDeg() > 0 &&
             (freeForm || !scene.paperFamily())) {
    const toml::node* at = domain->get("free");
    d.error(at ? at->source() : domain->source(),
            scene.paperFamily()
                ? domainName + ".free: a " + std::string(scene.parametrisation->name) +
                      " scene's domain is the ball |r| <= 180 degrees, drawn in the `fixed` "
                      "form only"
                : "convention: " + std::string(scene.parametrisation->name) + " (the ball " +
                      "|r| <= 180 degrees) is drawn for the paper's family only, for now; a " +
                      std::string(scene.mechanism->family()) +
                      " design takes the other conventions");
  } else if (domain && !scene.paperFamily() && !freeForm) {
    // An example of its own coordinates: the first two or three.
    std::string example;
    const std::vector<Quantity> coordinates = scene.coordinates();
    for (std::size_t k = 0; k < std::min<std::size_t>(plane ? 2 : 3, coordinates.size()); ++k)
      example += (k ? ", \"" : "\"") + coordinates[k].name + "\"";
    d.error(domain->source(), domainName + ": a " + std::string(scene.mechanism->family()) +
                                  " design's " + domainName +
                                  " names its free coordinates: free = [" + example +
                                  "], each one's range by its name, the others' values in `at` "
                                  "(scenes/README.md)");
  } else if (domain && freeForm && designRead) {
    const int freeCount = plane ? 2 : 3;
    const FreeDomain f = readFreeDomain(*domain, domainName, freeCount, scene,
                                        plane ? kMaxPlaneSamples : kMaxVolumeSamples,
                                        plane ? 1.0 : 4.0, d, loaded.notes);
    const int count = static_cast<int>(scene.coordinates().size());
    if (f.ok && plane) {
      Plane p;
      p.axes = {f.axes[0], f.axes[1]};
      p.at = f.at;
      p.coordinateCount = count;
      p.uRange = f.ranges[0];
      p.vRange = f.ranges[1];
      p.step = f.steps[0];
      p.vStep = f.steps[1];
      scene.domain = p;
    } else if (f.ok) {
      Volume v;
      v.axes = {f.axes[0], f.axes[1], f.axes[2]};
      v.at = f.at;
      v.coordinateCount = count;
      for (int k = 0; k < 3; ++k) {
        v.ranges[k] = f.ranges[k];
        v.step[k] = f.steps[k];
      }
      scene.domain = v;
    }
  } else if (domain && !freeForm && domain->contains("at")) {
    d.error(domain->get("at")->source(), domainName +
                                             ".at: only with `free`, which names the "
                                             "free coordinates");
  } else if (plane && !freeForm) {
    checkKeys(*plane, commonKeys("plane"), "plane", plane->source(), d);
    requireKeys(*plane, "plane", {"fixed", "value"}, d);
    Plane p;
    readPlane(*plane, *scene.parametrisation, p, d, loaded.notes);
    scene.domain = p;
  } else if (volume && !freeForm) {
    checkKeys(*volume, commonKeys("volume"), "volume", volume->source(), d);
    Volume v;
    readVolume(*volume, *scene.parametrisation, v, d, loaded.notes);
    scene.domain = v;
  } else if (!root.contains("plane") && !root.contains("volume")) {
    d.error(toml::source_region{}, "missing key 'plane' (a [plane] of coordinates, or a [volume])");
  }

  if (const toml::array* panels = root["panels"].as_array();
      panels && hasType(*panels, KeyType::TableArray)) {
    if (panels->empty()) d.error(panels->source(), "panels: at least one panel");
    if (panels->size() > 6) d.error(panels->source(), "panels: at most six panels");
    for (std::size_t k = 0; k < panels->size(); ++k) {
      const toml::table& t = *panels->get(k)->as_table();
      const std::string path = "panels[" + std::to_string(k) + "]";
      Panel panel;
      readPanel(t, path, scene, kinds, panel, d, designRead);
      // (Against the scene's own domain: [plane] or [volume] as written, read or not.)
      if (panel.declaration && (plane || volume) &&
          panel.declaration->domain != (plane ? DomainKind::Plane : DomainKind::Volume)) {
        const bool wantsPlane = panel.declaration->domain == DomainKind::Plane;
        const std::string kind(panel.declaration->name);
        const bool vowel = std::string_view("aeiou").find(kind[0]) != std::string_view::npos;
        d.error(t.source(), path + (vowel ? ": an " : ": a ") + kind + " panel is drawn over a " +
                                (wantsPlane ? "[plane]" : "[volume]") + "; this scene has a " +
                                (wantsPlane ? "[volume]" : "[plane]"));
      }
      if (panel.declaration && !scene.panels.empty() && scene.panels[0].declaration &&
          panel.declaration->spaceOf(panel) !=
              scene.panels[0].declaration->spaceOf(scene.panels[0]))
        d.error(
            t.source(),
            path + ": draws its level sets in " +
                (panel.declaration->spaceOf(panel) == LevelSetSpace::Lengths ? "actuator lengths"
                                                                             : "the coordinates") +
                ", panels[0] in " +
                (panel.declaration->spaceOf(panel) == LevelSetSpace::Lengths ? "the coordinates"
                                                                             : "actuator lengths") +
                "; the panels of one scene draw them in one space");
      if (panel.declaration && (plane || volume) && designRead)
        checkPointsInDomain(t, path, scene, panel, d);
      scene.panels.push_back(panel);
    }
  }

  // Room for the panels' text: labels are never under 8 pixels (kSmallestScale), so a panel
  // needs kSmallestPanel pixels of height (panels' heights must be good for it to mean anything:
  // a height ≤ 0 is reported above).
  const bool heightsGood = std::all_of(scene.panels.begin(), scene.panels.end(),
                                       [](const Panel& p) { return p.height > 0; });
  // Heights a hundredfold apart: in one column the smaller panel would get no room, and in a
  // grid its height would mean nothing (a row is as high as its tallest panel).
  double tallest = 0;
  for (const Panel& p : scene.panels) tallest = std::max(tallest, p.height);
  bool heightsApart = false;
  if (heightsGood)
    for (std::size_t k = 0; k < scene.panels.size(); ++k)
      if (scene.panels[k].height < tallest / 100 && !heightsApart) {
        heightsApart = true;
        const toml::node* h = root.at_path("panels[" + std::to_string(k) + "].height").node();
        d.error(h ? h->source() : toml::source_region{},
                "panels[" + std::to_string(k) + "].height: " + shortNumber(scene.panels[k].height) +
                    " is under a hundredth of the " + "tallest panel's " + shortNumber(tallest) +
                    ": the panels' heights are too unequal");
      }
  if (!scene.panels.empty() && heightsGood && !heightsApart &&
      shortestPanel(scene) < kSmallestPanel - 1e-9) {
    const toml::node* n = root.get("size");
    d.error(n ? n->source() : toml::source_region{},
            "size: " + std::to_string(scene.size[0]) + " x " + std::to_string(scene.size[1]) +
                " pixels is too small for these " + std::to_string(scene.panels.size()) +
                " panel(s) and their heights: the shortest would be " +
                std::to_string(static_cast<int>(std::floor(shortestPanel(scene)))) +
                " pixels high, under the " + std::to_string(static_cast<int>(kSmallestPanel)) +
                " a panel needs; give at least " + heightText(heightNeeded(scene, kSmallestScale)));
  }

  d.throwIfAny();
  for (std::string& note : loaded.notes) note = file.string() + ": " + note;
  return loaded;
}

}  // namespace

std::span<const SceneKey> sceneSchema() {
  return kSchema;
}

std::string sceneSchemaMarkdown(PanelDeclarations kinds) {
  // A table cell: a '|' of the text would end it.
  const auto cell = [](std::string_view text) {
    std::string out;
    for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
    return out;
  };
  const auto row = [&](const SceneKey& k, std::string_view table) {
    return "| " + std::string(table) + " | `" + std::string(k.key) + "` | " +
           std::string(typeText(k.type)) + " | " +
           (k.defaultValue.front() != '"' && k.defaultValue.front() != '[' &&
                    !std::isdigit(static_cast<unsigned char>(k.defaultValue.front()))
                ? std::string(k.defaultValue)
                : "`" + std::string(k.defaultValue) + "`") +
           " | " + cell(k.meaning) + " |\n";
  };
  std::string md = "| table | key | type | default | meaning |\n|---|---|---|---|---|\n";
  for (const SceneKey& k : kSchema) {
    const std::string table = k.table.empty()       ? "(top level)"
                              : k.table == "panels" ? "[[panels]]"
                                                    : "[" + std::string(k.table) + "]";
    md += row(k, table);
  }
  md +=
      "\nPanel kinds (`kind`), and the keys of each besides `kind`, `fields` and `height`:\n\n"
      "| kind | over | draws | its own keys |\n|---|---|---|---|\n";
  for (const PanelDeclaration* kind : kinds) {
    std::string own;
    for (const SceneKey& k : kind->keys)
      own += (own.empty() ? "`" : ", `") + std::string(k.key) + "`";
    md += "| `" + std::string(kind->name) + "` | " +
          (kind->domain == DomainKind::Plane ? "[plane]" : "[volume]") + " | " +
          cell(kind->meaning) + " | " + (own.empty() ? "none" : own) + " |\n";
  }
  bool anyOwn = false;
  for (const PanelDeclaration* kind : kinds) anyOwn = anyOwn || !kind->keys.empty();
  if (anyOwn) {
    md += "\n| kind | key | type | default | meaning |\n|---|---|---|---|---|\n";
    for (const PanelDeclaration* kind : kinds)
      for (const SceneKey& k : kind->keys) md += row(k, "`" + std::string(kind->name) + "`");
  }
  md += "\nFields (`fields`):\n\n| field | label | unit | meaning |\n|---|---|---|---|\n";
  for (const FieldDescriptor& f : fieldDescriptors())
    md += "| `" + std::string(f.name) + "` | " + cell(plainText(f.label)) + " | " +
          (f.unit.empty() ? "—" : std::string(f.unit)) + " | " + cell(f.meaning) + " |\n";
  // The manipulator files' keys, from the family table.
  md +=
      "\nManipulator files (`manipulator`, `--manipulator`): `mechanism` names the family, "
      "by default `spherical-3ups`, and the family's keys follow:\n\n"
      "| mechanism | what it is |\n|---|---|\n";
  for (const MechanismFamily& f : mechanismFamilies())
    md += "| `" + std::string(f.name) + "` | " + cell(f.description) + " |\n";
  md += "\n| mechanism | key | value | meaning |\n|---|---|---|---|\n";
  for (const MechanismFamily& f : mechanismFamilies())
    for (const DesignKey& k : f.keys) {
      std::string words;
      for (const std::string& w : k.words) words += (words.empty() ? "`\"" : "\"`, `\"") + w;
      const std::string unit = k.unit.empty() ? "directions" : k.unit;
      const std::string value =
          (!k.words.empty() ? "one of " + words + "\"`"
           : k.points > 0   ? std::to_string(k.points) + " " +
                                (k.dimension == 2 ? "[x, y]" : "[x, y, z]") + " rows (" + unit + ")"
                          : "number (" + unit + ")") +
          (k.required ? "" : ", optional");
      md += "| `" + std::string(f.name) + "` | `" + k.name + "` | " + value + " | " +
            cell(k.meaning) + " |\n";
    }
  return md;
}

namespace {

/// The kinds' declarations, in their order.
std::vector<const PanelDeclaration*> declarationsOf(PanelKinds kinds) {
  std::vector<const PanelDeclaration*> declarations;
  for (const PanelKind* kind : kinds) declarations.push_back(&kind->declaration());
  return declarations;
}

/// Each panel's kind, the one of `kinds` with its declaration.
LoadedScene withKinds(LoadedScene loaded, PanelKinds kinds) {
  for (Panel& panel : loaded.scene.panels)
    for (const PanelKind* kind : kinds)
      if (&kind->declaration() == panel.declaration) panel.kind = kind;
  return loaded;
}

}  // namespace

LoadedScene loadSceneFile(const std::filesystem::path& file, PanelKinds kinds) {
  return withKinds(loadSceneFile(file, declarationsOf(kinds)), kinds);
}

LoadedScene parseSceneText(std::string_view text, const std::filesystem::path& file,
                           PanelKinds kinds) {
  return withKinds(parseSceneText(text, file, declarationsOf(kinds)), kinds);
}

LoadedScene loadSceneFile(const std::filesystem::path& file, PanelDeclarations kinds) {
  TomlDiagnostics d(file);
  return parseSceneText(d.read(), file, kinds);
}

LoadedScene parseSceneText(std::string_view text, const std::filesystem::path& file,
                           PanelDeclarations kinds) {
  TomlDiagnostics d(file);
  LoadedScene loaded = readScene(d.parseText(text), file, kinds, d);
  loaded.scene.fileSha256 = sha256Hex(text);
  return loaded;
}

}  // namespace loci
