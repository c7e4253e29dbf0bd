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
#include <initializer_list>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "fields/parallel.hpp"
#include "fields/refine.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/inverse_position.hpp"

namespace loci {
namespace {

using Triangle = std::array<vtkTypeInt64, 3>;

/// A triangle mesh in coordinates (degrees), and which of its points lie on the box's faces (bit
/// a: a face of axis a) and on the ball's sphere. The triangles are three ids each.
struct Mesh {
  std::vector<Vec3> points;
  vtkSmartPointer<vtkTypeInt64Array> triangles;
  std::vector<unsigned char> faces;
  std::vector<char> onSphere;
  std::vector<char> onReach;  // on the boundary of a working mode's reach, where it was cut

  std::size_t triangleCount() const {
    return static_cast<std::size_t>(triangles->GetNumberOfValues() / 3);
  }
  vtkTypeInt64* triangle(std::size_t k) {
    return triangles->GetPointer(3 * static_cast<vtkIdType>(k));
  }
};

/// Marching cubes on `field`'s samples, read in place (no copy of the volume), over the grid's
/// indices: its single-precision points are then exact on the box's faces (whole numbers), and
/// are carried into degrees in double precision. Samples where the field is not a number (out
/// of a working mode's reach) are given, in a copy, the field's value where the reach ends on
/// the way to a neighbour that is within it (`atBoundary(inside, outside)`, coordinates), so
/// that along the edge to that neighbour the surface runs on a little past the reach as the
/// field does up to it (along the sample's other edges it may cross where the field does not:
/// those vertices do not reach the surface and are left out), and cutToReach ends it exactly;
/// those with no such neighbour, a value beyond every other (no surface among them).
template <typename AtBoundary>
Mesh gridSurface(const SampledVolume& sampled, Field field, double level,
                 const AtBoundary& atBoundary) {
  const Volume& v = sampled.volume;
  const std::vector<double>& sampledValues = sampled[field];
  if (sampledValues.size() != v.size())
    throw std::invalid_argument("levelSurface: " + std::string(fieldName(field)) + " not sampled");
  const std::vector<double>* valuesRead = &sampledValues;
  std::vector<double> filled;
  if (std::any_of(sampledValues.begin(), sampledValues.end(),
                  [](double x) { return std::isnan(x); })) {
    filled = sampledValues;
    double largest = 0;
    for (double x : sampledValues)
      if (std::isfinite(x)) largest = std::max(largest, std::abs(x - level));
    const int n0 = v.count(0), n1 = v.count(1), n2 = v.count(2);
    const auto index = [&](int i, int j, int k) {
      return i + static_cast<std::size_t>(n0) * (j + static_cast<std::size_t>(n1) * k);
    };
    const auto at = [&](int i, int j, int k) {
      return Vec3(v.coordinate(0, i), v.coordinate(1, j), v.coordinate(2, k));
    };
    inParallel(n2, [&](int begin, int end) {
      for (int k = begin; k < end; ++k)
        for (int j = 0; j < n1; ++j)
          for (int i = 0; i < n0; ++i) {
            if (!std::isnan(sampledValues[index(i, j, k)])) continue;
            // The nearest neighbour within reach: along an axis first, then across.
            double value = level + 2 * largest + 1;
            bool found = false;
            for (int reachShell = 1; reachShell <= 3 && !found; ++reachShell)
              for (int dk = -1; dk <= 1 && !found; ++dk)
                for (int dj = -1; dj <= 1 && !found; ++dj)
                  for (int di = -1; di <= 1 && !found; ++di) {
                    if (std::abs(di) + std::abs(dj) + std::abs(dk) != reachShell) continue;
                    const int a = i + di, b = j + dj, c = k + dk;
                    if (a < 0 || a >= n0 || b < 0 || b >= n1 || c < 0 || c >= n2) continue;
                    if (!std::isfinite(sampledValues[index(a, b, c)])) continue;
                    const double x = atBoundary(at(a, b, c), at(i, j, k));
                    if (std::isfinite(x)) value = x, found = true;
                  }
            filled[index(i, j, k)] = value;
          }
    });
    valuesRead = &filled;
  }
  const std::vector<double>& values = *valuesRead;
  vtkNew<vtkImageData> image;
  image->SetDimensions(v.count(0), v.count(1), v.count(2));
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName(fieldName(field).data());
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

  // Read out through the arrays' memory (per-point and per-cell calls cost as much as the
  // marching); VTK 9.1 makes single-precision points and 64-bit ids, other types are read
  // through the generic interface. Its cells are triangles only.
  Mesh mesh;
  vtkDataArray* points = out->GetPoints() ? out->GetPoints()->GetData() : nullptr;
  const std::size_t n = points ? static_cast<std::size_t>(points->GetNumberOfTuples()) : 0;
  mesh.points.resize(n);
  mesh.faces.assign(n, 0);
  mesh.onSphere.assign(n, 0);
  mesh.onReach.assign(n, 0);
  vtkFloatArray* floats = vtkFloatArray::SafeDownCast(points);
  for (std::size_t k = 0; k < n; ++k) {
    double index[3];
    if (floats)
      for (int a = 0; a < 3; ++a) index[a] = floats->GetPointer(0)[3 * k + a];
    else
      points->GetTuple(static_cast<vtkIdType>(k), index);
    for (int a = 0; a < 3; ++a) {
      const bool low = index[a] == 0, high = index[a] == v.count(a) - 1;
      mesh.points[k][a] = low    ? v.ranges[a][0]
                          : high ? v.ranges[a][1]
                                 : v.ranges[a][0] + index[a] * v.spacing(a);
      mesh.faces[k] |= (low || high) << a;
    }
  }
  vtkDataArray* connectivity = out->GetPolys()->GetConnectivityArray();
  mesh.triangles = vtkTypeInt64Array::SafeDownCast(connectivity);
  if (mesh.triangles == nullptr) {
    mesh.triangles = vtkSmartPointer<vtkTypeInt64Array>::New();
    mesh.triangles->SetNumberOfValues(connectivity->GetNumberOfValues());
    for (vtkIdType k = 0; k < connectivity->GetNumberOfValues(); ++k)
      mesh.triangles->SetValue(k, static_cast<vtkTypeInt64>(connectivity->GetComponent(k, 0)));
  }
  return mesh;
}

/// Cuts the mesh to where `inside` holds of its points: triangles wholly outside go, triangles
/// across the boundary are cut where their edges cross it, crossing(in, out) (one shared point
/// per edge, marked by `mark`), and points no triangle uses are dropped.
template <typename Crossing>
void cutMesh(Mesh& mesh, const std::vector<char>& inside, const Crossing& crossing,
             std::vector<char> Mesh::*mark) {
  std::map<std::pair<vtkTypeInt64, vtkTypeInt64>, vtkTypeInt64> cuts;
  const auto cut = [&](vtkTypeInt64 in, vtkTypeInt64 out) {
    const auto key = std::minmax(in, out);
    if (const auto it = cuts.find(key); it != cuts.end()) return it->second;
    mesh.points.push_back(crossing(mesh.points[in], mesh.points[out]));
    mesh.faces.push_back(mesh.faces[in] & mesh.faces[out]);  // an edge in a face stays in it
    mesh.onSphere.push_back(mark == &Mesh::onSphere || (mesh.onSphere[in] && mesh.onSphere[out]));
    mesh.onReach.push_back(mark == &Mesh::onReach);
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
      compact.faces.push_back(mesh.faces[k]);
      compact.onSphere.push_back(mesh.onSphere[k]);
      compact.onReach.push_back(mesh.onReach[k]);
    }
  mesh.points = std::move(compact.points);
  mesh.faces = std::move(compact.faces);
  mesh.onSphere = std::move(compact.onSphere);
  mesh.onReach = std::move(compact.onReach);
  mesh.triangles = vtkSmartPointer<vtkTypeInt64Array>::New();
  mesh.triangles->SetNumberOfValues(3 * static_cast<vtkIdType>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k)
    for (int v = 0; v < 3; ++v) mesh.triangle(k)[v] = renumbered[kept[k][v]];
}

/// Cuts the mesh to the ball |q| ≤ radius, exactly on its sphere where an edge crosses it.
void cutToBall(Mesh& mesh, double radius) {
  const double r2 = radius * radius;
  std::vector<char> inside(mesh.points.size());
  for (std::size_t k = 0; k < mesh.points.size(); ++k)
    inside[k] = mesh.points[k].squaredNorm() <= r2;
  // Where edge (a in, b out) crosses the sphere: |a + t (b − a)| = radius, t in (0, 1].
  const auto crossing = [&](const Vec3& a, const Vec3& b) {
    const Vec3 d = b - a;
    const double A = d.squaredNorm(), B = a.dot(d), C = a.squaredNorm() - r2;  // C ≤ 0
    const double t = (-B + std::sqrt(std::max(0.0, B * B - A * C))) / A;
    return Vec3(a + std::clamp(t, 0.0, 1.0) * d);
  };
  cutMesh(mesh, inside, crossing, &Mesh::onSphere);
}

/// Cuts the mesh to a working mode's reach (where det C is a number: every leg closes), where an
/// edge crosses its boundary at the point bisection on the edge finds (a billionth of the edge
/// inside it).
void cutToReach(Mesh& mesh, const Volume& v, const Mechanism& m, const Parametrisation& c) {
  const auto reachable = [&](const Vec3& q) {
    const std::array<double, kMaxDof> all = v.coordinates(q);
    return !std::isnan(
        evaluateField(Field::DetC, m, c, std::span<const double>(all.data(), v.coordinateCount)));
  };
  std::vector<char> inside(mesh.points.size());
  inParallel(static_cast<int>(mesh.points.size()), [&](int begin, int end) {
    for (int k = begin; k < end; ++k) inside[k] = reachable(mesh.points[k]);
  });
  if (std::all_of(inside.begin(), inside.end(), [](char in) { return in; })) return;
  const auto crossing = [&](const Vec3& a, const Vec3& b) {
    Vec3 in = a, out = b;
    for (int k = 0; k < 42; ++k) {
      const Vec3 middle = 0.5 * (in + out);
      (reachable(middle) ? in : out) = middle;
    }
    // A billionth of the edge inside, so that no rounding of its coordinates (the refinement's
    // cells, the files' digits) takes it out of reach.
    return Vec3(in + 1e-9 * (a - b));
  };
  cutMesh(mesh, inside, crossing, &Mesh::onReach);
}

vtkSmartPointer<vtkDoubleArray> pointArray(const char* name, int components, vtkIdType count) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(count);
  return a;
}

/// The point arrays of a volume's level surfaces and touch curves, `count` points of a design of
/// `legs` actuators: the points (double), `det_D_omega`, `gradient`, `quaternion`, the
/// actuators' values (`lengths` in mm; `actuators`, the angles in degrees, for a family with
/// working modes), and with working modes `reach`.
struct VertexArrays {
  vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
  vtkSmartPointer<vtkDoubleArray> value, gradient, quaternion, lengths, reach;

