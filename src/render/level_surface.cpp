/// @file level_surface.cpp
#include "render/level_surface.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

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

using Triangle = std::array<vtkIdType, 3>;

/// A triangle mesh in coordinates (degrees), and which of its points lie on the ball's sphere.
struct Mesh {
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
  std::vector<char> onSphere;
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

  Mesh mesh;
  mesh.points.resize(static_cast<std::size_t>(out->GetNumberOfPoints()));
  for (vtkIdType k = 0; k < out->GetNumberOfPoints(); ++k) out->GetPoint(k, mesh.points[k].data());
  mesh.onSphere.assign(mesh.points.size(), 0);
  vtkCellArray* polys = out->GetPolys();
  mesh.triangles.reserve(static_cast<std::size_t>(polys->GetNumberOfCells()));
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    if (n == 3) mesh.triangles.push_back({ids[0], ids[1], ids[2]});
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
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> cuts;
  // The point where edge (in, out) crosses the sphere: |a + t (b − a)| = radius, t in (0, 1].
  const auto cut = [&](vtkIdType in, vtkIdType out) {
    const auto key = std::minmax(in, out);
    if (const auto it = cuts.find(key); it != cuts.end()) return it->second;
    const Vec3 a = mesh.points[in], d = mesh.points[out] - a;
    const double A = d.squaredNorm(), B = a.dot(d), C = a.squaredNorm() - r2;  // C ≤ 0
    const double t = (-B + std::sqrt(std::max(0.0, B * B - A * C))) / A;
    mesh.points.push_back(a + std::clamp(t, 0.0, 1.0) * d);
    mesh.onSphere.push_back(1);
    const vtkIdType id = static_cast<vtkIdType>(mesh.points.size()) - 1;
    cuts.emplace(key, id);
    return id;
  };
  std::vector<Triangle> kept;
  kept.reserve(mesh.triangles.size());
  for (Triangle t : mesh.triangles) {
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
      const vtkIdType p1 = cut(t[1], t[0]), p2 = cut(t[2], t[0]);
      kept.push_back({p1, t[1], t[2]});
      kept.push_back({p1, t[2], p2});
    }
  }
  mesh.triangles = std::move(kept);

  // Drop the points no triangle uses.
  std::vector<vtkIdType> renumbered(mesh.points.size(), -1);
  for (const Triangle& t : mesh.triangles)
    for (vtkIdType id : t) renumbered[id] = 0;
  Mesh compact;
  for (std::size_t k = 0; k < mesh.points.size(); ++k)
    if (renumbered[k] == 0) {
      renumbered[k] = static_cast<vtkIdType>(compact.points.size());
      compact.points.push_back(mesh.points[k]);
      compact.onSphere.push_back(mesh.onSphere[k]);
    }
  for (Triangle& t : mesh.triangles)
    for (vtkIdType& id : t) id = renumbered[id];
  mesh.points = std::move(compact.points);
  mesh.onSphere = std::move(compact.onSphere);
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
  for (int k = 0; k < v.count(2); ++k)
    for (int j = 0; j < v.count(1); ++j)
      for (int i = 0; i < v.count(0); ++i)
        if (v.contains(Vec3(v.coordinate(0, i), v.coordinate(1, j), v.coordinate(2, k))))
          maxAbs = std::max(
              maxAbs,
              std::abs(values[i + v.count(0) * (j + static_cast<std::size_t>(v.count(1)) * k)]));
  const double tolerance = 1e-10 * maxAbs;
  const double maxStep = std::max({v.spacing(0), v.spacing(1), v.spacing(2)});

  // Each vertex onto the exact surface, in parallel; on the box's faces and the ball's sphere
  // it stays on them.
  const vtkIdType count = static_cast<vtkIdType>(mesh.points.size());
  std::vector<RefinedVertex> refined(mesh.points.size());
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
      refined[k] = refineOntoSurface(m, c, level, q, constraint, tolerance, maxStep);
      // A vertex near the boundary that Newton carried out of the domain: back onto the
      // boundary it crossed, and refined on it.
      bool outside = false;
      for (int a = 0; a < 3; ++a)
        if (q[a] < v.ranges[a][0] || q[a] > v.ranges[a][1]) {
          q[a] = std::clamp(q[a], v.ranges[a][0], v.ranges[a][1]);
          constraint.held[a] = outside = true;
        }
      if (!v.contains(q)) constraint.sphereRadiusDeg = v.ballRadiusDeg, outside = true;
      if (outside) refined[k] = refineOntoSurface(m, c, level, q, constraint, tolerance, maxStep);
    }
  });

  // Each triangle's front towards det D_ω > level: its normal along the gradient.
  for (Triangle& t : mesh.triangles) {
    const Vec3 normal =
        (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
    const Vec3 gradient = refined[t[0]].gradient + refined[t[1]].gradient + refined[t[2]].gradient;
    if (normal.dot(gradient) < 0) std::swap(t[1], t[2]);
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(count);
  auto value = pointArray("det_D_omega", 1, count), gradient = pointArray("gradient", 3, count),
       quaternion = pointArray("quaternion", 4, count), lengths = pointArray("lengths", 3, count);
  LevelSurfaceReport reached{tolerance, 0, 0};
  for (vtkIdType k = 0; k < count; ++k) {
    const Vec3& q = mesh.points[k];
    points->SetPoint(k, q.data());
    value->SetValue(k, refined[k].residual + level);
    gradient->SetTuple(k, refined[k].gradient.data());
    const Mat3 rotation = orientation(c, radians(q)).rotation;
    const Eigen::Quaterniond r = unitQuaternion(rotation);
    quaternion->SetTuple4(k, r.w(), r.x(), r.y(), r.z());
    lengths->SetTuple(k, actuatorLengths(m, rotation).data());
    reached.worstResidual = std::max(reached.worstResidual, std::abs(refined[k].residual));
    reached.unconverged += std::abs(refined[k].residual) > tolerance;
  }
  if (report) *report = reached;

  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(static_cast<vtkIdType>(mesh.triangles.size()),
                           3 * static_cast<vtkIdType>(mesh.triangles.size()));
  for (const Triangle& t : mesh.triangles) triangles->InsertNextCell(3, t.data());
  vtkNew<vtkIntArray> fieldIds;
  fieldIds->SetName("field");
  fieldIds->SetNumberOfValues(static_cast<vtkIdType>(mesh.triangles.size()));
  fieldIds->FillValue(static_cast<int>(Field::DetDOmega));
  vtkNew<vtkDoubleArray> levels;
  levels->SetName("level");
  levels->SetNumberOfValues(static_cast<vtkIdType>(mesh.triangles.size()));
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
