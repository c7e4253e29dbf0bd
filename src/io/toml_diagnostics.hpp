/// @file toml_diagnostics.hpp
/// @brief Collects every problem found in one TOML file, each as "file:line:column: message".
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace loci {

/// Reads a TOML file, turning its syntax errors into InputError, and gathers the validation
/// errors of its contents so that one run reports them all.
class TomlDiagnostics {
 public:
  explicit TomlDiagnostics(std::filesystem::path file) : file_(std::move(file)) {}

  /// Files larger than this are refused (a manipulator or scene file is a few hundred bytes).
  static constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{1} << 20;

  /// Parses the file; a missing, unreadable, irregular, oversized or malformed file throws
  /// InputError.
  toml::table parse() const;

  /// The file's bytes, with the same checks as parse() (for its digest as well as its parse).
  std::string read() const;

  /// Parses `text` as the contents of the file (for tests and the fuzzer).
  toml::table parseText(std::string_view text) const;

  /// Records a problem at `where` (a node's or a key's source region; an empty region, for a
  /// problem of the whole file such as a missing key, gives no line).
  void error(const toml::source_region& where, std::string_view message);

  /// Throws InputError with every recorded problem, one per line, if there are any.
  void throwIfAny() const;

  const std::filesystem::path& file() const { return file_; }

 private:
  std::string location(const toml::source_position& at) const;

  std::filesystem::path file_;
  std::vector<std::string> errors_;
};

/// "integer", "string", "array", ... for messages.
std::string_view typeName(const toml::node& node);

}  // namespace loci
