/// @file panel.hpp
/// @brief One panel of a figure, as a scene file declares it: its kind, its fields, its height,
/// and the values of its kind's own keys.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "fields/field.hpp"

namespace loci {

class PanelKind;
struct PanelDeclaration;

/// Where a value was written: line and column in the scene file (0 when unknown).
struct SourcePosition {
  int line = 0;
  int column = 0;
};

/// The value of one of a panel kind's own keys, as read, with where it was written.
struct PanelValue {
  std::variant<double, bool, std::string, std::vector<double>, std::vector<std::string>> value;
  SourcePosition at;
  std::size_t rows = 0;  ///< a list of poses (KeyType::PoseList), kept flat: how many
};

struct Panel {
  const PanelDeclaration* declaration = nullptr;  ///< what the scene file says of its kind
  /// Its kind, which draws it: set when the scene is read with the renderer's kinds
  /// (io/scene_file.hpp), null when it is read with their declarations only.
  const PanelKind* kind = nullptr;
  std::vector<Field> fields;
  double height = 1;  ///< share of the figure's height, relative to the other panels
  SourcePosition at;  ///< the panel's [[panels]] table
  /// The kind's own keys that the scene file gives (absent keys take the kind's defaults).
  std::map<std::string, PanelValue, std::less<>> options;

  /// The value of key `key` if the scene gives it, else `fallback`.
  double number(std::string_view key, double fallback) const {
    const auto it = options.find(key);
    return it == options.end() ? fallback : std::get<double>(it->second.value);
  }
  std::string text(std::string_view key, std::string fallback) const {
    const auto it = options.find(key);
    return it == options.end() ? fallback : std::get<std::string>(it->second.value);
  }
  std::vector<double> numbers(std::string_view key, std::vector<double> fallback) const {
    const auto it = options.find(key);
    return it == options.end() ? fallback : std::get<std::vector<double>>(it->second.value);
  }
  std::vector<std::string> texts(std::string_view key, std::vector<std::string> fallback) const {
    const auto it = options.find(key);
    return it == options.end() ? fallback : std::get<std::vector<std::string>>(it->second.value);
  }
};

}  // namespace loci
