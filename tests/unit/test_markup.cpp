/// @file test_markup.cpp
/// @brief Label markup: runs of sub- and superscripts, and the plain text of messages.
#include <gtest/gtest.h>

#include "figure/markup.hpp"

namespace loci {
namespace {

TEST(Markup, SplitsSubAndSuperscriptRuns) {
  EXPECT_EQ(parseMarkup("det D_{ω}"), (std::vector<TextRun>{{"det D", 0}, {"ω", -1}}));
  EXPECT_EQ(parseMarkup("×10^{16} mm⁶"),
            (std::vector<TextRun>{{"×10", 0}, {"16", 1}, {" mm⁶", 0}}));
  EXPECT_EQ(parseMarkup("a_{1}_{2}b"), (std::vector<TextRun>{{"a", 0}, {"12", -1}, {"b", 0}}));
}

TEST(Markup, LeavesOtherUnderscoresAndCaretsLiteral) {
  EXPECT_EQ(parseMarkup("my_design ^ 2"), (std::vector<TextRun>{{"my_design ^ 2", 0}}));
  EXPECT_EQ(parseMarkup("x_{open"), (std::vector<TextRun>{{"x_{open", 0}}));
  EXPECT_EQ(parseMarkup("end_"), (std::vector<TextRun>{{"end_", 0}}));
  EXPECT_TRUE(parseMarkup("").empty());
  EXPECT_EQ(parseMarkup("a_{}b"), (std::vector<TextRun>{{"ab", 0}}));
}

// What scenes/README.md calls unbalanced, each at the byte of the offending character.
TEST(Markup, UnbalancedBracesAreFoundWhereTheyAre) {
  for (const char* good : {"", "plain", "det D_{ω} = 0", "×10^{16}", "a_{1}^{2}", "{x}_{y}",
                           "{a {b} D_{c}}", "my_design ^ 2", "end_", "a_{}b", "set {1, 2}"})
    EXPECT_FALSE(markupProblem(good)) << good << ": " << markupProblem(good)->message;
  const auto problem = [](std::string_view markup) {
    const std::optional<MarkupProblem> p = markupProblem(markup);
    return p ? std::to_string(p->offset) + " " + p->message : std::string("none");
  };
  EXPECT_EQ(problem("D_{omega"), "1 '_{' is never closed by '}'");
  EXPECT_EQ(problem("10^{16 mm"), "2 '^{' is never closed by '}'");
  EXPECT_EQ(problem("x_{open"), "1 '_{' is never closed by '}'");  // drawn literally before
  EXPECT_EQ(problem("det D}"), "5 '}' closes no '{' or '_{' or '^{'");
  EXPECT_EQ(problem("D_{ω}}"), "6 '}' closes no '{' or '_{' or '^{'");  // ω is two bytes
  EXPECT_EQ(problem("a {b {c} d"), "2 '{' is never closed by '}'");
  EXPECT_EQ(problem("D_{a{b}}"),
            "4 '{' inside '_{…}': a sub- or superscript holds no braces (they do not nest)");
}

TEST(Markup, PlainTextUsesUnicodeScriptsWhereTheyExist) {
  EXPECT_EQ(plainText("L_{1}"), "L₁");
  EXPECT_EQ(plainText("×10^{-3}"), "×10⁻³");
  EXPECT_EQ(plainText("det D_{ω}"), "det D_ω");  // no subscript ω in Unicode
  EXPECT_EQ(plainText("plain"), "plain");
}

}  // namespace
}  // namespace loci
