/// @file encode.cpp
#include "render/encode.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fields/field.hpp"
#include "kinematics/types.hpp"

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

std::string encodeCurvesCsv(vtkPolyData* curves) {
  // The actuators' point arrays, by the family's names: L1 … Ln (mm) or a1 … an (degrees).
  std::vector<vtkDataArray*> actuators;
  std::string columns;
  for (const char* prefix : {"L", "a"}) {
    for (int i = 1; i <= kMaxDof; ++i) {
      const std::string name = prefix + std::to_string(i);
      vtkDataArray* a = curves->GetPointData()->GetArray(name.c_str());
      if (a == nullptr) break;
      actuators.push_back(a);
      columns += name + ",";
    }
    if (!actuators.empty()) break;
  }
  if (actuators.empty()) columns = "L1,L2,L3,";  // no curves: the paper's columns
  std::string csv = "curve,field,level,u,v," + columns + "representation\n";
  vtkDataArray* fields = curves->GetCellData()->GetArray("field");
  vtkDataArray* levels = curves->GetCellData()->GetArray("level");
  vtkDataArray* kinds = curves->GetCellData()->GetArray("representation");
  vtkCellArray* lines = curves->GetLines();
  if (lines == nullptr || fields == nullptr || levels == nullptr || kinds == nullptr ||
      actuators.empty())
    return csv;  // no curves
  vtkNew<vtkIdList> ids;
  // + 0.0: −0 written as 0; a value that is not a number (a free leg's angle) left empty.
  const auto number = [](double v) {
    char text[32] = "";
    if (std::isfinite(v)) std::snprintf(text, sizeof text, "%.17g", v + 0.0);
    return std::string(text);
  };
  // The cells as the .vtp orders them: its vertices (zeros without a sign change, a row each),
  // then its lines.
  vtkIdType cell = 0;
  vtkCellArray* verts = curves->GetVerts();
  const auto cellsOf = [&](vtkCellArray* cells) {
    for (cells->InitTraversal(); cells->GetNextCell(ids); ++cell) {
      const std::string field(fieldName(static_cast<Field>(fields->GetTuple1(cell))));
      const double level = levels->GetTuple1(cell);
      const int kind = static_cast<int>(kinds->GetTuple1(cell));
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
        const vtkIdType p = ids->GetId(k);
        double x[3];
        curves->GetPoint(p, x);
        char start[160];
        std::snprintf(start, sizeof start, "%lld,%s,%.17g,%.17g,%.17g,",
                      static_cast<long long>(cell), field.c_str(), level + 0.0, x[0] + 0.0,
                      x[1] + 0.0);
        csv += start;
        for (vtkDataArray* a : actuators) csv += number(a->GetTuple1(p)) + ",";
        csv += std::to_string(kind) + "\n";
      }
    }
  };
  if (verts != nullptr) cellsOf(verts);
  cellsOf(lines);
  return csv;
}

}  // namespace loci
