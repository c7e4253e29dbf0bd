/// @file colour_bar.cpp
#include "render/colour_bar.hpp"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <utility>

#include "render/drawing.hpp"

namespace loci {
namespace {

constexpr int kBarSteps = 256;  // colours interpolated between steps: no bands at any size

/// A 2D actor of `data`, whose points are pixels of the renderer's viewport.
vtkSmartPointer<vtkActor2D> pixelActor(vtkPolyData* data) {
  vtkNew<vtkCoordinate> pixels;
  pixels->SetCoordinateSystemToViewport();
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(data);
  mapper->SetTransformCoordinate(pixels);
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  return actor;
}

/// The corners of `rect` (x0, y0, x1, y1), counter-clockwise from the bottom left.
vtkSmartPointer<vtkPoints> corners(const std::array<double, 4>& rect) {
  const auto [x0, y0, x1, y1] = rect;
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (const auto& [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}})
    points->InsertNextPoint(x, y, 0);
  return points;
}

}  // namespace

void addColourBar(vtkRenderer* renderer, vtkColorTransferFunction* colours, double lo, double hi,
                  std::array<double, 4> rect, const FigureStyle& style, bool horizontal) {
  const auto [x0, y0, x1, y1] = rect;
  vtkNew<vtkPoints> points;
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  vtkNew<vtkCellArray> quads;
  for (int k = 0; k <= kBarSteps; ++k) {
    const double t = static_cast<double>(k) / kBarSteps;
    double c[3];
    colours->GetColor(lo + t * (hi - lo), c);
    const unsigned char bytes[3] = {static_cast<unsigned char>(std::lround(255 * c[0])),
                                    static_cast<unsigned char>(std::lround(255 * c[1])),
                                    static_cast<unsigned char>(std::lround(255 * c[2]))};
    if (horizontal) {  // a step across the strip at x, from its bottom to its top
      const double x = x0 + t * (x1 - x0);
      points->InsertNextPoint(x, y1, 0);
      points->InsertNextPoint(x, y0, 0);
    } else {
      const double y = y0 + t * (y1 - y0);
      points->InsertNextPoint(x0, y, 0);
      points->InsertNextPoint(x1, y, 0);
    }
    rgb->InsertNextTypedTuple(bytes);
    rgb->InsertNextTypedTuple(bytes);
    if (k > 0) {
      const vtkIdType quad[4] = {2 * k - 2, 2 * k - 1, 2 * k + 1, 2 * k};
      quads->InsertNextCell(4, quad);
    }
  }
  vtkNew<vtkPolyData> strip;
  strip->SetPoints(points);
  strip->SetPolys(quads);
  strip->GetPointData()->SetScalars(rgb);
  renderer->AddActor2D(pixelActor(strip));

  vtkNew<vtkCellArray> outline;
  const vtkIdType ids[5] = {0, 1, 2, 3, 0};
  outline->InsertNextCell(5, ids);
  vtkNew<vtkPolyData> frame;
  frame->SetPoints(corners(rect));
  frame->SetLines(outline);
  auto frameActor = pixelActor(frame);
  frameActor->GetProperty()->SetColor(kBlack[0], kBlack[1], kBlack[2]);
  frameActor->GetProperty()->SetLineWidth(static_cast<float>(style.frame()));
  renderer->AddActor2D(frameActor);
}

void addSwatch(vtkRenderer* renderer, const double colour[3], std::array<double, 4> rect) {
  vtkNew<vtkCellArray> polys;
  const vtkIdType quad[4] = {0, 1, 2, 3};
  polys->InsertNextCell(4, quad);
  vtkNew<vtkPolyData> square;
  square->SetPoints(corners(rect));
  square->SetPolys(polys);
  auto actor = pixelActor(square);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  renderer->AddActor2D(actor);
}

}  // namespace loci
