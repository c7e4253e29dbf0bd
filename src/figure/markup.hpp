/// @file markup.hpp
/// @brief Label text with real sub- and superscripts: `D_{ω}` and `10^{16}` mark runs drawn
/// smaller and lowered or raised. Any other text, underscores and carets included, is literal.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace loci {

/// One run of a label: its text and its position (0 on the line, −1 subscript, +1 superscript).
struct TextRun {
  std::string text;
  int shift = 0;
  bool operator==(const TextRun&) const = default;
};

/// Where markup is unbalanced, and how (scenes/README.md, "Markup"): `_{` or `^{` opens a
/// script run that ends at the next `}`, and holds no `{`; outside script runs, `{` and `}` pair
/// up as literal braces. So each of these is a problem: a `_{` or `^{` with no `}` after it, a
/// `{` inside a script run, a `}` that closes nothing, a literal `{` never closed.
struct MarkupProblem {
  std::size_t offset;   ///< of the offending `_`, `^`, `{` or `}`, in bytes
  std::string message;  ///< "'_{' is never closed", ...
};

/// The first problem of `markup`, if it has one.
std::optional<MarkupProblem> markupProblem(std::string_view markup);

/// The runs of `markup`, in order, adjacent runs of one shift merged; no empty runs.
std::vector<TextRun> parseMarkup(std::string_view markup);

/// The label as one line of plain text, for messages: sub- and superscript runs are written in
/// Unicode sub- and superscript characters where every character has one ("L_{1}" → "L₁"),
/// and after "_" or "^" otherwise ("D_{ω}" → "D_ω").
std::string plainText(std::string_view markup);

}  // namespace loci
