/// @file manipulator_file.cpp
#include "io/manipulator_file.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "io/input_error.hpp"
#include "io/toml_diagnostics.hpp"

namespace loci {
namespace {

constexpr std::string_view kMechanismKey = "mechanism";

std::string countWord(int n) {
  static const char* const kWords[] = {"zero", "one", "two", "three", "four", "five", "six"};
  return n >= 0 && n <= 6 ? kWords[n] : std::to_string(n);
}

/// "[x, y, z]" or "[x, y]".
std::string rowShape(int dimension) {
  return dimension == 2 ? "[x, y]" : "[x, y, z]";
}

/// " in mm", " (directions)": what a key's numbers are, for messages.
std::string unitPhrase(const DesignKey& key) {
  return key.unit.empty() ? " (directions)" : " in " + key.unit;
}

/// Reads `key` = [[x, y, z] × count] (or [x, y] rows) into `points`, each padded to three
/// coordinates; reports every problem it finds. An optional key the file leaves out is left out.
void readPoints(const toml::table& root, const DesignKey& key, DesignInput& input,
                TomlDiagnostics& diagnostics) {
  const std::string shape = rowShape(key.dimension);
  const toml::node* node = root.get(key.name);
  if (node == nullptr) {
    if (key.required)
      diagnostics.error(toml::source_region{}, "missing key '" + key.name + "' (" +
                                                   countWord(key.points) + " " + shape + " rows" +
                                                   unitPhrase(key) + ")");
    return;
  }
  std::vector<Vec3>& points = input.points[key.name];
  const toml::array* rows = node->as_array();
  if (rows == nullptr || static_cast<int>(rows->size()) != key.points) {
    diagnostics.error(node->source(), key.name + ": expected an array of " + countWord(key.points) +
                                          " " + shape + " rows, got " +
                                          (rows ? "an array of " + std::to_string(rows->size())
                                                : "a " + std::string(typeName(*node))));
    return;
  }
  const std::string numberWord = key.unit.empty() ? "" : ", " + key.unit;
  points.assign(static_cast<std::size_t>(key.points), Vec3::Zero());
  for (int i = 0; i < key.points; ++i) {
    const toml::node& rowNode = *rows->get(static_cast<std::size_t>(i));
    const std::string rowPath = key.name + "[" + std::to_string(i) + "]";
    const toml::array* row = rowNode.as_array();
    if (row == nullptr || static_cast<int>(row->size()) != key.dimension) {
      diagnostics.error(rowNode.source(), rowPath + ": expected " + shape + " (" +
                                              countWord(key.dimension) + " numbers" + numberWord +
                                              "), got " +
                                              (row ? "an array of " + std::to_string(row->size())
                                                   : "a " + std::string(typeName(rowNode))));
      continue;
    }
    for (int c = 0; c < key.dimension; ++c) {
      const toml::node& value = *row->get(static_cast<std::size_t>(c));
      const std::string path = rowPath + "[" + std::to_string(c) + "]";
      const std::optional<double> number = value.value<double>();
      if (!value.is_number() || !number) {
        diagnostics.error(value.source(), path + ": expected a number" +
                                              (key.unit.empty() ? "" : " (" + key.unit + ")") +
                                              ", got a " + std::string(typeName(value)));
      } else if (!std::isfinite(*number)) {
        diagnostics.error(value.source(),
                          path + ": must be finite, got " + (std::isnan(*number) ? "nan" : "inf"));
      } else {
        points[static_cast<std::size_t>(i)][c] = *number;
      }
    }
  }
}

/// Reads the number `key` (in its unit) if the file gives it.
void readNumber(const toml::table& root, const DesignKey& key, DesignInput& input,
                TomlDiagnostics& diagnostics) {
  const toml::node* node = root.get(key.name);
  if (node == nullptr) {
    if (key.required) diagnostics.error(toml::source_region{}, "missing key '" + key.name + "'");
    return;
  }
  const std::optional<double> number = node->value<double>();
  if (!node->is_number() || !number)
    diagnostics.error(node->source(), key.name + ": expected a number (" + key.unit + "), got a " +
                                          std::string(typeName(*node)));
  else if (!std::isfinite(*number))
    diagnostics.error(node->source(), key.name + ": must be finite");
  else
    input.numbers[key.name] = *number;
}

/// Reads the word `key` (one of key.words) if the file gives it.
void readWord(const toml::table& root, const DesignKey& key, DesignInput& input,
              TomlDiagnostics& diagnostics) {
  const toml::node* node = root.get(key.name);
  if (node == nullptr) {
    if (key.required) diagnostics.error(toml::source_region{}, "missing key '" + key.name + "'");
    return;
  }
  std::string choices;
  for (std::size_t n = 0; n < key.words.size(); ++n)
    choices += (n == 0 ? "\"" : n + 1 == key.words.size() ? "\" or \"" : "\", \"") + key.words[n];
  choices += "\"";
  const std::optional<std::string> word = node->value<std::string>();
  if (!node->is_string() || !word)
    diagnostics.error(node->source(), key.name + ": expected a string, " + choices + ", got a " +
                                          std::string(typeName(*node)));
  else if (std::find(key.words.begin(), key.words.end(), *word) == key.words.end())
    diagnostics.error(node->source(),
                      key.name + ": unknown value \"" + *word + "\"; expected " + choices);
  else
    input.words[key.name] = *word;
}

/// The family the file names (`mechanism`, by default the paper's), or nothing with the
/// problem reported.
const MechanismFamily* familyOf(const toml::table& root, TomlDiagnostics& diagnostics) {
  const toml::node* node = root.get(kMechanismKey);
  if (node == nullptr) return &mechanismFamilies().front();
  const std::optional<std::string> name = node->value<std::string>();
  if (!node->is_string() || !name) {
    diagnostics.error(node->source(), "mechanism: expected a string, one of " +
                                          mechanismFamilyNames() + ", got a " +
                                          std::string(typeName(*node)));
    return nullptr;
  }
  const MechanismFamily* family = findMechanismFamily(*name);
  if (family == nullptr)
    diagnostics.error(node->source(), "mechanism: unknown family \"" + *name + "\"; loci knows " +
                                          mechanismFamilyNames());
  return family;
}

/// "'mechanism', 'base' and 'platform'": the keys a file of `family` may have.
std::string keyList(const MechanismFamily& family) {
  std::vector<std::string> names{std::string(kMechanismKey)};
  for (const DesignKey& k : family.keys) names.push_back(k.name);
  std::string list;
  for (std::size_t n = 0; n < names.size(); ++n)
    list += (n == 0 ? "" : n + 1 == names.size() ? " and " : ", ") + ("'" + names[n] + "'");
  return list;
}

DesignFile readDesign(const toml::table& root, TomlDiagnostics& diagnostics) {
  const MechanismFamily* family = familyOf(root, diagnostics);
  if (family == nullptr) diagnostics.throwIfAny();
  for (const auto& [key, value] : root) {
    const std::string_view name = key.str();  // a lambda may not capture a structured binding
    const bool known =
        name == kMechanismKey || std::any_of(family->keys.begin(), family->keys.end(),
                                             [&](const DesignKey& k) { return k.name == name; });
    if (!known)
      diagnostics.error(key.source(), "unknown key '" + std::string(key.str()) + "' (a " +
                                          std::string(family->name) + " file has only " +
                                          keyList(*family) + ")");
  }
  DesignInput input;
  for (const DesignKey& key : family->keys) {
    if (!key.words.empty())
      readWord(root, key, input, diagnostics);
    else if (key.points > 0)
      readPoints(root, key, input, diagnostics);
    else
      readNumber(root, key, input, diagnostics);
  }
  diagnostics.throwIfAny();
  DesignFile file{family, nullptr, std::nullopt};
  try {
    file.mechanism = family->make(input);
  } catch (const DesignError& e) {
    const toml::node* node = root.get(e.key());
    diagnostics.error(node ? node->source() : toml::source_region{}, e.key() + ": " + e.what());
    diagnostics.throwIfAny();
  }
  if (family->name == "spherical-3ups") {
    Manipulator m;
    for (int i = 0; i < 3; ++i) {
      m.base[i] = input.points["base"][static_cast<std::size_t>(i)];
      m.platform[i] = input.points["platform"][static_cast<std::size_t>(i)];
    }
    file.paper = m;
  }
  return file;
}

/// The paper's manipulator of `design`, or an InputError naming the family the file is of.
Manipulator papersFamilyOnly(const DesignFile& design, const std::filesystem::path& file) {
  if (design.paper) return *design.paper;
  throw InputError(file.string() + ": mechanism = \"" + std::string(design.family->name) +
                   "\": this takes designs of the paper's family (spherical-3ups) only, for now");
}

}  // namespace

DesignFile loadDesignFile(const std::filesystem::path& file) {
  TomlDiagnostics diagnostics(file);
  return readDesign(diagnostics.parse(), diagnostics);
}

DesignFile parseDesignText(std::string_view text, const std::filesystem::path& file) {
  TomlDiagnostics diagnostics(file);
  return readDesign(diagnostics.parseText(text), diagnostics);
}

Manipulator loadManipulatorFile(const std::filesystem::path& file) {
  return papersFamilyOnly(loadDesignFile(file), file);
}

Manipulator parseManipulatorText(std::string_view text, const std::filesystem::path& file) {
  return papersFamilyOnly(parseDesignText(text, file), file);
}

}  // namespace loci
