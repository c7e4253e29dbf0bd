/// @file toml_diagnostics.cpp
#include "io/toml_diagnostics.hpp"

#include <cctype>
#include <fstream>
#include <optional>
#include <sstream>

#include "io/input_error.hpp"

namespace loci {
namespace {

bool isWordByte(char c) {
  const auto u = static_cast<unsigned char>(c);
  return std::isalnum(u) || c == '_' || c == '-' || c == '.' || c == '+' || u >= 0x80;
}

/// Where toml++ failed inside a bare word written as a value (`fixed = theta1`, `fields =
/// [det_D]`): the message that a string needs quotes, at the word's column; nullopt for any other
/// syntax error. toml++'s columns count code points.
std::optional<std::string> bareWordMessage(std::string_view text, const toml::parse_error& e,
                                           const std::string& file) {
  // A value toml++ could not read as a value, a boolean or inf/nan (a word's first letter picks
  // which); not a table header's or a key's error.
  const std::string_view description = e.description();
  if (!description.starts_with("Error while parsing value:") &&
      !description.starts_with("Error while parsing boolean:") &&
      !description.starts_with("Error while parsing floating-point:"))
    return std::nullopt;
  const toml::source_position& at = e.source().begin;
  if (at.line == 0 || at.column == 0) return std::nullopt;
  std::size_t start = 0;
  for (toml::source_index n = 1; n < at.line; ++n) {
    start = text.find('\n', start);
    if (start == std::string_view::npos) return std::nullopt;
    ++start;
  }
  std::string_view line = text.substr(start, text.find('\n', start) - start);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::size_t b = 0;  // the first byte of the error's column
  for (toml::source_index column = 1; column < at.column && b < line.size(); ++column) {
    ++b;                                                      // past a code point's lead byte
    while (b < line.size() && (line[b] & 0xC0) == 0x80) ++b;  // and its continuation bytes
  }
  if (b >= line.size() || !isWordByte(line[b])) {
    if (b == 0) return std::nullopt;
    --b;
  }
  if (!isWordByte(line[b])) return std::nullopt;
  std::size_t first = b, end = b;
  while (first > 0 && isWordByte(line[first - 1])) --first;
  while (end < line.size() && isWordByte(line[end])) ++end;
  const std::string_view word = line.substr(first, end - first);
  const auto lead = static_cast<unsigned char>(word.front());
  if (!(std::isalpha(lead) || lead >= 0x80) || word == "true" || word == "false" || word == "inf" ||
      word == "nan")
    return std::nullopt;
  std::size_t before = first;  // what comes before the word: `=`, `[` or `,`
  while (before > 0 && (line[before - 1] == ' ' || line[before - 1] == '\t')) --before;
  std::size_t after = end;
  while (after < line.size() && (line[after] == ' ' || line[after] == '\t')) ++after;
  if (before == 0 || std::string_view("=[,").find(line[before - 1]) == std::string_view::npos ||
      (after < line.size() && std::string_view("#,]}").find(line[after]) == std::string_view::npos))
    return std::nullopt;
  std::string shown = "\"" + std::string(word) + "\"";
  if (line[before - 1] == '=') {
    std::string_view key = line.substr(0, before - 1);
    while (!key.empty() && (key.front() == ' ' || key.front() == '\t')) key.remove_prefix(1);
    while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.remove_suffix(1);
    shown = std::string(key) + " = " + shown;
  }
  std::size_t column = 1;
  for (std::size_t k = 0; k < first; ++k) column += (line[k] & 0xC0) != 0x80;
  return file + ":" + std::to_string(at.line) + ":" + std::to_string(column) +
         ": a string value needs quotes: " + shown;
}

}  // namespace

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
    if (const std::optional<std::string> m = bareWordMessage(text, e, file_.string()))
      throw InputError(*m);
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
