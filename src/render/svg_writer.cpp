/// @file svg_writer.cpp
/// @brief A vector page as SVG 1.1: paths for curves and frames, <text> in DejaVu Sans (so
/// that the words are selectable and searchable), gradients, pictures as embedded PNGs, and
/// the provenance in <metadata>.
#include <cmath>
#include <cstdio>
#include <string>

#include "io/base64.hpp"
#include "render/png_image.hpp"
#include "render/vector_page.hpp"

namespace loci {
namespace {

/// A coordinate to 1e-5 pixel, without trailing zeros.
std::string num(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.5f", std::abs(x) < 5e-6 ? 0.0 : x);
  std::string s = text;
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string hex(const Rgb& c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", static_cast<int>(std::lround(255 * c[0])),
                static_cast<int>(std::lround(255 * c[1])),
                static_cast<int>(std::lround(255 * c[2])));
  return text;
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char ch : text) switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        // XML 1.0 allows no C0 control character but tab, newline and carriage return.
        if (static_cast<unsigned char>(ch) >= 0x20 || ch == '\t' || ch == '\n' || ch == '\r')
          out += ch;
    }
  return out;
}

std::string rect(const std::array<double, 4>& r, const std::string& attributes) {
  return "<rect x=\"" + num(r[0]) + "\" y=\"" + num(r[1]) + "\" width=\"" + num(r[2] - r[0]) +
         "\" height=\"" + num(r[3] - r[1]) + "\" " + attributes + "/>\n";
}

struct Writer {
  std::string defs, body;
  int ids = 0;

  void item(const VectorPath& p) {
    std::string d;
    for (std::size_t k = 0; k < p.points.size(); ++k)
      d += (k ? " L" : "M") + num(p.points[k][0]) + " " + num(p.points[k][1]);
    if (p.closed) d += " Z";
    body += "<path";
    if (!p.role.empty()) body += " class=\"" + p.role + "\"";
    body += " d=\"" + d + "\" ";
    body += p.filled ? "fill=\"" + hex(p.colour) + "\" stroke=\"none\""
                     : "fill=\"none\" stroke=\"" + hex(p.colour) + "\" stroke-width=\"" +
                           num(p.width) + "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
    body += "/>\n";
  }

  void item(const VectorText& t) {
    body += "<g transform=\"translate(" + num(t.origin[0]) + " " + num(t.origin[1]) + ")" +
            (t.degrees != 0 ? " rotate(" + num(-t.degrees) + ")" : "") + "\">";
    if (t.background) body += rect({0, -t.ascent, t.width, t.descent}, "fill=\"#ffffff\"");
    if (!t.ink) {
      body += "</g>\n";
      return;
    }
    // As wide as VTK drew it, which placed the next run (a subscript) after it.
    body += "<text x=\"0\" y=\"0\" font-family=\"DejaVu Sans\" font-size=\"" + num(t.size) + "\"" +
            (t.width > 0 ? " textLength=\"" + num(t.width) + "\" lengthAdjust=\"spacingAndGlyphs\""
                         : "") +
            (t.bold ? " font-weight=\"bold\"" : "") + " fill=\"" + hex(t.colour) + "\">" +
            escaped(t.text) + "</text></g>\n";
  }

  void item(const VectorGradient& g) {
    const std::string id = "gradient" + std::to_string(ids++);
    defs +=
        "<linearGradient id=\"" + id + "\" gradientUnits=\"userSpaceOnUse\" " +
        (g.horizontal
             ? "x1=\"" + num(g.rect[0]) + "\" y1=\"0\" x2=\"" + num(g.rect[2]) + "\" y2=\"0\">"
             : "x1=\"0\" y1=\"" + num(g.rect[3]) + "\" x2=\"0\" y2=\"" + num(g.rect[1]) + "\">");
    for (std::size_t k = 0; k < g.t.size(); ++k)
      defs += "<stop offset=\"" + num(g.t[k]) + "\" stop-color=\"" + hex(g.stops[k]) + "\"/>";
    defs += "</linearGradient>\n";
    body += rect(g.rect, "fill=\"url(#" + id + ")\"");
  }

  void item(const VectorPicture& p) {
    const auto [x0, y0, x1, y1] = p.rect;
    body += "<image x=\"" + num(x0) + "\" y=\"" + num(y0) + "\" width=\"" + num(x1 - x0) +
            "\" height=\"" + num(y1 - y0) +
            "\" preserveAspectRatio=\"none\" xlink:href=\"data:image/png;base64," +
            base64(encodePng(p.pixels)) + "\"/>\n";
  }
};

}  // namespace

std::string encodeSvg(const VectorPage& page) {
  Writer w;
  for (const VectorGroup& group : page.groups) {
    const std::string clip = "clip" + std::to_string(w.ids++);
    w.defs += "<clipPath id=\"" + clip + "\">" + rect(group.clip, "") + "</clipPath>\n";
    const bool picture =
        group.items.size() == 1 && std::holds_alternative<VectorPicture>(group.items[0]);
    w.body += "<g class=\"" + std::string(picture ? "scene" : "plot") + "\" clip-path=\"url(#" +
              clip + ")\">\n";
    if (group.background && !picture) w.body += rect(group.clip, "fill=\"#ffffff\"");
    for (const auto& item : group.items) std::visit([&](const auto& i) { w.item(i); }, item);
    w.body += "</g>\n";
  }
  std::string svg =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
      "version=\"1.1\" xml:space=\"preserve\" width=\"" +
      num(page.width / page.pixelsPerInch) + "in\" height=\"" +
      num(page.height / page.pixelsPerInch) + "in\" viewBox=\"0 0 " + num(page.width) + " " +
      num(page.height) + "\">\n<title>" + escaped(page.title) + "</title>\n" +
      "<metadata id=\"loci-provenance\"><loci:provenance xmlns:loci=\"urn:loci:provenance\">\n";
  for (const ProvenanceEntry& e : page.provenance)
    svg += "<loci:entry key=\"" + escaped(e.key) + "\" value=\"" + escaped(e.value) + "\"/>\n";
  svg += "</loci:provenance></metadata>\n<defs>\n" + w.defs + "</defs>\n" +
         rect({0, 0, page.width, page.height}, "fill=\"#ffffff\"") + w.body + "</svg>\n";
  return svg;
}

}  // namespace loci
