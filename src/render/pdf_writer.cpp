/// @file pdf_writer.cpp
/// @brief A vector page as PDF through cairo: paths, text in DejaVu Sans embedded as a subset
/// with its Unicode map (selectable and searchable), gradients, pictures at their own
/// resolution, and the provenance in the document information (Keywords, as JSON).
#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "render/vector_page.hpp"

namespace loci {
namespace {

constexpr const char* kRegularFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* kBoldFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

/// DejaVu Sans as cairo font faces, from the files VTK draws with; loaded once, kept for the
/// process (cairo keeps its faces too).
cairo_font_face_t* fontFace(bool bold) {
  static std::once_flag once;
  static cairo_font_face_t* faces[2] = {nullptr, nullptr};
  std::call_once(once, [] {
    static FT_Library library = nullptr;
    if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("cannot start FreeType");
    for (int b = 0; b < 2; ++b) {
      FT_Face face = nullptr;
      if (FT_New_Face(library, b ? kBoldFont : kRegularFont, 0, &face) != 0)
        throw std::runtime_error(std::string("cannot read the font ") +
                                 (b ? kBoldFont : kRegularFont));
      faces[b] = cairo_ft_font_face_create_for_ft_face(face, 0);
    }
  });
  return faces[bold ? 1 : 0];
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void colour(cairo_t* cr, const Rgb& c) {
  cairo_set_source_rgb(cr, c[0], c[1], c[2]);
}

void draw(cairo_t* cr, const VectorPath& p) {
  for (std::size_t k = 0; k < p.points.size(); ++k)
    (k ? cairo_line_to : cairo_move_to)(cr, p.points[k][0], p.points[k][1]);
  if (p.closed) cairo_close_path(cr);
  colour(cr, p.colour);
  if (p.filled) {
    cairo_fill(cr);
  } else {
    cairo_set_line_width(cr, p.width);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_stroke(cr);
  }
}

void draw(cairo_t* cr, const VectorText& t) {
  cairo_save(cr);
  cairo_translate(cr, t.origin[0], t.origin[1]);
  cairo_rotate(cr, -t.degrees * M_PI / 180);
  if (t.background) {
    cairo_rectangle(cr, 0, -t.ascent, t.width, t.ascent + t.descent);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill(cr);
  }
  if (!t.ink) {
    cairo_restore(cr);
    return;
  }
  cairo_set_font_face(cr, fontFace(t.bold));
  cairo_set_font_size(cr, t.size);
  // As wide as VTK drew it, which placed the next run (a subscript) after it: its hinted
  // advances differ from the outlines' by a few per cent at small sizes.
  cairo_text_extents_t extents;
  cairo_text_extents(cr, t.text.c_str(), &extents);
  if (t.width > 0 && extents.x_advance > 0) cairo_scale(cr, t.width / extents.x_advance, 1);
  colour(cr, t.colour);
  cairo_move_to(cr, 0, 0);
  cairo_show_text(cr, t.text.c_str());
  cairo_restore(cr);
}

void draw(cairo_t* cr, const VectorGradient& g) {
  cairo_pattern_t* pattern = g.horizontal ? cairo_pattern_create_linear(g.rect[0], 0, g.rect[2], 0)
                                          : cairo_pattern_create_linear(0, g.rect[3], 0, g.rect[1]);
  for (std::size_t k = 0; k < g.t.size(); ++k)
    cairo_pattern_add_color_stop_rgb(pattern, g.t[k], g.stops[k][0], g.stops[k][1], g.stops[k][2]);
  cairo_rectangle(cr, g.rect[0], g.rect[1], g.rect[2] - g.rect[0], g.rect[3] - g.rect[1]);
  cairo_set_source(cr, pattern);
  cairo_fill(cr);
  cairo_pattern_destroy(pattern);
}

void draw(cairo_t* cr, const VectorPicture& p) {
  const RgbImage& image = p.pixels;
  if (image.width <= 0 || image.height <= 0) return;
  cairo_surface_t* surface =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height);
  const int stride = cairo_image_surface_get_stride(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* rgb = image.pixel(x, y);
      const std::uint32_t word =
          (std::uint32_t{rgb[0]} << 16) | (std::uint32_t{rgb[1]} << 8) | rgb[2];
      std::memcpy(data + static_cast<std::ptrdiff_t>(y) * stride + 4 * x, &word, 4);
    }
  cairo_surface_mark_dirty(surface);
  const auto [x0, y0, x1, y1] = p.rect;
  cairo_save(cr);
  cairo_translate(cr, x0, y0);
  cairo_scale(cr, (x1 - x0) / image.width, (y1 - y0) / image.height);
  cairo_set_source_surface(cr, surface, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
  cairo_rectangle(cr, 0, 0, image.width, image.height);
  cairo_fill(cr);
  cairo_restore(cr);
  cairo_surface_destroy(surface);
}

}  // namespace

std::string encodePdf(const VectorPage& page) {
  std::string out;
  const double points = 72 / page.pixelsPerInch;
  cairo_surface_t* surface =
      cairo_pdf_surface_create_for_stream(append, &out, page.width * points, page.height * points);
  nlohmann::ordered_json provenance;
  std::string software;
  for (const ProvenanceEntry& e : page.provenance) {
    provenance[e.key] = e.value;
    if (e.key == kSoftwareKey) software = e.value;
  }
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, page.title.c_str());
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, software.c_str());
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_SUBJECT,
                                 "loci figure; its provenance is the JSON of Keywords");
  cairo_pdf_surface_set_metadata(
      surface, CAIRO_PDF_METADATA_KEYWORDS,
      provenance.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace).c_str());
  // The creation date: SOURCE_DATE_EPOCH's when it is set (reproducible builds' convention,
  // which cairo 1.16 does not read), so that a pipeline can make PDFs the same to the byte;
  // else cairo's, the time of rendering.
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch && *epoch) {
    char* end = nullptr;
    const long long seconds = std::strtoll(epoch, &end, 10);
    const std::time_t t = static_cast<std::time_t>(seconds);
    std::tm utc{};
    if (*end == '\0' && seconds >= 0 && gmtime_r(&t, &utc)) {
      char date[32];
      std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
      cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, date);
    }
  }
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, points, points);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  for (const VectorGroup& group : page.groups) {
    cairo_save(cr);
    const auto [x0, y0, x1, y1] = group.clip;
    cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
    cairo_clip(cr);
    if (group.background) {
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_paint(cr);
    }
    for (const auto& item : group.items) std::visit([&](const auto& i) { draw(cr, i); }, item);
    cairo_restore(cr);
  }
  cairo_show_page(cr);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t finished = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS || finished != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(
        std::string("cannot write the PDF: ") +
        cairo_status_to_string(status != CAIRO_STATUS_SUCCESS ? status : finished));
  return out;
}

}  // namespace loci
