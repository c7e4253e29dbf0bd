/// @file scene_file.cpp
#include "io/scene_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

#include "io/input_error.hpp"
#include "io/manipulator_file.hpp"
#include "io/toml_diagnostics.hpp"

namespace loci {
namespace {

constexpr std::array kSchema{
    SceneKey{"", "title", KeyType::String, "\"\"",
             "Figure title; empty: made from the fields, the plane and the convention."},
    SceneKey{"", "convention", KeyType::String, "\"xyz\"",
             "Orientation convention: `xyz` (R = Rx(θ1) Ry(θ2) Rz(θ3), paper eq. 4) or `zyx` "
             "(R = Rz(θ3) Ry(θ2) Rx(θ1), roll-pitch-yaw)."},
    SceneKey{"", "manipulator", KeyType::String, "\"\"",
             "Manipulator file (TOML: `base`, `platform`), relative to the scene file; empty: "
             "the paper's geometry."},
    SceneKey{"", "size", KeyType::IntegerPair, "[1000, 1400]",
             "Image width and height in pixels, each 200 to 8000."},
    SceneKey{"", "colormap", KeyType::String, "\"cool-warm\"",
             "Colours of determinant surfaces, diverging about zero and colour-blind-safe: "
             "`cool-warm` (Moreland's blue–white–red) or `purple-orange` (ColorBrewer PuOr)."},
    SceneKey{"", "plane", KeyType::Table, "required", "The plane of angles sampled."},
    SceneKey{"", "panels", KeyType::TableArray, "required",
             "The panels, top to bottom, one `[[panels]]` table each."},
    SceneKey{"plane", "fixed", KeyType::String, "required",
             "The fixed angle: `theta1`, `theta2` or `theta3`. The free angles (u, v) are the "
             "other two, in increasing index order."},
    SceneKey{"plane", "value", KeyType::Number, "required", "The fixed angle's value (degrees)."},
    SceneKey{"plane", "u", KeyType::NumberPair, "[0, 360]",
             "Range of the first free angle (degrees), increasing."},
    SceneKey{"plane", "v", KeyType::NumberPair, "[0, 360]",
             "Range of the second free angle (degrees), increasing."},
    SceneKey{"plane", "step", KeyType::Number, "1",
             "Sampling step (degrees), > 0; at most 4001 samples along an axis."},
    SceneKey{"panels", "kind", KeyType::String, "required",
             "`surface`: the fields as surfaces in a 3D plot (a determinant colour-mapped, with "
             "its zero level; lengths one colour each, with a legend). `contour`: the level "
             "curves of one field."},
    SceneKey{
        "panels", "fields", KeyType::StringList, "required",
        "Fields: `det_D`, `det_D_omega` (mm⁶), `det_E` (= cos θ2 for xyz and zyx), `L1`, `L2`, "
        "`L3` (mm). A surface panel takes one determinant or one to three lengths; a contour "
        "panel exactly one field. `det_D` = `det_E` · `det_D_omega`."},
    SceneKey{"panels", "levels", KeyType::NumberList, "[0]",
             "Contour panels: the levels drawn, in the field's unit (mm⁶ or mm)."},
    SceneKey{"panels", "height", KeyType::Number, "1",
             "The panel's share of the figure's height, relative to the other panels; > 0."},
};

/// A number for a message, as short as it reads ("0.001", "360").
std::string shortNumber(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

std::string knownFields() {
  std::string known;
  for (Field f : kAllFields) known += (known.empty() ? "" : ", ") + std::string(fieldName(f));
  return known;
}

std::string_view typeText(KeyType t) {
  switch (t) {
    case KeyType::String:
      return "string";
    case KeyType::Number:
      return "number";
    case KeyType::Integer:
      return "integer";
    case KeyType::NumberPair:
      return "[number, number]";
    case KeyType::IntegerPair:
      return "[integer, integer]";
    case KeyType::StringList:
      return "[string, ...]";
    case KeyType::NumberList:
      return "[number, ...]";
    case KeyType::Table:
      return "table";
    case KeyType::TableArray:
      return "array of tables";
  }
  return "";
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
    case KeyType::StringList:
      return allOf(isString, std::nullopt);
    case KeyType::NumberList:
      return allOf(isNumber, std::nullopt);
    case KeyType::Table:
      return n.is_table();
    case KeyType::TableArray:  // an empty array too: the reader says it has no tables
      return n.is_array() && (n.as_array()->empty() || n.is_array_of_tables());
  }
  return false;
}

/// Checks one table's keys against the schema: unknown keys, wrong types, non-finite numbers,
/// missing required keys. `path` is the table's path in messages ("plane", "panels[1]").
void checkKeys(const toml::table& table, std::string_view schemaTable, const std::string& path,
               const toml::source_region& where, TomlDiagnostics& d) {
  const auto fullName = [&](std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  };
  for (const auto& [key, value] : table) {
    const std::string_view name = key.str();
    const auto spec = std::find_if(kSchema.begin(), kSchema.end(), [&](const SceneKey& k) {
      return k.table == schemaTable && k.key == name;
    });
    if (spec == kSchema.end()) {
      std::string known;
      for (const SceneKey& k : kSchema)
        if (k.table == schemaTable) known += (known.empty() ? "" : ", ") + std::string(k.key);
      d.error(key.source(),
              "unknown key '" + fullName(key.str()) + "' (known here: " + known + ")");
      continue;
    }
    if (!hasType(value, spec->type)) {
      d.error(value.source(), fullName(key.str()) + ": expected " +
                                  std::string(typeText(spec->type)) + ", got " +
                                  std::string(typeName(value)));
      continue;
    }
    const auto checkFinite = [&](const toml::node& n, const std::string& name) {
      if (const auto x = n.value<double>(); n.is_floating_point() && x && !std::isfinite(*x))
        d.error(n.source(), name + ": must be finite");
    };
    if (const toml::array* a = value.as_array(); a && spec->type != KeyType::TableArray) {
      for (std::size_t k = 0; k < a->size(); ++k)
        checkFinite(*a->get(k), fullName(key.str()) + "[" + std::to_string(k) + "]");
    } else {
      checkFinite(value, fullName(key.str()));
    }
  }
  for (const SceneKey& k : kSchema)
    if (k.table == schemaTable && k.defaultValue == "required" && !table.contains(k.key))
      d.error(where, "missing key '" + fullName(k.key) + "' (" + std::string(k.meaning) + ")");
}

double number(const toml::node* n, double fallback) {
  return n ? n->value<double>().value_or(fallback) : fallback;
}

std::array<double, 2> pair(const toml::node* n, std::array<double, 2> fallback) {
  if (n == nullptr || !n->is_array() || n->as_array()->size() != 2) return fallback;
  const toml::array& a = *n->as_array();
  return {a[0].value<double>().value_or(fallback[0]), a[1].value<double>().value_or(fallback[1])};
}

void readPlane(const toml::table& t, Plane& plane, TomlDiagnostics& d) {
  if (const toml::node* fixed = t.get("fixed"); fixed && fixed->is_string()) {
    const std::string name = fixed->value<std::string>().value_or("");
    const std::array<std::string_view, 3> names{"theta1", "theta2", "theta3"};
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end())
      d.error(fixed->source(),
              "plane.fixed: expected theta1, theta2 or theta3, got '" + name + "'");
    else
      plane.fixedAxis = static_cast<int>(it - names.begin());
  }
  plane.fixedDeg = number(t.get("value"), 0);
  plane.uRange = pair(t.get("u"), plane.uRange);
  plane.vRange = pair(t.get("v"), plane.vRange);
  plane.stepDeg = number(t.get("step"), 1);
  for (const char* axis : {"u", "v"}) {
    const auto& r = axis[0] == 'u' ? plane.uRange : plane.vRange;
    if (const toml::node* n = t.get(axis);
        n && std::isfinite(r[0]) && std::isfinite(r[1]) && !(r[1] > r[0]))
      d.error(n->source(), std::string("plane.") + axis + ": the range must increase, got [" +
                               shortNumber(r[0]) + ", " + shortNumber(r[1]) + "]");
  }
  // The grid's size, checked whether or not `step` is written: at most 4001 samples an axis.
  const toml::node* stepNode = t.get("step");
  const double step = plane.stepDeg;
  if (stepNode && stepNode->is_number() && !(step > 0)) {
    d.error(stepNode->source(), "plane.step: must be > 0 degrees, got " + shortNumber(step));
  } else if (step > 0) {
    for (const char* axis : {"u", "v"}) {
      const auto& r = axis[0] == 'u' ? plane.uRange : plane.vRange;
      const double samples = std::round((r[1] - r[0]) / step) + 1;  // as Plane counts them
      if (samples <= 4001) continue;                                // false for nan and inf too
      const toml::node* at = stepNode ? stepNode : t.get(axis);
      d.error(at ? at->source() : t.source(),
              std::string("plane.") + axis + " at a step of " + shortNumber(step) + "° gives " +
                  (samples < 1e15 ? shortNumber(samples) : std::string("more than 1e15")) +
                  " samples; at most 4001 along an axis");
    }
  }
}

void readPanel(const toml::table& t, const std::string& path, Panel& panel, TomlDiagnostics& d) {
  if (const toml::node* kind = t.get("kind"); kind && kind->is_string()) {
    const std::string k = kind->value<std::string>().value_or("");
    if (k == "surface")
      panel.kind = PanelKind::Surface;
    else if (k == "contour")
      panel.kind = PanelKind::Contour;
    else
      d.error(kind->source(), path + ".kind: expected surface or contour, got '" + k + "'");
  }
  if (const toml::node* fields = t.get("fields"); fields && hasType(*fields, KeyType::StringList)) {
    const toml::array& a = *fields->as_array();
    for (std::size_t k = 0; k < a.size(); ++k) {
      const std::string name = a[k].value<std::string>().value_or("");
      if (const auto f = fieldFromName(name))
        panel.fields.push_back(*f);
      else
        d.error(a[k].source(), path + ".fields[" + std::to_string(k) + "]: unknown field '" + name +
                                   "' (known: " + knownFields() + ")");
    }
    const bool allLengths = std::none_of(panel.fields.begin(), panel.fields.end(),
                                         [](Field f) { return describe(f).signedAboutZero; });
    if (panel.fields.size() != a.size()) {
      // already reported
    } else if (panel.fields.empty()) {
      d.error(fields->source(), path + ".fields: at least one field");
    } else if (panel.kind == PanelKind::Contour && panel.fields.size() != 1) {
      d.error(fields->source(), path + ".fields: a contour panel draws exactly one field");
    } else if (panel.kind == PanelKind::Surface && !allLengths && panel.fields.size() != 1) {
      d.error(fields->source(),
              path + ".fields: a surface panel draws one determinant, or one to three lengths");
    } else if (panel.fields.size() > 3) {
      d.error(fields->source(), path + ".fields: at most three lengths in one panel");
    }
  }
  if (const toml::node* levels = t.get("levels"); levels && hasType(*levels, KeyType::NumberList)) {
    for (const toml::node& level : *levels->as_array())
      panel.levels.push_back(level.value<double>().value_or(0));
    if (panel.kind != PanelKind::Contour)
      d.error(levels->source(), path + ".levels: only contour panels have levels");
    else if (panel.levels.empty())
      d.error(levels->source(), path + ".levels: at least one level");
    else if (panel.levels.size() > 16)
      d.error(levels->source(), path + ".levels: at most 16 levels");
  } else if (panel.kind == PanelKind::Contour) {
    panel.levels = {0.0};
  }
  panel.height = number(t.get("height"), 1);
  if (const toml::node* n = t.get("height"); n && n->is_number() && !(panel.height > 0))
    d.error(n->source(), path + ".height: must be > 0");
}

Scene readScene(const toml::table& root, const std::filesystem::path& file, TomlDiagnostics& d) {
  checkKeys(root, "", "", toml::source_region{}, d);

  Scene scene;
  scene.file = file.string();
  scene.name = file.stem().string();
  scene.title = root["title"].value<std::string>().value_or("");

  if (const toml::node* c = root.get("convention"); c && c->is_string()) {
    const std::string name = c->value<std::string>().value_or("");
    if (const Parametrisation* convention = findParametrisation(name))
      scene.convention = convention;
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

  if (const toml::table* plane = root["plane"].as_table()) {
    checkKeys(*plane, "plane", "plane", plane->source(), d);
    readPlane(*plane, scene.plane, d);
  }

  if (const toml::array* panels = root["panels"].as_array();
      panels && hasType(*panels, KeyType::TableArray)) {
    if (panels->empty()) d.error(panels->source(), "panels: at least one panel");
    if (panels->size() > 6) d.error(panels->source(), "panels: at most six panels");
    for (std::size_t k = 0; k < panels->size(); ++k) {
      const toml::table& t = *panels->get(k)->as_table();
      const std::string path = "panels[" + std::to_string(k) + "]";
      checkKeys(t, "panels", path, t.source(), d);
      Panel panel;
      readPanel(t, path, panel, d);
      scene.panels.push_back(panel);
    }
  }

  // Read last, so that the scene's own problems are reported even if this file is bad too.
  if (const toml::node* m = root.get("manipulator"); m && m->is_string()) {
    const std::string name = m->value<std::string>().value_or("");
    if (!name.empty()) {
      const std::filesystem::path path = file.parent_path() / name;
      try {
        scene.manipulator = loadManipulatorFile(path);
        scene.manipulatorFile = path.string();
      } catch (const InputError& e) {
        d.error(m->source(), "manipulator: " + std::string(e.what()));
      }
    }
  }
  d.throwIfAny();
  return scene;
}

}  // namespace

std::span<const SceneKey> sceneSchema() {
  return kSchema;
}

std::string sceneSchemaMarkdown() {
  std::string md = "| table | key | type | default | meaning |\n|---|---|---|---|---|\n";
  for (const SceneKey& k : kSchema) {
    const std::string table = k.table.empty()       ? "(top level)"
                              : k.table == "panels" ? "[[panels]]"
                                                    : "[" + std::string(k.table) + "]";
    md += "| " + table + " | `" + std::string(k.key) + "` | " + std::string(typeText(k.type)) +
          " | " +
          (k.defaultValue == "required" ? "required" : "`" + std::string(k.defaultValue) + "`") +
          " | " + std::string(k.meaning) + " |\n";
  }
  return md;
}

Scene loadSceneFile(const std::filesystem::path& file) {
  TomlDiagnostics d(file);
  return readScene(d.parse(), file, d);
}

Scene parseSceneText(std::string_view text, const std::filesystem::path& file) {
  TomlDiagnostics d(file);
  return readScene(d.parseText(text), file, d);
}

}  // namespace loci
