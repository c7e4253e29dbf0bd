/// @file figure.hpp
/// @brief One figure of a scene: its sampled domain, its curves, and its image; and the
/// pipeline that makes them (sample, contour and refine, then draw each panel by its kind).
#pragma once

#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "fields/sampling.hpp"
#include "fields/touch_curves.hpp"
#include "fields/touch_zeros.hpp"
#include "figure/scene.hpp"
#include "render/contours.hpp"
#include "render/vector_page.hpp"

class vtkImageData;
class vtkPolyData;

namespace loci {

class OffscreenWindow;

/// Where a field whose loci a plane's panels draw is zero without changing sign
/// (fields/touch_zeros.hpp): `field` as the panels ask for it, `factor` the one searched (det D's
/// factors each; the field itself otherwise).
struct TouchZeros {
  Field field;
  Field factor;
  std::vector<Vec2> points;               ///< (u, v), each alone
  std::vector<std::vector<Vec2>> curves;  ///< chains of them, where the zeros run along a line
  TouchCertificateReport certificate;     ///< that there are no others (certifyTouchZeros)
};

/// Where a field whose surface a volume's panels draw is zero without changing sign
/// (fields/touch_curves.hpp): det D_ω, or the reach of a working mode.
struct VolumeTouches {
  Field field;
  TouchCurves found;
  TouchCurveReport report;
  TouchCurveCertificate certificate;  ///< that there are no others (certifyTouchCurves)
};

/// Everything one scene produces.
struct Figure {
  std::variant<SampledPlane, SampledVolume> sampled;  ///< the fields on the domain's grid
  vtkSmartPointer<vtkImageData> fields;               ///< the same as vtkImageData (named arrays)
  /// Every level set the panels draw, refined: curves over a plane, surfaces over a volume; in
  /// the coordinates, or at the actuator lengths where the panels draw them there.
  vtkSmartPointer<vtkPolyData> curves;
  /// Over a plane, every search for zeros without a sign change, found or not; their points are
  /// also the first cells of `curves` (vertices, `representation` kTouchRepresentation).
  std::vector<TouchZeros> touches;
  /// Over a volume, the same for its surfaces' fields (only the searches that found something);
  /// their points and curves are the first cells of `curves` (vertices, then polylines: a
  /// vtkPolyData numbers its cells so, before the surfaces' triangles), `representation`
  /// kTouchRepresentation where there are any.
  std::vector<VolumeTouches> volumeTouches;
  vtkSmartPointer<vtkImageData> image;  ///< the rendered picture (RGB)
  std::vector<std::string> notes;  ///< what the panels say in words, for stderr: "panels[1]: …"
  std::optional<VectorPage> page;  ///< the same picture for PDF and SVG, when asked for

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

/// Draws the figure's panels into `window` and renders it into figure.image; with `vectors`,
/// also captures it as figure.page (its 3D scenes drawn again at 300 dpi where the PNG has less,
/// as far as kLargestDrawing allows: a figure note says when it does not).
void renderFigure(const Scene& scene, Figure& figure, OffscreenWindow& window,
                  bool vectors = false);

/// An estimate of the memory (bytes) that drawing the scene takes, from the sampled grid, what
/// each panel draws and the image size; it errs on the high side (BENCHMARKS.md has the
/// measurements it was calibrated on). With `vectors` (PDF or SVG asked for), also its 3D
/// scenes drawn again at rasterScaleFor() times the pixels for their pictures.
double estimateFigureBytes(const Scene& scene, bool vectors = false);

}  // namespace loci
