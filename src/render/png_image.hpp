/// @file png_image.hpp
/// @brief PNG files to and from plain RGB images (compare/image_metric.hpp).
#pragma once

#include <filesystem>
#include <string>

#include "compare/image_metric.hpp"
#include "figure/provenance.hpp"

class vtkImageData;

namespace loci {

/// Reads a PNG (grey, grey + alpha, RGB or RGBA; alpha dropped) into RGB. Throws InputError
/// naming the file when it is missing, unreadable, not a PNG, truncated or damaged.
RgbImage readPng(const std::filesystem::path& file);

/// The PNG encoding of an RGB image.
std::string encodePng(const RgbImage& image);

/// A rendered vtkImageData (RGB, rows from the bottom) as an RgbImage.
RgbImage toRgbImage(vtkImageData* image);

}  // namespace loci
