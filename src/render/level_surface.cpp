/// @file level_surface.cpp
#include "render/level_surface.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "fields/refine.hpp"
#include "kinematics/inverse_position.hpp"

namespace loci {
namespace {

using Triangle = std::array<vtkTypeInt64, 3>;

/// A triangle mesh in coordinates (degrees), and which of its points lie on the ball's sphere.
/// The triangles are marching cubes' own connectivity array (three ids a triangle), kept and
/// turned in place.
struct Mesh {
  std::vector<Vec3> points;
  vtkSmartPointer<vtkTypeInt64Array> triangles;
  std::vector<char> onSphere;

  std::size_t triangleCount() const {
    return static_cast<std::size_t>(triangles->GetNumberOfValues() / 3);
  }
  vtkTypeInt64* triangle(std::size_t k) {
    return triangles->GetPointer(3 * static_cast<vtkIdType>(k));
  }
};

/// Marching cubes on det D_ω's samples, read in place (no copy of the volume).
Mesh gridSurface(const SampledVolume& sampled, double level) {
  const Volume& v = sampled.volume;
  const std::vector<double>& values = sampled[Field::DetDOmega];
  if (values.size() != v.size()) throw std::invalid_argument("levelSurface: det D_ω not sampled");
  vtkNew<vtkImageData> image;
  image->SetDimensions(v.count(0), v.count(1), v.count(2));
  image->SetOrigin(v.ranges[0][0], v.ranges[1][0], v.ranges[2][0]);
  image->SetSpacing(v.spacing(0), v.spacing(1), v.spacing(2));
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("det_D_omega");
  scalars->SetArray(const_cast<double*>(values.data()), static_cast<vtkIdType>(values.size()),
                    1);  // 1: the array does not own (or free) the samples
  image->GetPointData()->SetScalars(scalars);

  vtkNew<vtkFlyingEdges3D> marching;
  marching->SetInputData(image);
  marching->SetValue(0, level);
  marching->ComputeNormalsOff();
  marching->ComputeGradientsOff();
  marching->ComputeScalarsOff();
  marching->InterpolateAttributesOff();
  marching->Update();
  vtkPolyData* out = marching->GetOutput();

  // Read out through the arrays' memory: per-point and per-cell calls cost as much as the
  // marching. Its points are single precision, its cells triangles only (three ids each).
  Mesh mesh;
  vtkFloatArray* points = vtkFloatArray::SafeDownCast(out->GetPoints()->GetData());
  vtkTypeInt64Array* ids = vtkTypeInt64Array::SafeDownCast(out->GetPolys()->GetConnectivityArray());
  if (points == nullptr || ids == nullptr)
    throw std::logic_error("vtkFlyingEdges3D: unexpected types of points or cells");
  mesh.points.resize(static_cast<std::size_t>(points->GetNumberOfTuples()));
  mesh.onSphere.assign(mesh.points.size(), 0);
  const float* xyz = points->GetPointer(0);
  for (std::size_t k = 0; k < mesh.points.size(); ++k)
    mesh.points[k] = Vec3(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]);
  mesh.triangles = ids;
  return mesh;
}

/// Cuts the mesh to the ball |q| ≤ radius: triangles outside it go, triangles across its sphere
/// are cut where their edges cross it (exactly on the sphere, one shared point per edge), and
/// points no triangle uses are dropped.
void cutToBall(Mesh& mesh, double radius) {
  const double r2 = radius * radius;
  std::vector<char> inside(mesh.points.size());
  for (std::size_t k = 0; k < mesh.points.size(); ++k)
    inside[k] = mesh.points[k].squaredNorm() <= r2;
  std::map<std::pair<vtkTypeInt64, vtkTypeInt64>, vtkTypeInt64> cuts;
  // The point where edge (in, out) crosses the sphere: |a + t (b − a)| = radius, t in (0, 1].
  const auto cut = [&](vtkTypeInt64 in, vtkTypeInt64 out) {
    const auto key = std::minmax(in, out);
    if (const auto it = cuts.find(key); it != cuts.end()) return it->second;
    const Vec3 a = mesh.points[in], d = mesh.points[out] - a;
    const double A = d.squaredNorm(), B = a.dot(d), C = a.squaredNorm() - r2;  // C ≤ 0
    const double t = (-B + std::sqrt(std::max(0.0, B * B - A * C))) / A;
    mesh.points.push_back(a + std::clamp(t, 0.0, 1.0) * d);
    mesh.onSphere.push_back(1);
    const vtkTypeInt64 id = static_cast<vtkTypeInt64>(mesh.points.size()) - 1;
    cuts.emplace(key, id);
    return id;
  };
  std::vector<Triangle> kept;
  kept.reserve(mesh.triangleCount());
  for (std::size_t k = 0; k < mesh.triangleCount(); ++k) {
    const vtkTypeInt64* ids = mesh.triangle(k);
    Triangle t{ids[0], ids[1], ids[2]};
    const int in = inside[t[0]] + inside[t[1]] + inside[t[2]];
    if (in == 0) continue;
    if (in == 3) {
      kept.push_back(t);
      continue;
    }
    // Turn the triangle (keeping its winding) so that t[0] is the lone point on its side.
    const bool lone = in == 1;  // lone inside, else lone outside
    while (static_cast<bool>(inside[t[0]]) != lone) std::rotate(t.begin(), t.begin() + 1, t.end());
    if (lone) {  // t[0] inside: one triangle
      kept.push_back({t[0], cut(t[0], t[1]), cut(t[0], t[2])});
    } else {  // t[0] outside: a quadrilateral, two triangles
      const vtkTypeInt64 p1 = cut(t[1], t[0]), p2 = cut(t[2], t[0]);
      kept.push_back({p1, t[1], t[2]});
      kept.push_back({p1, t[2], p2});
    }
  }

  // Drop the points no triangle uses.
  std::vector<vtkTypeInt64> renumbered(mesh.points.size(), -1);
  for (const Triangle& t : kept)
    for (vtkTypeInt64 id : t) renumbered[id] = 0;
  Mesh compact;
  for (std::size_t k = 0; k < mesh.points.size(); ++k)
    if (renumbered[k] == 0) {
      renumbered[k] = static_cast<vtkTypeInt64>(compact.points.size());
      compact.points.push_back(mesh.points[k]);
      compact.onSphere.push_back(mesh.onSphere[k]);
    }
  mesh.points = std::move(compact.points);
  mesh.onSphere = std::move(compact.onSphere);
  mesh.triangles = vtkSmartPointer<vtkTypeInt64Array>::New();
  mesh.triangles->SetNumberOfValues(3 * static_cast<vtkIdType>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k)
    for (int v = 0; v < 3; ++v) mesh.triangle(k)[v] = renumbered[kept[k][v]];
}

vtkSmartPointer<vtkDoubleArray> pointArray(const char* name, int components, vtkIdType count) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(count);
  return a;
}

}  // namespace

