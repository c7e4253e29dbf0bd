/// @file figure_digest.cpp
/// @brief The digest of a figure the image tests check exactly (tests/README.md, "Image tests
/// and baselines"): the SHA-256 of what the PNG shows and says, not of how it is encoded —
///
///     "loci figure digest 1\n"
///     "KEY=VALUE\n" for every provenance entry but Software, in `loci info`'s order (by key)
///     "pixels WIDTH HEIGHT\n"
///     the RGB bytes, rows from the top
///
/// so that a new loci version that draws the same figure, or another zlib's compression, keeps
/// the digest, while any pixel or any input file's digest (scene, manipulator, path CSVs) moves
/// it. Prints "DIGEST  NAME" a file (NAME: the file's stem, or PREFIX/stem), sha256sum's layout.
///     loci_figure_digest [--prefix PREFIX] FIGURE.png...
/// Exit 2 naming the file for one that is not a loci PNG.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "io/sha256.hpp"
#include "io/figure_metadata.hpp"
#include "render/png_image.hpp"

int main(int argc, char** argv) {
  std::string prefix;
  int first = 1;
  if (argc > 2 && std::string(argv[1]) == "--prefix") {
    prefix = std::string(argv[2]) + "/";
    first = 3;
  }
  if (first >= argc) {
    std::cerr << "usage: loci_figure_digest [--prefix PREFIX] FIGURE.png...\n";
    return 2;
  }
  try {
    for (int k = first; k < argc; ++k) {
      const std::filesystem::path file = argv[k];
      std::string text = "loci figure digest 1\n";
      for (const loci::ProvenanceEntry& e : loci::readFigureProvenance(file))
        if (e.key != loci::kSoftwareKey) text += e.key + "=" + e.value + "\n";
      const loci::RgbImage image = loci::readPng(file);
      text += "pixels " + std::to_string(image.width) + " " + std::to_string(image.height) + "\n";
      text.append(reinterpret_cast<const char*>(image.rgb.data()), image.rgb.size());
      std::cout << loci::sha256Hex(text) << "  " << prefix << file.stem().string() << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "loci_figure_digest: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
