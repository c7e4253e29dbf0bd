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

/// The curves of a plane (levelCurves' output) as CSV, one row a vertex in each polyline's
/// order: `curve,field,level,u,v,L1,L2,L3,representation` — the polyline's index, the field's
/// name, the level (mm⁶, mm), the vertex (degrees) and its lengths (mm), and 1 on the lines where
/// only the parametrisation is singular. Numbers read back to the same doubles.
std::string encodeCurvesCsv(vtkPolyData* curves);

}  // namespace loci