vtkSmartPointer<vtkPolyData> levelSurface(const SampledVolume& sampled, const Manipulator& m,
                                          const Parametrisation& c, double level,
                                          LevelSurfaceReport* report) {
  const Volume& v = sampled.volume;
  Mesh mesh = gridSurface(sampled, level);
  if (v.ballRadiusDeg > 0) cutToBall(mesh, v.ballRadiusDeg);

  // The tolerance, relative to the largest |det D_ω| in the domain.
  const std::vector<double>& values = sampled[Field::DetDOmega];
  double maxAbs = 0;
  if (v.ballRadiusDeg > 0) {
    const std::size_t n0 = v.count(0), n1 = v.count(1);
    for (int k = 0; k < v.count(2); ++k)
      for (int j = 0; j < v.count(1); ++j)
        for (int i = 0; i < v.count(0); ++i)
          if (v.contains(Vec3(v.coordinate(0, i), v.coordinate(1, j), v.coordinate(2, k))))
            maxAbs = std::max(maxAbs, std::abs(values[i + n0 * (j + n1 * k)]));
  } else {
    for (double x : values) maxAbs = std::max(maxAbs, std::abs(x));
  }
  const double tolerance = 1e-10 * maxAbs;
  const double maxStep = std::max({v.spacing(0), v.spacing(1), v.spacing(2)});

  // Each vertex onto the exact surface, in parallel; on the box's faces and the ball's sphere
  // it stays on them. Then its rotation's quaternion and lengths, written in place.
  const vtkIdType count = static_cast<vtkIdType>(mesh.points.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(count);
  auto value = pointArray("det_D_omega", 1, count), gradient = pointArray("gradient", 3, count),
       quaternion = pointArray("quaternion", 4, count), lengths = pointArray("lengths", 3, count);
  double* const xyz = vtkDoubleArray::SafeDownCast(points->GetData())->GetPointer(0);
  inParallel(static_cast<int>(count), [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      Vec3& q = mesh.points[k];
      SurfaceConstraint constraint;
      if (mesh.onSphere[k]) constraint.sphereRadiusDeg = v.ballRadiusDeg;
      for (int a = 0; a < 3; ++a) {
        const double near = 1e-6 * (v.ranges[a][1] - v.ranges[a][0]);
        for (double end : v.ranges[a])
          if (std::abs(q[a] - end) <= near) {
            q[a] = end;  // marching cubes' points are single precision: exactly on the face
            constraint.held[a] = true;
          }
      }
      RefinedVertex refined = refineOntoSurface(m, c, level, q, constraint, tolerance, maxStep);
      // A vertex near the boundary that Newton carried out of the domain: back onto the
      // boundary it crossed, and refined on it.
      bool outside = false;
      for (int a = 0; a < 3; ++a)
        if (q[a] < v.ranges[a][0] || q[a] > v.ranges[a][1]) {
          q[a] = std::clamp(q[a], v.ranges[a][0], v.ranges[a][1]);
          constraint.held[a] = outside = true;
        }
      if (!v.contains(q)) constraint.sphereRadiusDeg = v.ballRadiusDeg, outside = true;
      if (outside) refined = refineOntoSurface(m, c, level, q, constraint, tolerance, maxStep);

      const Mat3& rotation = refined.rotation;
      const Eigen::Quaterniond r = unitQuaternion(rotation);
      const Vec3 l = actuatorLengths(m, rotation);
      std::copy(q.data(), q.data() + 3, xyz + 3 * k);
      value->GetPointer(0)[k] = refined.residual + level;
      std::copy(refined.gradient.data(), refined.gradient.data() + 3, gradient->GetPointer(3 * k));
      double* w = quaternion->GetPointer(4 * k);
      w[0] = r.w(), w[1] = r.x(), w[2] = r.y(), w[3] = r.z();
      std::copy(l.data(), l.data() + 3, lengths->GetPointer(3 * k));
    }
  });
  LevelSurfaceReport reached{tolerance, 0, 0};
  for (vtkIdType k = 0; k < count; ++k) {
    const double residual = std::abs(value->GetValue(k) - level);
    reached.worstResidual = std::max(reached.worstResidual, residual);
    reached.unconverged += residual > tolerance;
  }
  if (report) *report = reached;

  // Each triangle's front towards det D_ω > level: its normal along the gradient.
  const std::size_t triangleCount = mesh.triangleCount();
  const double* const gradients = gradient->GetPointer(0);
  const auto gradientAt = [&](vtkTypeInt64 k) { return Vec3(gradients + 3 * k); };
  inParallel(static_cast<int>(triangleCount), [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      vtkTypeInt64* t = mesh.triangle(k);
      const Vec3 normal =
          (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
      const Vec3 g = gradientAt(t[0]) + gradientAt(t[1]) + gradientAt(t[2]);
      if (normal.dot(g) < 0) std::swap(t[1], t[2]);
    }
  });
  vtkNew<vtkCellArray> triangles;
  triangles->SetData(3, mesh.triangles);
  vtkNew<vtkIntArray> fieldIds;
  fieldIds->SetName("field");
  fieldIds->SetNumberOfValues(static_cast<vtkIdType>(triangleCount));
  fieldIds->FillValue(static_cast<int>(Field::DetDOmega));
  vtkNew<vtkDoubleArray> levels;
  levels->SetName("level");
  levels->SetNumberOfValues(static_cast<vtkIdType>(triangleCount));
  levels->FillValue(level);

  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(triangles);
  for (vtkDoubleArray* a : {value.Get(), gradient.Get(), quaternion.Get(), lengths.Get()})
    surface->GetPointData()->AddArray(a);
  surface->GetCellData()->AddArray(fieldIds);
  surface->GetCellData()->AddArray(levels);
  return surface;
}

}  // namespace loci
