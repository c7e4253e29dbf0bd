/// @file markup.cpp
#include "figure/markup.hpp"

#include <array>
#include <optional>
#include <utility>

namespace loci {
namespace {

/// Unicode's sub- or superscript form of `text`, if every character has one.
std::optional<std::string> scripted(const std::string& text, int shift) {
  static constexpr std::array<std::pair<char, const char*>, 14> kSub{{{'0', "₀"},
                                                                      {'1', "₁"},
                                                                      {'2', "₂"},
                                                                      {'3', "₃"},
                                                                      {'4', "₄"},
                                                                      {'5', "₅"},
                                                                      {'6', "₆"},
                                                                      {'7', "₇"},
                                                                      {'8', "₈"},
                                                                      {'9', "₉"},
                                                                      {'i', "ᵢ"},
                                                                      {'+', "₊"},
                                                                      {'-', "₋"},
                                                                      {'x', "ₓ"}}};
  static constexpr std::array<std::pair<char, const char*>, 13> kSup{{{'0', "⁰"},
                                                                      {'1', "¹"},
                                                                      {'2', "²"},
                                                                      {'3', "³"},
                                                                      {'4', "⁴"},
                                                                      {'5', "⁵"},
                                                                      {'6', "⁶"},
                                                                      {'7', "⁷"},
                                                                      {'8', "⁸"},
                                                                      {'9', "⁹"},
                                                                      {'i', "ⁱ"},
                                                                      {'+', "⁺"},
                                                                      {'-', "⁻"}}};
  std::string out;
  for (char ch : text) {
    const char* found = nullptr;
    if (shift < 0) {
      for (const auto& [c, s] : kSub)
        if (c == ch) found = s;
    } else {
      for (const auto& [c, s] : kSup)
        if (c == ch) found = s;
    }
    if (found == nullptr) return std::nullopt;
    out += found;
  }
  return out;
}

}  // namespace

std::optional<MarkupProblem> markupProblem(std::string_view markup) {
  std::vector<std::size_t> open;  // the literal `{`s not closed yet
  for (std::size_t k = 0; k < markup.size(); ++k) {
    const char c = markup[k];
    if ((c == '_' || c == '^') && k + 1 < markup.size() && markup[k + 1] == '{') {
      const std::size_t close = markup.find_first_of("{}", k + 2);
      const std::string run = std::string(1, c) + "{";
      if (close == std::string_view::npos)
        return MarkupProblem{k, "'" + run + "' is never closed by '}'"};
      if (markup[close] == '{')
        return MarkupProblem{close, "'{' inside '" + run +
                                        "…}': a sub- or superscript holds no "
                                        "braces (they do not nest)"};
      k = close;
    } else if (c == '{') {
      open.push_back(k);
    } else if (c == '}') {
      if (open.empty()) return MarkupProblem{k, "'}' closes no '{' or '_{' or '^{'"};
      open.pop_back();
    }
  }
  if (!open.empty()) return MarkupProblem{open.front(), "'{' is never closed by '}'"};
  return std::nullopt;
}

std::vector<TextRun> parseMarkup(std::string_view markup) {
  std::vector<TextRun> runs;
  const auto add = [&](std::string_view text, int shift) {
    if (text.empty()) return;
    if (!runs.empty() && runs.back().shift == shift)
      runs.back().text += text;
    else
      runs.push_back({std::string(text), shift});
  };
  std::size_t k = 0;
  while (k < markup.size()) {
    const std::size_t mark = markup.find_first_of("_^", k);
    if (mark == std::string_view::npos || mark + 1 >= markup.size() || markup[mark + 1] != '{') {
      const std::size_t end = mark == std::string_view::npos ? markup.size() : mark + 1;
      add(markup.substr(k, end - k), 0);
      k = end;
      continue;
    }
    const std::size_t close = markup.find('}', mark + 2);
    if (close == std::string_view::npos) {  // unclosed: literal
      add(markup.substr(k), 0);
      break;
    }
    add(markup.substr(k, mark - k), 0);
    add(markup.substr(mark + 2, close - mark - 2), markup[mark] == '_' ? -1 : 1);
    k = close + 1;
  }
  return runs;
}

std::string plainText(std::string_view markup) {
  std::string out;
  for (const TextRun& run : parseMarkup(markup)) {
    if (run.shift == 0) {
      out += run.text;
    } else if (const auto s = scripted(run.text, run.shift)) {
      out += *s;
    } else {
      out += (run.shift < 0 ? "_" : "^") + run.text;
    }
  }
  return out;
}

}  // namespace loci
