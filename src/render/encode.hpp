/// @file encode.hpp
/// @brief Figures and their data as bytes: PNG, VTK XML image data (.vti) and poly data (.vtp).
#pragma once

#include <string>

#include "figure/provenance.hpp"

class vtkImageData;
class vtkPolyData;

namespace loci {

/// The PNG of `image`, with a tEXt chunk for each provenance entry (key, value).
std::string encodePng(vtkImageData* image, const Provenance& provenance = {});
std::string encodeVti(vtkImageData* fields);
std::string encodeVtp(vtkPolyData* curves);

}  // namespace loci
