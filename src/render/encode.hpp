/// @file encode.hpp
/// @brief Figures and their data as bytes: PNG, VTK XML image data (.vti) and poly data (.vtp).
#pragma once

#include <string>

class vtkImageData;
class vtkPolyData;

namespace loci {

std::string encodePng(vtkImageData* image);
std::string encodeVti(vtkImageData* fields);
std::string encodeVtp(vtkPolyData* curves);

}  // namespace loci
