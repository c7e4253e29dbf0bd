/// @file toml_diagnostics.cpp
#include "io/toml_diagnostics.hpp"

#include <fstream>
#include <sstream>

#include "io/input_error.hpp"

namespace loci {

std::string TomlDiagnostics::read() const {
  std::error_code ec;
  if (std::filesystem::is_directory(file_, ec))
    throw InputError(file_.string() + ": is a directory, not a TOML file");
  std::ifstream in(file_, std::ios::binary);
  if (!in) throw InputError(file_.string() + ": cannot be opened for reading");
  // Not a regular file (a pipe, /dev/zero) or too big: refused rather than read without end.
  if (!std::filesystem::is_regular_file(file_, ec))
    throw InputError(file_.string() + ": not a regular file");
  const auto size = std::filesystem::file_size(file_, ec);
  if (ec || size > kMaxFileBytes)
    throw InputError(file_.string() + ": larger than " + std::to_string(kMaxFileBytes >> 20) +
                     " MiB, too large for a TOML file of loci's");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

toml::table TomlDiagnostics::parse() const {
  return parseText(read());
}

toml::table TomlDiagnostics::parseText(std::string_view text) const {
  if (text.size() > kMaxFileBytes)
    throw InputError(file_.string() + ": larger than " + std::to_string(kMaxFileBytes >> 20) +
                     " MiB, too large for a TOML file of loci's");
  try {
    return toml::parse(text, file_.string());
  } catch (const toml::parse_error& e) {
    throw InputError(location(e.source().begin) +
                     ": syntax error: " + std::string(e.description()));
  }
}

void TomlDiagnostics::error(const toml::source_region& where, std::string_view message) {
  errors_.push_back(location(where.begin) + ": " + std::string(message));
}

void TomlDiagnostics::throwIfAny() const {
  if (errors_.empty()) return;
  std::string all;
  for (const std::string& e : errors_) {
    if (!all.empty()) all += '\n';
    all += e;
  }
  throw InputError(all);
}

std::string TomlDiagnostics::location(const toml::source_position& at) const {
  std::string s = file_.string();
  if (at.line > 0) {
    s += ':';
    s += std::to_string(at.line);
    s += ':';
    s += std::to_string(at.column);
  }
  return s;
}

std::string_view typeName(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "table";
    case toml::node_type::array:
      return "array";
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "float";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::date:
      return "date";
    case toml::node_type::time:
      return "time";
    case toml::node_type::date_time:
      return "date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

}  // namespace loci
