/// @file manipulator_file.cpp
#include "io/manipulator_file.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "io/toml_diagnostics.hpp"

namespace loci {
namespace {

/// Reads `key` = [[x, y, z] × 3] into `points`; reports every problem it finds.
void readPoints(const toml::table& root, std::string_view key, std::array<Vec3, 3>& points,
                TomlDiagnostics& diagnostics) {
  const toml::node* node = root.get(key);
  if (node == nullptr) {
    diagnostics.error(toml::source_region{},
                      "missing key '" + std::string(key) + "' (three [x, y, z] rows in mm)");
    return;
  }
  const toml::array* rows = node->as_array();
  if (rows == nullptr || rows->size() != 3) {
    diagnostics.error(node->source(), std::string(key) +
                                          ": expected an array of three [x, y, z] rows, got " +
                                          (rows ? "an array of " + std::to_string(rows->size())
                                                : "a " + std::string(typeName(*node))));
    return;
  }
  for (int i = 0; i < 3; ++i) {
    const toml::node& rowNode = *rows->get(i);
    const std::string rowPath = std::string(key) + "[" + std::to_string(i) + "]";
    const toml::array* row = rowNode.as_array();
    if (row == nullptr || row->size() != 3) {
      diagnostics.error(rowNode.source(), rowPath +
                                              ": expected [x, y, z] (three numbers, mm), got " +
                                              (row ? "an array of " + std::to_string(row->size())
                                                   : "a " + std::string(typeName(rowNode))));
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      const toml::node& value = *row->get(c);
      const std::string path = rowPath + "[" + std::to_string(c) + "]";
      const std::optional<double> number = value.value<double>();
      if (!value.is_number() || !number) {
        diagnostics.error(value.source(),
                          path + ": expected a number (mm), got a " + std::string(typeName(value)));
      } else if (!std::isfinite(*number)) {
        diagnostics.error(value.source(),
                          path + ": must be finite, got " + (std::isnan(*number) ? "nan" : "inf"));
      } else {
        points[i][c] = *number;
      }
    }
  }
}

Manipulator readManipulator(const toml::table& root, TomlDiagnostics& diagnostics) {
  for (const auto& [key, value] : root)
    if (key != "base" && key != "platform")
      diagnostics.error(key.source(), "unknown key '" + std::string(key.str()) +
                                          "' (a manipulator file has only 'base' and 'platform')");
  Manipulator m{};
  readPoints(root, "base", m.base, diagnostics);
  readPoints(root, "platform", m.platform, diagnostics);
  diagnostics.throwIfAny();
  return m;
}

}  // namespace

Manipulator loadManipulatorFile(const std::filesystem::path& file) {
  TomlDiagnostics diagnostics(file);
  return readManipulator(diagnostics.parse(), diagnostics);
}

Manipulator parseManipulatorText(std::string_view text, const std::filesystem::path& file) {
  TomlDiagnostics diagnostics(file);
  return readManipulator(diagnostics.parseText(text), diagnostics);
}

}  // namespace loci
