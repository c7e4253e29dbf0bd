/// @file test_surface_mesh.cpp
/// @brief The mesh a surface panel draws: its vertices and normals exact by the per-pose
/// functions and central differences, its size from the plot's pixels, and its cells within
/// half a pixel of the field, checked at points of every cell by the per-pose functions.
#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "fields/field.hpp"
#include "fields/sampling.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/singularity.hpp"
#include "render/surface_mesh.hpp"

namespace loci {
namespace {

const Parametrisation& xyz() {
  return defaultParametrisation();
}

/// fig02's plane: θ1 = 60°, θ2 and θ3 over [0°, 360°].
Plane paperPlane() {
  Plane p;
  p.fix(0, 60);
  return p;
}

/// A world for a field whose largest magnitude is `maxAbs`, drawn 0.32 of the plot high.
SurfaceWorld worldFor(const Plane& p, double maxAbs) {
  SurfaceWorld world = surfaceWorldOf(p);
  world.scale = 0.32 * kPlotSide / maxAbs;
  world.unit = 1e16;
  return world;
}

TEST(SurfaceMesh, VerticesAndNormalsAreTheFieldsExactValuesAndGradient) {
  const Manipulator m = paperManipulator();
  const std::unique_ptr<Mechanism> design = makeSpherical3Ups(m);
  Plane p = paperPlane();
  p.vRange = {0, 180};  // v stretched twice as much as u in the plot's square
  const SurfaceWorld world = worldFor(p, 1.5e16);
  for (Field f : {Field::DetD, Field::L2}) {
    const Plane display = displayPlane(p, 37, 25);
    const vtkSmartPointer<vtkPolyData> mesh = surfaceData(*design, xyz(), f, display, world);
    ASSERT_EQ(mesh->GetNumberOfPoints(), 37 * 25);
    ASSERT_EQ(mesh->GetNumberOfCells(), 2 * 36 * 24);  // two triangles a cell
    vtkDataArray* normals = mesh->GetPointData()->GetNormals();
    vtkDataArray* scalars = mesh->GetPointData()->GetScalars();
    for (int j = 0; j < 25; j += 4)
      for (int i = 0; i < 37; i += 3) {
        const vtkIdType k = j * 37 + i;
        const double u = 10.0 * i, v = 7.5 * j;  // the grid's own spacing
        const double value = evaluateField(f, m, xyz(), p.angles(u, v));
        double at[3], n[3];
        mesh->GetPoint(k, at);
        // Points are single precision: 1e-4 world units, a ten-thousandth of a pixel here.
        EXPECT_NEAR(at[0], u, 1e-4);
        EXPECT_NEAR(at[1], 2 * v, 1e-4);
        EXPECT_NEAR(at[2], value * world.scale, 1e-4);
        EXPECT_NEAR(scalars->GetTuple1(k), value / world.unit, 1e-12 * std::abs(value));
        // The normal of z(x, y) by central differences of the per-pose field.
        const double h = 1e-4;  // degrees
        const double dzdu = (evaluateField(f, m, xyz(), p.angles(u + h, v)) -
                             evaluateField(f, m, xyz(), p.angles(u - h, v))) /
                            (2 * h) * world.scale / world.su;
        const double dzdv = (evaluateField(f, m, xyz(), p.angles(u, v + h)) -
                             evaluateField(f, m, xyz(), p.angles(u, v - h))) /
                            (2 * h) * world.scale / world.sv;
        const Vec3 expected = Vec3(-dzdu, -dzdv, 1).normalized();
        normals->GetTuple(k, n);
        EXPECT_NEAR(Vec3(n[0], n[1], n[2]).dot(expected), 1.0, 1e-7)
            << fieldName(f) << " at " << u << ", " << v;
      }
  }
}

TEST(SurfaceMesh, AFieldZeroEverywhereIsDrawnFlat) {
  const Plane p = paperPlane();
  const vtkSmartPointer<vtkPolyData> mesh =
      surfaceData(*makeSpherical3Ups(paperManipulator()), xyz(), Field::DetD, displayPlane(p, 5, 5),
                  worldFor(p, 1), {}, true);
  for (vtkIdType k = 0; k < mesh->GetNumberOfPoints(); ++k) {
    double at[3];
    mesh->GetPoint(k, at);
    EXPECT_EQ(at[2], 0.0);
  }
}

/// The largest distance (world units, in z) between the drawn mesh — each cell the two
/// triangles of the diagonal the grid chose for field number `k`, from (i, j) to (i + 1, j + 1)
/// or from (i + 1, j) to (i, j + 1) — and the field, at 5 × 5 points of every cell, by the
/// per-pose functions.
double largestStray(const Manipulator& m, Field f, std::size_t k, const Plane& p,
                    const DisplayGrid& grid, const SurfaceWorld& world) {
  const Plane& g = grid.plane;
  const int nu = g.uCount(), nv = g.vCount();
  std::vector<double> corner(g.size());
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
      corner[static_cast<std::size_t>(j) * nu + i] =
          evaluateField(f, m, xyz(), p.angles(g.u(i), g.v(j)));
  double worst = 0;
  for (int j = 0; j + 1 < nv; ++j)
    for (int i = 0; i + 1 < nu; ++i) {
      const std::size_t a = static_cast<std::size_t>(j) * nu + i;
      const double f00 = corner[a], f10 = corner[a + 1], f01 = corner[a + nu],
                   f11 = corner[a + nu + 1];
      const bool other = grid.diagonals[k][static_cast<std::size_t>(j) * (nu - 1) + i] != 0;
      for (int s = 1; s < 6; ++s)
        for (int t = 1; t < 6; ++t) {
          const double x = s / 6.0, y = t / 6.0;
          const double exact = evaluateField(
              f, m, xyz(), p.angles(g.u(i) + x * g.uSpacing(), g.v(j) + y * g.vSpacing()));
          // Along 00–11: the triangle (00, 10, 11) below the diagonal (x ≥ y), or (00, 11, 01);
          // along 10–01: (00, 10, 01) below it (x + y ≤ 1), or (10, 11, 01).
          const double drawn =
              !other ? (x >= y ? f00 + x * (f10 - f00) + y * (f11 - f10)
                               : f00 + y * (f01 - f00) + x * (f11 - f01))
                     : (x + y <= 1 ? f00 + x * (f10 - f00) + y * (f01 - f00)
                                   : f11 + (1 - x) * (f01 - f11) + (1 - y) * (f10 - f11));
          worst = std::max(worst, std::abs(exact - drawn));
        }
    }
  return worst * world.scale;
}

TEST(SurfaceMesh, OneVertexEveryThreePixelsOfAPlotWhereTheFieldIsSmooth) {
  const Manipulator m = paperManipulator();
  const std::unique_ptr<Mechanism> design = makeSpherical3Ups(m);
  const Plane p = paperPlane();
  const SurfaceWorld world = worldFor(p, 1.5e16);
  const std::array fields{Field::DetD};
  const double worldPerPixel = 0.97;  // fig02's plot: its box about 371 pixels a side
  const DisplayGrid grid = displayGrid(*design, xyz(), fields, p, world, worldPerPixel, 0);
  EXPECT_EQ(grid.plane.uCount(), 125);  // ⌈371 / 3⌉ + 1
  EXPECT_EQ(grid.plane.vCount(), 125);
  EXPECT_LE(grid.sag, 0.5 * worldPerPixel);
  // Checked independently: the triangles drawn stay within 0.6 pixels of the surface at 25
  // points of every cell (the grid's own check looks at its edges' midpoints and centres).
  EXPECT_LE(largestStray(m, Field::DetD, 0, p, grid, world), 0.6 * worldPerPixel);
}

// Four turns of θ3 in the plot's square: the default grid's cells along v would stray by
// pixels, so v is refined and u, along which the field is smooth, is not.
TEST(SurfaceMesh, AnAxisOfManyTurnsIsRefinedUntilItsCellsStrayLessThanHalfAPixel) {
  const Manipulator m = paperManipulator();
  const std::unique_ptr<Mechanism> design = makeSpherical3Ups(m);
  Plane p = paperPlane();
  p.fix(p.fixedAxis(), 45);
  p.uRange = {0, 100};
  p.vRange = {0, 1440};
  p.step = 2;
  SurfaceWorld world = surfaceWorldOf(p);
  world.offset = 0;
  world.scale = 0.6 * kPlotSide / 800;  // lengths of 0–800 mm
  const std::array fields{Field::L1, Field::L2};
  const double worldPerPixel = 2.0;
  const int start = static_cast<int>(std::ceil(kPlotSide / worldPerPixel / 3)) + 1;  // 61
  const DisplayGrid coarse = displayGrid(*design, xyz(), fields, p, world, worldPerPixel, start);
  EXPECT_EQ(coarse.plane.uCount(), start);
  EXPECT_EQ(coarse.plane.vCount(), start);
  EXPECT_GT(coarse.sag, worldPerPixel);  // the grid the scene's `mesh` would fix: pixels off
  const DisplayGrid grid = displayGrid(*design, xyz(), fields, p, world, worldPerPixel, 0);
  EXPECT_EQ(grid.plane.uCount(), start);
  EXPECT_GT(grid.plane.vCount(), start);
  EXPECT_LE(grid.sag, 0.5 * worldPerPixel);
  EXPECT_LE(grid.plane.size(), 4u * start * start);  // the refinement's budget
  for (std::size_t k = 0; k < fields.size(); ++k)
    EXPECT_LE(largestStray(m, fields[k], k, p, grid, world), 0.6 * worldPerPixel)
        << fieldName(fields[k]);
}

// A plane sampled at 30° misses the peaks between its samples; the range a surface is drawn in
// holds them (against the per-pose field on a 1° grid), so that the drawn surface stays in its box.
TEST(SurfaceMesh, TheDrawnRangeHoldsThePeaksBetweenCoarseSamples) {
  const Manipulator m = paperManipulator();
  const std::unique_ptr<Mechanism> design = makeSpherical3Ups(m);
  Plane p = paperPlane();
  p.step = 30;
  const SampledPlane sampled = samplePlane(m, xyz(), p);
  const std::array fields{Field::DetD};
  double sampledMax = 0, denseMax = 0;
  for (double x : sampled[Field::DetD]) sampledMax = std::max(sampledMax, std::abs(x));
  for (int i = 0; i <= 360; ++i)
    for (int j = 0; j <= 360; ++j)
      denseMax = std::max(denseMax, std::abs(evaluateField(Field::DetD, m, xyz(), p.angles(i, j))));
  ASSERT_LT(sampledMax, 0.97 * denseMax);  // the coarse samples miss more than 3 %
  const std::array<double, 2> range = drawnRange(sampled, *design, xyz(), fields, 181);
  const double drawnMax = std::max(-range[0], range[1]);
  EXPECT_GE(drawnMax, sampledMax);
  EXPECT_NEAR(drawnMax, denseMax, 0.005 * denseMax);
}

// Each cell is two triangles along the diagonal the grid names: 0, from (i, j) to (i + 1, j + 1);
// 1, from (i + 1, j) to (i, j + 1). A 3 × 3 grid with its second cell flipped.
TEST(SurfaceMesh, EachCellIsSplitAlongTheDiagonalTheGridNames) {
  const Plane p = paperPlane();
  const std::vector<unsigned char> diagonals{0, 1, 0, 0};
  const vtkSmartPointer<vtkPolyData> mesh =
      surfaceData(*makeSpherical3Ups(paperManipulator()), xyz(), Field::L1, displayPlane(p, 3, 3),
                  worldFor(p, 1), diagonals);
  ASSERT_EQ(mesh->GetNumberOfCells(), 8);
  const auto ids = [&](vtkIdType cell) {
    vtkIdType n = 0;
    const vtkIdType* points = nullptr;
    mesh->GetCellPoints(cell, n, points);
    return std::vector<vtkIdType>(points, points + n);
  };
  // Cell (0, 0): corners 0, 1, 4, 3 — split along 0–4.
  EXPECT_EQ(ids(0), (std::vector<vtkIdType>{0, 1, 4}));
  EXPECT_EQ(ids(1), (std::vector<vtkIdType>{0, 4, 3}));
  // Cell (1, 0): corners 1, 2, 5, 4 — split along 2–4.
  EXPECT_EQ(ids(2), (std::vector<vtkIdType>{1, 2, 4}));
  EXPECT_EQ(ids(3), (std::vector<vtkIdType>{2, 5, 4}));
  EXPECT_THROW(surfaceData(*makeSpherical3Ups(paperManipulator()), xyz(), Field::L1,
                           displayPlane(p, 3, 3), worldFor(p, 1), std::vector<unsigned char>{0, 1}),
               std::logic_error);
}

}  // namespace
}  // namespace loci
