/// @file encode.cpp
#include "render/encode.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

namespace loci {

std::string encodePng(vtkImageData* image, const Provenance& provenance) {
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  for (const ProvenanceEntry& e : provenance) writer->AddText(e.key.c_str(), e.value.c_str());
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  return std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                     static_cast<std::size_t>(bytes->GetNumberOfValues()));
}

template <typename Writer, typename Data>
std::string encodeXml(Data* data) {
  vtkNew<Writer> writer;
  writer->SetInputData(data);
  writer->WriteToOutputStringOn();
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  writer->Write();
  return writer->GetOutputString();
}

std::string encodeVti(vtkImageData* fields) {
  return encodeXml<vtkXMLImageDataWriter>(fields);
}
std::string encodeVtp(vtkPolyData* curves) {
  return encodeXml<vtkXMLPolyDataWriter>(curves);
}

}  // namespace loci
