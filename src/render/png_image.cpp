/// @file png_image.cpp
#include "render/png_image.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "io/input_error.hpp"
#include "io/png_chunks.hpp"
#include "render/encode.hpp"

namespace loci {

RgbImage toRgbImage(vtkImageData* image) {
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int components = scalars ? scalars->GetNumberOfComponents() : 0;
  RgbImage out{dims[0], dims[1], {}};
  out.rgb.resize(static_cast<std::size_t>(dims[0]) * dims[1] * 3);
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      const vtkIdType k = static_cast<vtkIdType>(y) * dims[0] + x;
      std::uint8_t* p =
          out.rgb.data() + 3 * (static_cast<std::size_t>(dims[1] - 1 - y) * dims[0] + x);
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<std::uint8_t>(
            scalars->GetComponent(k, components >= 3 ? c : 0));  // grey: replicate
    }
  return out;
}

RgbImage readPng(const std::filesystem::path& file) {
  pngChunks(file);  // whole and undamaged, or InputError
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  if (reader->GetErrorCode() != 0 || dims[0] <= 0 || dims[1] <= 0 ||
      image->GetPointData()->GetScalars() == nullptr)
    throw InputError(file.string() + ": cannot be decoded as a PNG image");
  return toRgbImage(image);
}

std::string encodePng(const RgbImage& image) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixels = static_cast<std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < image.height; ++y)  // VTK's rows run from the bottom
    std::memcpy(pixels + 3 * static_cast<std::size_t>(image.height - 1 - y) * image.width,
                image.pixel(0, y), 3 * static_cast<std::size_t>(image.width));
  return encodePng(static_cast<vtkImageData*>(data));
}

}  // namespace loci
