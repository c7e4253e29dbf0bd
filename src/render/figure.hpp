/// @file figure.hpp
/// @brief One figure of a scene: its sampled fields, its curves, and its image.
#pragma once

#include <vtkSmartPointer.h>

#include "fields/sampling.hpp"
#include "fields/scene.hpp"
#include "render/contours.hpp"

class vtkImageData;
class vtkPolyData;

namespace loci {

class OffscreenWindow;

/// Everything one scene produces.
struct Figure {
  SampledPlane sampled;                  ///< the fields on the plane's grid
  vtkSmartPointer<vtkImageData> fields;  ///< the same as vtkImageData (named arrays)
  vtkSmartPointer<vtkPolyData> curves;   ///< every curve drawn in the figure, refined
  vtkSmartPointer<vtkImageData> image;   ///< the rendered picture (RGB)
};

/// Samples, contours and refines; no rendering.
Figure computeFigure(const Scene& scene);

/// Draws the figure's panels into `window` and renders it into figure.image.
void renderFigure(const Scene& scene, Figure& figure, OffscreenWindow& window);

/// An estimate of the memory (bytes) that drawing the scene takes, from the sampled grid, the
/// surfaces drawn and the image size; it errs on the high side (the paper's figures peak at
/// 259–290 MiB and are estimated at 397–424 MiB; fig05 at 0.5° peaks at 587–616 MiB, estimated
/// at 704 MiB).
double estimateFigureBytes(const Scene& scene);

/// The title shown when the scene gives none: the field(s), the plane and the convention.
std::string defaultTitle(const Scene& scene);

}  // namespace loci
