/// @file figure_metadata.cpp
#include "render/figure_metadata.hpp"

#include <fstream>
#include <string>

#include "io/input_error.hpp"
#include "render/png_image.hpp"

namespace loci {

Provenance readFigureProvenance(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(file.string() + ": is a directory, not a figure");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be opened for reading");
  std::string head(8, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  Provenance found;
  std::string format;
  if (head.rfind("\x89PNG\r\n\x1a\n", 0) == 0) {
    format = "PNG";
    found = readPngText(file);
  } else {
    throw InputError(file.string() + ": not a figure (loci's figures are PNG files)");
  }
  if (!isLociProvenance(found))
    throw InputError(file.string() + ": a " + format +
                     " without loci's provenance (it was not written by loci render)");
  return found;
}

}  // namespace loci
