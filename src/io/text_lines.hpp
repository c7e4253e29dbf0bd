/// @file text_lines.hpp
/// @brief Line-oriented text input as loci's CSV readers share it: lines of bounded length read
/// one at a time (so that no input is read whole), trimmed, with the file and line for messages;
/// fields split at commas (or at blanks), numbers parsed exactly.
#pragma once

#include <array>
#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace loci {

class TextLines {
 public:
  static constexpr std::size_t kMaxLine = 4096;

  TextLines(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  /// The next line, trimmed of blanks and of a CR at its end; nullopt at the end of the input.
  /// Throws InputError for a line beyond kMaxLine characters, a NUL byte, or a read error.
  std::optional<std::string_view> next();

  /// Whether the next line is already buffered (reading it will not wait for the writer).
  bool buffered() const { return in_.rdbuf()->in_avail() > 0; }

  long line() const { return line_; }
  const std::string& name() const { return name_; }
  /// "NAME:LINE: ", the start of a message about the current line.
  std::string where() const { return name_ + ":" + std::to_string(line_) + ": "; }

 private:
  std::istream& in_;
  std::string name_;
  long line_ = 0;
  std::array<char, kMaxLine + 2> buffer_{};
};

/// The fields of a line: split at commas when it has one, else at runs of blanks; each trimmed.
std::vector<std::string_view> splitFields(std::string_view line);

/// The number `text` spells, all of it (decimal or scientific, as std::from_chars reads them, a
/// leading '+' allowed); nullopt when it is not one.
std::optional<double> parseNumber(std::string_view text);

/// Appends the shortest text that reads back as x (std::to_chars); −0 as "0".
void appendNumber(std::string& out, double x);

}  // namespace loci
