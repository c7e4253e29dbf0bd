/// @file text.cpp
/// @brief One vtkTextActor per run of a label, each placed in pixels relative to the anchor
/// (a vtkCoordinate reference), so that runs of different sizes share their baseline.
#include "render/text.hpp"

#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkStdString.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "figure/markup.hpp"

namespace loci {
namespace {

constexpr double kScriptSize = 0.7;     // sub- and superscripts, relative to the line
constexpr double kSubscriptDrop = 0.2;  // below the baseline, in line sizes
constexpr double kSuperscriptRise = 0.38;
constexpr double kLinePitch = 1.3;  // baseline to baseline, in line heights: room for scripts

/// VTK's text renders at the window's DPI, 72 by default: a point is a pixel.
constexpr int kDpi = 72;

}  // namespace

RunExtent runExtent(const std::string& text, int size, bool bold) {
  vtkNew<vtkTextProperty> p;
  styleText(p, size, bold);
  p->SetJustificationToLeft();
  p->SetVerticalJustificationToBottom();
  vtkTextRenderer::Metrics m;
  RunExtent r;
  if (vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
      renderer && renderer->GetMetrics(p, vtkStdString(text), m, kDpi)) {
    r.width = m.BoundingBox[1] - m.BoundingBox[0] + 1;
    r.ascent = m.Ascent[1];
    r.descent = -m.Descent[1];
  }
  return r;
}

namespace {

struct PlacedRun {
  std::string text;
  int size;
  double x, baseline;
  RunExtent metrics;
};

/// The runs of one line, placed from x = 0 on baseline 0; returns the line's width.
double placeLine(const std::string& line, const TextStyle& style, std::vector<PlacedRun>& out) {
  double x = 0;
  for (const TextRun& run : parseMarkup(line)) {
    const int size =
        static_cast<int>(std::lround(run.shift == 0 ? style.size : kScriptSize * style.size));
    const RunExtent m = runExtent(run.text, size, style.bold);
    const double baseline = run.shift < 0   ? -kSubscriptDrop * style.size
                            : run.shift > 0 ? kSuperscriptRise * style.size
                                            : 0.0;
    out.push_back({run.text, size, x, baseline, m});
    x += m.width;
  }
  return x;
}

std::vector<std::string> linesOf(const std::string& markup) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = markup.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.push_back(markup.substr(start, nl - start));
  lines.push_back(markup.substr(start));
  return lines;
}

}  // namespace

std::array<double, 2> measureText(const std::string& markup, const TextStyle& style) {
  const RunExtent line = runExtent("Hg", static_cast<int>(std::lround(style.size)), style.bold);
  double width = 0;
  const std::vector<std::string> lines = linesOf(markup);
  for (const std::string& l : lines) {
    std::vector<PlacedRun> runs;
    width = std::max(width, placeLine(l, style, runs));
  }
  const double lineHeight = line.ascent + line.descent;
  return {width, lineHeight + kLinePitch * lineHeight * static_cast<double>(lines.size() - 1)};
}

std::string wrapText(const std::string& markup, const TextStyle& style, double maxWidth) {
  // Words: split at spaces outside braces.
  std::vector<std::string> words(1);
  int depth = 0;
  for (char ch : markup) {
    depth += ch == '{' ? 1 : ch == '}' ? -1 : 0;
    if (ch == ' ' && depth == 0)
      words.emplace_back();
    else
      words.back() += ch;
  }
  std::string out, line;
  for (const std::string& word : words) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && measureText(longer, style)[0] > maxWidth) {
      out += line + "\n";
      line = word;
    } else {
      line = longer;
    }
  }
  return out + line;
}

void addText(vtkRenderer* renderer, const std::string& markup, const TextStyle& style,
             const Anchor& anchor, int horizontal, int vertical, double dx, double dy,
             double degrees, vtkRenderer* glyphLayer) {
  if (style.background && glyphLayer == nullptr)
    throw std::logic_error("addText: a label on a box draws its glyphs in a layer over it");
  const RunExtent line = runExtent("Hg", static_cast<int>(std::lround(style.size)), style.bold);
  const double lineHeight = line.ascent + line.descent;
  const std::vector<std::string> lines = linesOf(markup);
  const double height =
      lineHeight + kLinePitch * lineHeight * static_cast<double>(lines.size() - 1);

  // The reference point: the anchor itself.
  vtkNew<vtkCoordinate> reference;
  if (anchor.world)
    reference->SetCoordinateSystemToWorld();
  else
    reference->SetCoordinateSystemToNormalizedViewport();
  reference->SetValue(anchor.at[0], anchor.at[1], anchor.at[2]);

  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    std::vector<PlacedRun> runs;
    const double width = placeLine(lines[k], style, runs);
    // The line's box in label coordinates: x from 0, the line's baseline at y.
    const double x0 = horizontal == VTK_TEXT_LEFT       ? 0.0
                      : horizontal == VTK_TEXT_CENTERED ? -0.5 * width
                                                        : -width;
    const double top = vertical == VTK_TEXT_TOP        ? 0.0
                       : vertical == VTK_TEXT_CENTERED ? 0.5 * height
                                                       : height;
    const double baseline = top - line.ascent - kLinePitch * lineHeight * static_cast<double>(k);
    for (const PlacedRun& run : runs) {
      // The run's bottom-left corner (bottom of its own font line), turned about the anchor.
      const double x = x0 + run.x, y = baseline + run.baseline - run.metrics.descent;
      const auto runActor = [&](bool boxOnly) {
        auto actor = vtkSmartPointer<vtkTextActor>::New();
        actor->SetInput(run.text.c_str());
        vtkTextProperty* p = actor->GetTextProperty();
        styleText(p, run.size, style.bold);
        p->SetJustificationToLeft();
        p->SetVerticalJustificationToBottom();
        p->SetOrientation(degrees);
        if (boxOnly) {  // white glyphs on an opaque white box: the box alone
          p->SetColor(1, 1, 1);
          p->SetBackgroundColor(1, 1, 1);
          p->SetBackgroundOpacity(1);
        } else {
          p->SetColor(style.colour[0], style.colour[1], style.colour[2]);
        }
        actor->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
        actor->GetPositionCoordinate()->SetReferenceCoordinate(reference);
        actor->GetPositionCoordinate()->SetValue(dx + c * x - s * y, dy + s * x + c * y);
        return actor;
      };
      if (style.background) renderer->AddActor2D(runActor(true));
      (style.background ? glyphLayer : renderer)->AddActor2D(runActor(false));
    }
  }
}

}  // namespace loci
