/// @file surface_mesh.cpp
#include "render/surface_mesh.hpp"

#include <vtkCellArray.h>
#include <vtkClipPolyData.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fields/parallel.hpp"

namespace loci {

SurfaceWorld surfaceWorldOf(const Plane& p) {
  SurfaceWorld world;
  world.u0 = p.uRange[0];
  world.v0 = p.vRange[0];
  world.su = kPlotSide / (p.uRange[1] - p.uRange[0]);
  world.sv = kPlotSide / (p.vRange[1] - p.vRange[0]);
  return world;
}

int startingVertices(double worldPerPixel) {
  return std::clamp(static_cast<int>(std::ceil(kPlotSide / worldPerPixel / kPixelsPerVertex)) + 1,
                    kMinDisplayVertices, kMaxDisplayVertices);
}

std::array<double, 2> drawnRange(const SampledPlane& sampled, const Mechanism& m,
                                 const Parametrisation& c, std::span<const Field> fields,
                                 int vertices) {
  const SampledPlane drawn =
      samplePlane(m, c, displayPlane(sampled.plane, vertices, vertices), fields);
  std::array<double, 2> range{std::numeric_limits<double>::infinity(),
                              -std::numeric_limits<double>::infinity()};
  for (const SampledPlane* plane : {&sampled, &drawn}) {
    const Plane& q = plane->plane;
    const std::size_t nu = static_cast<std::size_t>(q.uCount());
    for (Field f : fields) {
      const std::vector<double>& values = (*plane)[f];
      for (std::size_t k = 0; k < values.size(); ++k) {
        // Only what is drawn: within the rotation vector's ball, for a plane of its coordinates.
        if (!q.contains(q.u(static_cast<int>(k % nu)), q.v(static_cast<int>(k / nu)))) continue;
        range[0] = std::min(range[0], values[k]);
        range[1] = std::max(range[1], values[k]);
      }
    }
  }
  return range;
}

Plane displayPlane(const Plane& p, int nu, int nv) {
  Plane display = p;
  display.step = (p.uRange[1] - p.uRange[0]) / (nu - 1);
  display.vStep = (p.vRange[1] - p.vRange[0]) / (nv - 1);
  return display;
}

namespace {

/// How far the cells of an nu × nv grid, as drawn, stray from the fields (field units): along u
/// (the midpoints of the cells' u edges), along v, and at the cells' centres, which a cell drawn
/// as two triangles puts on the diagonal it is split along; read off `fine`, the fields on the
/// grid of twice the resolution. Each cell of each field is split along the diagonal whose
/// midpoint is nearer the field at the centre (`diagonals`, as DisplayGrid has them).
struct Sag {
  double u = 0, v = 0, centre = 0;
  std::vector<std::vector<unsigned char>> diagonals;
};

Sag sagOf(const SampledPlane& fine, std::span<const Field> fields, int nu, int nv) {
  const int n = 2 * nu - 1;
  Sag sag;
  for (Field f : fields) {
    const std::vector<double>& x = fine[f];
    const auto at = [&](int i, int j) { return x[static_cast<std::size_t>(j) * n + i]; };
    std::vector<unsigned char>& diagonal = sag.diagonals.emplace_back(
        static_cast<std::size_t>(nu - 1) * (nv - 1), static_cast<unsigned char>(0));
    for (int j = 0; j < 2 * nv - 1; ++j)
      for (int i = 0; i < n; ++i) {
        const bool oddI = i % 2 == 1, oddJ = j % 2 == 1;
        if (oddI && !oddJ) {
          sag.u = std::max(sag.u, std::abs(at(i, j) - 0.5 * (at(i - 1, j) + at(i + 1, j))));
        } else if (!oddI && oddJ) {
          sag.v = std::max(sag.v, std::abs(at(i, j) - 0.5 * (at(i, j - 1) + at(i, j + 1))));
        } else if (oddI && oddJ) {
          const double along00 = std::abs(at(i, j) - 0.5 * (at(i - 1, j - 1) + at(i + 1, j + 1)));
          const double along10 = std::abs(at(i, j) - 0.5 * (at(i + 1, j - 1) + at(i - 1, j + 1)));
          diagonal[static_cast<std::size_t>(j / 2) * (nu - 1) + i / 2] = along10 < along00;
          sag.centre = std::max(sag.centre, std::min(along00, along10));
        }
      }
  }
  return sag;
}

}  // namespace

DisplayGrid displayGrid(const Mechanism& m, const Parametrisation& c, std::span<const Field> fields,
                        const Plane& p, const SurfaceWorld& world, double worldPerPixel,
                        int fixedVertices) {
  const bool fixed = fixedVertices > 0;
  int nu = fixed ? fixedVertices : startingVertices(worldPerPixel);
  int nv = nu;
  const long budget = static_cast<long>(kRefinementBudget) * nu * nv;
  const auto fits = [&](int a, int b) {
    return a <= kMaxDisplayVertices && b <= kMaxDisplayVertices &&
           static_cast<long>(a) * b <= budget;
  };
  const double tolerance =
      kLargestSagPixels * worldPerPixel / std::abs(world.scale);  // field units
  for (;;) {
    const Sag sag =
        sagOf(samplePlane(m, c, displayPlane(p, 2 * nu - 1, 2 * nv - 1), fields), fields, nu, nv);
    const double worst = std::max({sag.u, sag.v, sag.centre});
    // An axis whose edges stray is refined; cells that stray only across their diagonals, along
    // both.
    const bool centreOnly = sag.centre > tolerance && sag.u <= tolerance && sag.v <= tolerance;
    bool refineU = !fixed && (centreOnly || sag.u > tolerance);
    bool refineV = !fixed && (centreOnly || sag.v > tolerance);
    // Each axis alone within the budget, then, if both are but not together, the one that
    // strays more.
    refineU = refineU && fits(2 * nu - 1, nv);
    refineV = refineV && fits(nu, 2 * nv - 1);
    if (refineU && refineV && !fits(2 * nu - 1, 2 * nv - 1))
      (sag.u >= sag.v ? refineV : refineU) = false;
    if (!refineU && !refineV)
      return {displayPlane(p, nu, nv), worst * std::abs(world.scale), std::move(sag.diagonals)};
    if (refineU) nu = 2 * nu - 1;
    if (refineV) nv = 2 * nv - 1;
  }
}

vtkSmartPointer<vtkPolyData> surfaceData(const Mechanism& m, const Parametrisation& c, Field f,
                                         const Plane& display, const SurfaceWorld& world,
                                         std::span<const unsigned char> diagonals, bool flat) {
  const int nu = display.uCount(), nv = display.vCount();
  const std::size_t count = display.size();
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(static_cast<vtkIdType>(count));
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(count));
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("value");
  scalars->SetNumberOfValues(static_cast<vtkIdType>(count));
  inParallel(nv, [&](int jBegin, int jEnd) {
    for (int j = jBegin; j < jEnd; ++j)
      for (int i = 0; i < nu; ++i) {
        const vtkIdType k = static_cast<vtkIdType>(j) * nu + i;
        const double u = display.u(i), v = display.v(j);
        const PlaneValueAndGradient at = flat ? PlaneValueAndGradient{0.0, Eigen::Vector2d::Zero()}
                                              : planeValueAndGradient(f, m, c, display, u, v);
        points->SetPoint(k, world.at(u, v, at.value).data());
        scalars->SetValue(k, at.value / world.unit);
        // z = (f − offset) · scale over x = (u − u0) · su, y = (v − v0) · sv.
        const Vec3 n = Vec3(-world.scale * at.gradient[0] / world.su,
                            -world.scale * at.gradient[1] / world.sv, 1.0)
                           .normalized();
        normals->SetTuple3(k, n[0], n[1], n[2]);
      }
  });
  // Two triangles a cell, split along the diagonal from (i, j) to (i + 1, j + 1), or, where
  // `diagonals` says 1, from (i + 1, j) to (i, j + 1).
  if (!diagonals.empty() && diagonals.size() != static_cast<std::size_t>(nu - 1) * (nv - 1))
    throw std::logic_error("surfaceData: a diagonal for each cell of the grid, or none");
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(2 * (nu - 1) * (nv - 1), 6 * (nu - 1) * (nv - 1));
  for (int j = 0; j + 1 < nv; ++j)
    for (int i = 0; i + 1 < nu; ++i) {
      const vtkIdType a = static_cast<vtkIdType>(j) * nu + i, b = a + 1, c = a + 1 + nu, d = a + nu;
      const std::size_t cell = static_cast<std::size_t>(j) * (nu - 1) + i;
      const bool other = !diagonals.empty() && diagonals[cell] != 0;  // (sized as the cells)
      const vtkIdType first[3] = {a, b, other ? d : c}, second[3] = {other ? b : a, c, d};
      triangles->InsertNextCell(3, first);
      triangles->InsertNextCell(3, second);
    }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(triangles);
  surface->GetPointData()->SetScalars(scalars);
  surface->GetPointData()->SetNormals(normals);
  if (display.discRadiusDeg <= 0) return surface;
  // A plane of rotation vectors: the surface cut to the disc in which the plane meets the ball
  // |r| ≤ 180° (outside it the coordinates name orientations again), along ρ² − u² − v² = 0
  // interpolated on the mesh's edges, its values and normals with it.
  vtkNew<vtkDoubleArray> inside;
  inside->SetName("inside");
  inside->SetNumberOfValues(static_cast<vtkIdType>(count));
  const double r2 = display.discRadiusDeg * display.discRadiusDeg;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
      inside->SetValue(static_cast<vtkIdType>(j) * nu + i,
                       r2 - display.u(i) * display.u(i) - display.v(j) * display.v(j));
  surface->GetPointData()->AddArray(inside);
  vtkNew<vtkClipPolyData> clip;
  clip->SetInputData(surface);
  clip->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "inside");
  clip->SetValue(0);
  clip->Update();
  auto cut = vtkSmartPointer<vtkPolyData>::New();
  cut->ShallowCopy(clip->GetOutput());
  cut->GetPointData()->SetActiveScalars("value");
  cut->GetPointData()->RemoveArray("inside");
  return cut;
}

}  // namespace loci
