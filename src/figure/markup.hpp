/// @file markup.hpp
/// @brief Label text with real sub- and superscripts: `D_{ω}` and `10^{16}` mark runs drawn
/// smaller and lowered or raised. Any other text, underscores and carets included, is literal.
#pragma once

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

/// The runs of `markup`, in order, adjacent runs of one shift merged; no empty runs.
std::vector<TextRun> parseMarkup(std::string_view markup);

/// The label as one line of plain text, for messages: sub- and superscript runs are written in
/// Unicode sub- and superscript characters where every character has one ("L_{1}" → "L₁"),
/// and after "_" or "^" otherwise ("D_{ω}" → "D_ω").
std::string plainText(std::string_view markup);

}  // namespace loci