  VertexArrays(vtkIdType count, int legs, bool modes)
      : value(pointArray("det_D_omega", 1, count)),
        gradient(pointArray("gradient", 3, count)),
        quaternion(pointArray("quaternion", 4, count)),
        lengths(pointArray(modes ? "actuators" : "lengths", legs, count)),
        reach(modes ? pointArray("reach", 1, count) : nullptr) {
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(count);
  }

  void attachTo(vtkPolyData* data) const {
    data->SetPoints(points);
    for (vtkDoubleArray* a : {value.Get(), gradient.Get(), quaternion.Get(), lengths.Get()})
      data->GetPointData()->AddArray(a);
    if (reach) data->GetPointData()->AddArray(reach);
  }
};

}  // namespace

vtkSmartPointer<vtkPolyData> levelSurface(const SampledVolume& sampled, const Mechanism& m,
                                          const Parametrisation& c, double level,
                                          LevelSurfaceReport* report, Field field) {
  const Manipulator* paper = paperDesignOf(m);
  const int legs = m.dof();
  const Volume& v = sampled.volume;
  // The reach's boundary is where it is −kReachRounding: a reach that only touches 0 has none.
  const double drawnLevel = field == Field::Reach ? level - kReachRounding : level;
  const auto valueAt = [&](Field f, const Vec3& q) {
    const std::array<double, kMaxDof> all = v.coordinates(q);
    return evaluateField(f, m, c, std::span<const double>(all.data(), v.coordinateCount));
  };
  // Where the reach ends between a sample within it and one beyond: bisection on det C (not a
  // number beyond), then the field there.
  const auto atBoundary = [&](const Vec3& inside, const Vec3& outside) {
    Vec3 in = inside, out = outside;
    for (int k = 0; k < 30; ++k) {
      const Vec3 middle = 0.5 * (in + out);
      (std::isnan(valueAt(Field::DetC, middle)) ? out : in) = middle;
    }
    return valueAt(field, in);
  };
  Mesh mesh = gridSurface(sampled, field, drawnLevel, atBoundary);
  // A point of the boundary of reach moved along it onto field = level: Newton in the boundary's
  // tangent plane (the field's derivatives along it by differences of points put back on the
  // boundary; across it det D_ω has a square root's infinite slope), each step at most a cell
  // and halved while |field − level| does not fall, each point put back onto reach =
  // −kReachRounding by Newton along reach's gradient (then a billionth of a cell inside).
  // Left where it was unless it gets there, within a cell.
  const Vec3 spacing(v.spacing(0), v.spacing(1), v.spacing(2));
  const auto reachGradient = [&](const Vec3& q) {
    Vec3 g;
    for (int a = 0; a < 3; ++a) {
      Vec3 up = q, down = q;
      up[a] += 1e-6 * spacing[a];
      down[a] -= 1e-6 * spacing[a];
      g[a] = (valueAt(Field::Reach, up) - valueAt(Field::Reach, down)) / (2e-6 * spacing[a]);
    }
    return g;
  };
  const auto ontoBoundary = [&](Vec3 q) {
    for (int k = 0; k < 8; ++k) {
      const double r = valueAt(Field::Reach, q) + kReachRounding;
      const Vec3 g = reachGradient(q);
      if (!(g.squaredNorm() > 0)) break;
      q -= r * g / g.squaredNorm();
      if (std::abs(r) <= 1e-14) break;
    }
    const Vec3 g = reachGradient(q);
    if (g.squaredNorm() > 0) q += 1e-9 * spacing.minCoeff() * g.normalized();  // inside
    return q;
  };
  const auto ontoLevelAlongBoundary = [&](Vec3& q, double at, double tolerance) {
    const Vec3 start = q;
    Vec3 x = q;
    double f = valueAt(field, x) - at;
    for (int iteration = 0; iteration < 30 && std::isfinite(f) && std::abs(f) > tolerance;
         ++iteration) {
      const Vec3 n = reachGradient(x).normalized();
      std::array<Vec3, 2> t;
      t[0] = n.cross(std::abs(n[0]) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).normalized();
      t[1] = n.cross(t[0]);
      const double h = 1e-4 * spacing.minCoeff();
      Vec3 g = Vec3::Zero();
      for (const Vec3& d : t) {
        const double up = valueAt(field, ontoBoundary(x + h * d)),
                     down = valueAt(field, ontoBoundary(x - h * d));
        if (!std::isfinite(up) || !std::isfinite(down)) return;
        g += (up - down) / (2 * h) * d;
      }
      if (!(g.squaredNorm() > 0)) return;
      Vec3 step = -f * g / g.squaredNorm();
      if (step.norm() > spacing.minCoeff()) step *= spacing.minCoeff() / step.norm();
      bool progress = false;
      for (int halving = 0; halving < 10 && !progress; ++halving, step *= 0.5) {
        const Vec3 next = ontoBoundary(x + step);
        const double there = valueAt(field, next) - at;
        if (std::abs(there) < std::abs(f)) x = next, f = there, progress = true;
      }
      if (!progress) return;
    }
    if (std::isfinite(f) && std::abs(f) <= tolerance &&
        ((x - start).cwiseQuotient(spacing)).norm() <= 1.0 && v.contains(x) &&
        (x.array() >= Eigen::Array3d(v.ranges[0][0], v.ranges[1][0], v.ranges[2][0])).all() &&
        (x.array() <= Eigen::Array3d(v.ranges[0][1], v.ranges[1][1], v.ranges[2][1])).all())
      q = x;
  };
  if (v.ballRadiusDeg > 0) cutToBall(mesh, v.ballRadiusDeg);
  // A working mode's surfaces of det D_ω end where its reach does.
  const bool modes = hasField(m, Field::Reach);
  if (modes && field != Field::Reach) cutToReach(mesh, v, m, c);

  // The tolerance, relative to the largest |value| in the domain.
  const std::vector<double>& values = sampled[field];
  double maxAbs = 0;
  const auto widen = [&](double x) {
    if (std::isfinite(x)) maxAbs = std::max(maxAbs, std::abs(x));
  };
  if (v.ballRadiusDeg > 0)
    v.forEachSampleInDomain([&](std::size_t index, const Vec3&) { widen(values[index]); });
  else
    for (double x : values) widen(x);
  // The paper's family to 1e-10 of the largest |det D_ω|, as its figures were drawn; the
  // others to 1e-12, which their algebraic checks need (tests/render/test_families.cpp).
  const double tolerance = (paper ? 1e-10 : 1e-12) * maxAbs;
  const double maxStep = std::max({v.spacing(0), v.spacing(1), v.spacing(2)});

  // Each vertex onto the exact surface, in parallel; on the box's faces and the ball's sphere
  // it stays on them. Then its rotation's quaternion and lengths, written in place.
  const vtkIdType count = static_cast<vtkIdType>(mesh.points.size());
  // With working modes, both fields at every vertex, whichever surface it is of.
  const VertexArrays arrays(count, legs, modes);
  vtkPoints* const points = arrays.points;
  vtkDoubleArray *const value = arrays.value, *const gradient = arrays.gradient,
                        *const quaternion = arrays.quaternion, *const lengths = arrays.lengths,
                        *const reachValues = arrays.reach;
  std::vector<char> stopped(static_cast<std::size_t>(count), 0);
  double* const xyz = vtkDoubleArray::SafeDownCast(points->GetData())->GetPointer(0);
  inParallel(static_cast<int>(count), [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      Vec3& q = mesh.points[k];
      SurfaceConstraint constraint;
      if (mesh.onSphere[k]) constraint.sphereRadiusDeg = v.ballRadiusDeg;
      for (int a = 0; a < 3; ++a) constraint.held[a] = mesh.faces[k] >> a & 1;
      const auto valueOf = [&](Field f, const Vec3& at) {
        const std::array<double, kMaxDof> all = v.coordinates(at);
        return evaluateField(f, m, c, std::span<const double>(all.data(), v.coordinateCount));
      };
      RefinedVertex refined;
      if (mesh.onReach[k]) {
        // Where the surface meets the boundary of reach: moved along the boundary onto
        // det D_ω = level (the cut found it on a chord of the unrefined triangles), then its
        // value and gradient there.
        if (!constraint.held[0] && !constraint.held[1] && !constraint.held[2] &&
            constraint.sphereRadiusDeg == 0)
          ontoLevelAlongBoundary(q, drawnLevel, tolerance);
        refined =
            refineOntoSurface(m, c, v, drawnLevel, q, constraint, tolerance, maxStep, 0, field);
        stopped[k] = 1;
      } else {
        const Vec3 unrefined = q;
        refined =
            refineOntoSurface(m, c, v, drawnLevel, q, constraint, tolerance, maxStep, 20, field);
        // A vertex near the boundary that Newton carried out of the domain: back onto the
        // boundary it crossed, and refined on it.
        bool outside = false;
        for (int a = 0; a < 3; ++a)
          if (q[a] < v.ranges[a][0] || q[a] > v.ranges[a][1]) {
            q[a] = std::clamp(q[a], v.ranges[a][0], v.ranges[a][1]);
            constraint.held[a] = outside = true;
          }
        if (!v.contains(q)) constraint.sphereRadiusDeg = v.ballRadiusDeg, outside = true;
        if (outside)
          refined =
              refineOntoSurface(m, c, v, drawnLevel, q, constraint, tolerance, maxStep, 20, field);
        if (!std::isfinite(refined.residual)) {  // carried out of reach: where it was
          q = unrefined;
          refined.residual = valueOf(field, q) - drawnLevel;
          stopped[k] = 2;
        }
      }
      if (reachValues) {
        const double other = valueOf(field == Field::Reach ? Field::DetDOmega : Field::Reach, q);
        reachValues->GetPointer(0)[k] =
            (field == Field::Reach ? refined.residual + drawnLevel : other) + 0.0;
      }

      const Mat3& rotation = refined.rotation;
      const Eigen::Quaterniond r = unitQuaternion(rotation);
      LegLengths l = LegLengths::Zero();
      if (paper) {
        l.head<3>() = actuatorLengths(*paper, rotation);
      } else {
        const std::array<double, kMaxDof> all = v.coordinates(q);
        l = poseQuantities(m, c, std::span<const double>(all.data(), v.coordinateCount)).lengths;
      }
      // Each number + 0.0: a zero is +0, never −0, so that VTK's threaded ranges of the arrays
      // (in the .vtp) come out the same every run (as the sampled fields, sampling.cpp).
      const auto put = [](double* to, std::initializer_list<double> from) {
        for (double x : from) *to++ = x + 0.0;
      };
      put(xyz + 3 * k, {q[0], q[1], q[2]});
      value->GetPointer(0)[k] =
          field == Field::DetDOmega ? refined.residual + drawnLevel : valueOf(Field::DetDOmega, q);
      put(gradient->GetPointer(3 * k),
          {refined.gradient[0], refined.gradient[1], refined.gradient[2]});
      put(quaternion->GetPointer(4 * k), {r.w(), r.x(), r.y(), r.z()});
      for (int i = 0; i < legs; ++i) lengths->GetPointer(legs * k)[i] = l[i] + 0.0;
    }
  });
  LevelSurfaceReport reached{tolerance, maxAbs, 0, 0};
  vtkDoubleArray* own = field == Field::Reach ? reachValues : value;
  // With working modes, a vertex of det D_ω's surface that did not reach it on the boundary of
  // reach or within a cell of it, where det D_ω's square-root behaviour (C_ii = ±√Δ_i) bends
  // the surface and the samples beyond were extended, is not on the surface: left out with its
  // triangles. Elsewhere it is kept, and said.
  const auto nearBoundary = [&](vtkIdType k) {
    const Vec3 q(xyz + 3 * k);
    for (int a = 0; a < 3; ++a)
      for (const double side : {-1.0, 1.0}) {
        Vec3 beside = q;
        beside[a] += side * v.spacing(a);
        if (std::isnan(valueAt(Field::DetC, beside))) return true;
      }
    return false;
  };
  std::vector<char> off(static_cast<std::size_t>(count), 0);
  for (vtkIdType k = 0; k < count; ++k) {
    const double residual = std::abs(own->GetValue(k) - drawnLevel);
    if (stopped[k] == 1) {  // made by the cut: kept where it was moved onto the surface
      ++reached.onReachBoundary;
      if (residual <= tolerance) {
        ++reached.settledOnBoundary;
      } else if (field == Field::DetDOmega) {
        off[k] = 1;
        ++reached.leftOut;
      }
      reached.worstOnBoundary = std::max(reached.worstOnBoundary, residual);
      continue;
    }
    if (modes && field == Field::DetDOmega && !(residual <= tolerance) && nearBoundary(k)) {
      off[k] = 1;
      ++reached.leftOut;
      continue;
    }
    reached.worstResidual = std::max(reached.worstResidual, residual);
    reached.unconverged += !(residual <= tolerance);
  }
  if (report) *report = reached;
  if (reached.leftOut > 0) {
    std::vector<Triangle> kept;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
      const vtkTypeInt64* ids = mesh.triangle(t);
      if (!off[ids[0]] && !off[ids[1]] && !off[ids[2]]) kept.push_back({ids[0], ids[1], ids[2]});
    }
    mesh.triangles = vtkSmartPointer<vtkTypeInt64Array>::New();
    mesh.triangles->SetNumberOfValues(3 * static_cast<vtkIdType>(kept.size()));
    for (std::size_t t = 0; t < kept.size(); ++t)
      for (int v = 0; v < 3; ++v) mesh.triangle(t)[v] = kept[t][v];
  }

  vtkNew<vtkCellArray> triangles;
  triangles->SetData(3, mesh.triangles);
  const vtkIdType triangleCount = static_cast<vtkIdType>(mesh.triangleCount());
  vtkNew<vtkIntArray> fieldIds;
  fieldIds->SetName("field");
  fieldIds->SetNumberOfValues(triangleCount);
  fieldIds->FillValue(static_cast<int>(field));
  vtkNew<vtkDoubleArray> levels;
  levels->SetName("level");
  levels->SetNumberOfValues(triangleCount);
  levels->FillValue(level);

  auto surface = vtkSmartPointer<vtkPolyData>::New();
  arrays.attachTo(surface);
  surface->SetPolys(triangles);
  surface->GetCellData()->AddArray(fieldIds);
  surface->GetCellData()->AddArray(levels);
  // Each triangle's front towards det D_ω > level.
  turnTriangles(surface, gradient);
  return surface;
}

