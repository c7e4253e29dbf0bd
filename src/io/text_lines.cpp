/// @file text_lines.cpp
#include "io/text_lines.hpp"

#include <charconv>
#include <cstdlib>

#include "io/input_error.hpp"

namespace loci {
namespace {

bool blank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

std::optional<std::string_view> TextLines::next() {
  in_.getline(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  ++line_;
  if (in_.bad()) throw InputError(name_ + ": cannot be read");
  const std::streamsize count = in_.gcount();  // the characters taken, with the '\n' if any
  if (in_.fail() && !in_.eof())
    throw InputError(where() + "a line longer than " + std::to_string(kMaxLine) +
                     " characters: not a text file of rows");
  if (count == 0 && in_.eof()) return std::nullopt;
  const std::string_view raw(buffer_.data(), static_cast<std::size_t>(count) - !in_.eof());
  if (raw.find('\0') != std::string_view::npos)
    throw InputError(where() + "a NUL byte: not a text file");
  return trimmed(raw);
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  if (line.find(',') != std::string_view::npos) {
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      fields.push_back(trimmed(line.substr(start, comma - start)));
      if (comma == std::string_view::npos) return fields;
      start = comma + 1;
    }
  }
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && blank(line[k])) ++k;
    const std::size_t start = k;
    while (k < line.size() && !blank(line[k])) ++k;
    if (k > start) fields.push_back(line.substr(start, k - start));
  }
  return fields;
}

std::optional<double> parseNumber(std::string_view text) {
  const std::size_t typed = text.size();
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty() || text.front() == '+' || (text.size() < typed && text.front() == '-'))
    return std::nullopt;
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (end != text.data() + text.size()) return std::nullopt;
  if (error == std::errc::result_out_of_range)  // beyond a double (±inf) or below its least
    return std::strtod(std::string(text).c_str(), nullptr);
  if (error != std::errc()) return std::nullopt;
  return value;
}

void appendNumber(std::string& out, double x) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, x + 0.0);  // −0 → 0
  out.append(buffer, error == std::errc() ? end : buffer);
}

}  // namespace loci
