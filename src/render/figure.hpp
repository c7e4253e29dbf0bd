/// @file figure.hpp
/// @brief One figure of a scene: its sampled domain, its curves, and its image; and the
/// pipeline that makes them (sample, contour and refine, then draw each panel by its kind).
#pragma once

#include <vtkSmartPointer.h>

#include <string>
#include <variant>
#include <vector>

#include "fields/sampling.hpp"
#include "figure/scene.hpp"
#include "render/contours.hpp"

class vtkImageData;
class vtkPolyData;

namespace loci {

class OffscreenWindow;

/// Everything one scene produces.
struct Figure {
  std::variant<SampledPlane, SampledVolume> sampled;  ///< the fields on the domain's grid
  vtkSmartPointer<vtkImageData> fields;               ///< the same as vtkImageData (named arrays)
  /// Every level set the panels draw, refined: curves over a plane, surfaces over a volume; in
  /// the coordinates, or at the actuator lengths where the panels draw them there.
  vtkSmartPointer<vtkPolyData> curves;
  vtkSmartPointer<vtkImageData> image;  ///< the rendered picture (RGB)
  std::vector<std::string> notes;  ///< what the panels say in words, for stderr: "panels[1]: …"

  Figure() = default;
  Figure(Figure&&) = default;  // moves keep the sampled values where `fields` reads them
  Figure& operator=(Figure&&) = default;
  Figure(const Figure&) = delete;  // a copy's `fields` would read the original's values
  Figure& operator=(const Figure&) = delete;

  const SampledPlane& plane() const { return std::get<SampledPlane>(sampled); }
  const SampledVolume& volume() const { return std::get<SampledVolume>(sampled); }
};

/// Samples, contours and refines; no rendering.
Figure computeFigure(const Scene& scene);

/// Draws the figure's panels into `window` and renders it into figure.image.
void renderFigure(const Scene& scene, Figure& figure, OffscreenWindow& window);

/// An estimate of the memory (bytes) that drawing the scene takes, from the sampled grid, what
/// each panel draws and the image size; it errs on the high side (BENCHMARKS.md has the
/// measurements it was calibrated on).
double estimateFigureBytes(const Scene& scene);

}  // namespace loci