vtkSmartPointer<vtkPolyData> touchCurvesData(const TouchCurves& touches, Field field,
                                             const Volume& v, const Mechanism& m,
                                             const Parametrisation& c) {
  std::vector<Vec3> all = touches.points;
  for (const std::vector<Vec3>& curve : touches.curves)
    all.insert(all.end(), curve.begin(), curve.end());
  const vtkIdType count = static_cast<vtkIdType>(all.size());
  const int legs = m.dof();
  const bool modes = hasField(m, Field::Reach);
  const VertexArrays arrays(count, legs, modes);
  vtkPoints* const points = arrays.points;
  vtkDoubleArray *const value = arrays.value, *const gradient = arrays.gradient,
                        *const quaternion = arrays.quaternion, *const lengths = arrays.lengths,
                        *const reachValues = arrays.reach;
  for (vtkIdType k = 0; k < count; ++k) {
    const Vec3& q = all[static_cast<std::size_t>(k)];
    points->SetPoint(k, q.data());
    const std::array<double, kMaxDof> coordinates = v.coordinates(q);
    const std::span<const double> at(coordinates.data(), v.coordinateCount);
    const SampleQuantities s = poseQuantities(m, c, at);
    value->SetValue(k, s.detDOmega + 0.0);
    gradient->SetTuple3(k, 0, 0, 0);
    const Eigen::Quaterniond r = unitQuaternion(
        m.poseOf(c, PoseVector::Map(coordinates.data(), v.coordinateCount)).pose.rotation);
    quaternion->SetTuple4(k, r.w() + 0.0, r.x() + 0.0, r.y() + 0.0, r.z() + 0.0);
    for (int i = 0; i < legs; ++i) lengths->SetComponent(k, i, s.lengths[i] + 0.0);
    if (reachValues) reachValues->SetValue(k, s.reach + 0.0);
  }
  vtkNew<vtkCellArray> vertices, lines;
  for (std::size_t k = 0; k < touches.points.size(); ++k) {
    const vtkIdType id = static_cast<vtkIdType>(k);
    vertices->InsertNextCell(1, &id);
  }
  vtkIdType next = static_cast<vtkIdType>(touches.points.size());
  for (const std::vector<Vec3>& curve : touches.curves) {
    lines->InsertNextCell(static_cast<vtkIdType>(curve.size()));
    for (std::size_t k = 0; k < curve.size(); ++k) lines->InsertCellPoint(next++);
  }
  const vtkIdType cells = vertices->GetNumberOfCells() + lines->GetNumberOfCells();
  vtkNew<vtkIntArray> fieldIds;
  fieldIds->SetName("field");
  fieldIds->SetNumberOfValues(cells);
  fieldIds->FillValue(static_cast<int>(field));
  vtkNew<vtkDoubleArray> levels;
  levels->SetName("level");
  levels->SetNumberOfValues(cells);
  levels->FillValue(0);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  arrays.attachTo(data);
  data->SetVerts(vertices);
  data->SetLines(lines);
  data->GetCellData()->AddArray(fieldIds);
  data->GetCellData()->AddArray(levels);
  return data;
}

