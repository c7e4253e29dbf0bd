/// @file test_text.cpp
/// @brief Labels keep their whole ink: a label on an opaque box draws exactly the pixels it draws
/// without one (on white), at every scale; and a key's rows keep to the room they are given.
#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "render/offscreen_window.hpp"
#include "render/plot_key.hpp"
#include "render/png_image.hpp"
#include "render/text.hpp"

namespace loci {
namespace {

/// The label drawn alone, left-bottom at (20, 20) of a 600 × 120 white window; on a box, its
/// glyphs in a layer over it, as panels draw such labels (PanelCanvas::addOverlay).
RgbImage drawn(OffscreenWindow& window, const std::string& markup, double size, bool background,
               bool glyphsOver = true) {
  window.clear();
  window.resize(600, 120);
  vtkNew<vtkRenderer> r, over;
  r->SetBackground(1, 1, 1);
  over->SetLayer(1);
  over->SetActiveCamera(r->GetActiveCamera());
  window.window()->SetNumberOfLayers(2);
  window.window()->AddRenderer(r);
  window.window()->AddRenderer(over);
  addText(r, markup, TextStyle{size, false, kBlack, background}, Anchor::inViewport(0, 0),
          VTK_TEXT_LEFT, VTK_TEXT_BOTTOM, 20, 20, 0, glyphsOver ? over.Get() : r.Get());
  return toRgbImage(window.render());
}

int inkedPixels(const RgbImage& image) {
  int count = 0;
  for (std::size_t k = 0; k < image.rgb.size(); k += 3)
    if (image.rgb[k] < 128) ++count;
  return count;
}

TEST(Text, ALabelOnItsBoxDrawsEveryPixelItDrawsWithout) {
  OffscreenWindow window;
  // The runs of a statement and of a mark's label: subscripts and superscripts between words,
  // at the sizes of figures 400 to 3000 pixels wide.
  for (const std::string& markup :
       {std::string("det D_{ω} = 0 everywhere: the design is architecturally singular"),
        std::string("L_{1} = 10^{4} mm, q_{0}, x^{2}_{ω}")})
    for (double size : {6.0, 8.0, 12.0, 15.0, 45.0}) {
      const RgbImage plain = drawn(window, markup, size, false);
      const RgbImage boxed = drawn(window, markup, size, true);
      ASSERT_EQ(plain.rgb.size(), boxed.rgb.size());
      // The glyphs blend over the box in another layer: a rounding of their edges' blending,
      // one level in 255, is all that may differ; ink cut away differs by a hundred and more.
      int differing = 0, largest = 0;
      for (std::size_t k = 0; k < plain.rgb.size(); ++k) {
        const int d = std::abs(int(plain.rgb[k]) - int(boxed.rgb[k]));
        largest = std::max(largest, d);
        differing += d > 2;
      }
      EXPECT_EQ(differing, 0) << markup << " at " << size << " px: " << differing
                              << " channel values differ by more than 2 (largest " << largest
                              << "): ink cut by a box drawn over it";
      EXPECT_GT(inkedPixels(plain), 20) << markup << " at " << size << " px";
    }
}

TEST(Text, BoxesInTheGlyphsRendererWouldCutTheirInk) {
  // Why the layer: VTK draws a 2D actor's opaque pixels into the depth buffer, so in one renderer
  // a run's box hides the ink of a later run that falls on it.
  OffscreenWindow window;
  const std::string markup = "det D_{ω} = 0 everywhere: the design is architecturally singular";
  const RgbImage plain = drawn(window, markup, 15, false);
  const RgbImage oneRenderer = drawn(window, markup, 15, true, false);
  int cut = 0;
  for (std::size_t k = 0; k < plain.rgb.size(); k += 3)
    cut += oneRenderer.rgb[k] - plain.rgb[k] > 100;
  EXPECT_GT(cut, 20) << "boxes in the glyphs' own renderer no longer hide them: the layer may go";
}

TEST(Text, ALabelOnABoxNeedsALayerForItsGlyphs) {
  vtkNew<vtkRenderer> r;
  EXPECT_THROW(addText(r, "1", TextStyle{15, false, kBlack, true}, Anchor::inViewport(0, 0),
                       VTK_TEXT_LEFT, VTK_TEXT_BOTTOM),
               std::logic_error);
}

TEST(PlotKey, EntriesFlowIntoRowsWithinTheRoom) {
  const TextStyle label{15};
  const std::vector<KeyEntry> entries{
      {"━ L_{1}"}, {"━ L_{2}"}, {"━ L_{3}"}, {"● where all three meet: 6 orientations"}};
  // Wide: all four side by side.
  const std::vector<KeyRow> wide = flowKey(entries, label, 2000, 18);
  ASSERT_EQ(wide.size(), 1u);
  EXPECT_EQ(wide[0].items.size(), 4u);
  double x = 0;
  for (const KeyItem& item : wide[0].items) {
    EXPECT_GE(item.x, x);  // in order, apart
    x = item.x + item.width + 18 - 1e-9;
  }
  // Narrow: every row within the room, every entry once.
  const double room = 1.05 * measureText(entries[3].text, label)[0];
  const std::vector<KeyRow> narrow = flowKey(entries, label, room, 18);
  std::size_t items = 0;
  for (const KeyRow& row : narrow) {
    EXPECT_LE(row.width, room);
    items += row.items.size();
  }
  EXPECT_EQ(items, 4u);
  EXPECT_GE(narrow.size(), 2u);
  // A statement gets rows of its own, wrapped to the room.
  std::vector<KeyEntry> said = entries;
  said.push_back({"L_{1} = 5000 mm is not reached: L_{1} spans 231.1–548.8 mm", {0, 0, 0}, true});
  const std::vector<KeyRow> rows = flowKey(said, label, 200, 18);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.back().items.size(), 1u);
  for (const KeyRow& row : rows) EXPECT_LE(row.width, 200.0);
}

}  // namespace
}  // namespace loci