void turnTriangles(vtkPolyData* surface, vtkDataArray* towards) {
  vtkDataArray* ids = surface->GetPolys()->GetConnectivityArray();
  vtkDoubleArray* points = vtkDoubleArray::SafeDownCast(surface->GetPoints()->GetData());
  vtkDoubleArray* directions = vtkDoubleArray::SafeDownCast(towards);
  if (!points || !directions)
    throw std::invalid_argument("turnTriangles: double points and directions only");
  const double* xyz = points->GetPointer(0);
  const double* d = directions->GetPointer(0);
  const auto point = [&](vtkIdType k) { return Vec3(xyz + 3 * k); };
  const auto direction = [&](vtkIdType k) { return Vec3(d + 3 * k); };
  // 64-bit ids (VTK 9.1's) in place, in parallel; any other type through its generic interface.
  vtkTypeInt64Array* ids64 = vtkTypeInt64Array::SafeDownCast(ids);
  const auto turn = [&](vtkIdType k) {
    vtkIdType t[3];
    for (int v = 0; v < 3; ++v)
      t[v] = ids64 ? ids64->GetPointer(0)[3 * k + v]
                   : static_cast<vtkIdType>(ids->GetComponent(3 * k + v, 0));
    const Vec3 normal = (point(t[1]) - point(t[0])).cross(point(t[2]) - point(t[0]));
    if (normal.dot(direction(t[0]) + direction(t[1]) + direction(t[2])) >= 0) return;
    if (ids64) {
      std::swap(ids64->GetPointer(0)[3 * k + 1], ids64->GetPointer(0)[3 * k + 2]);
    } else {
      ids->SetComponent(3 * k + 1, 0, static_cast<double>(t[2]));
      ids->SetComponent(3 * k + 2, 0, static_cast<double>(t[1]));
    }
  };
  const vtkIdType count = ids->GetNumberOfValues() / 3;
  if (ids64)
    inParallel(static_cast<int>(count), [&](int begin, int end) {
      for (int k = begin; k < end; ++k) turn(k);
    });
  else
    for (vtkIdType k = 0; k < count; ++k) turn(k);
}

}  // namespace loci
