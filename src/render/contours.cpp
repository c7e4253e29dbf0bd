/// @file contours.cpp
#include "render/contours.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkContourFilter.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStripper.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

#include "fields/refine.hpp"
#include "figure/statements.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/inverse_position.hpp"
#include "kinematics/parametrisation.hpp"

namespace loci {
namespace {

/// The fields as named point arrays of `image`, read in place (no copy: the arrays point into
/// the sampled values, which the Figure keeps beside the image).
void addArrays(vtkImageData* image,
               const std::array<std::vector<double>, kAllFields.size()>& values) {
  for (Field f : kAllFields) {
    const std::vector<double>& v = values[static_cast<std::size_t>(f)];
    if (v.empty()) continue;  // a field a volume was not sampled for
    vtkNew<vtkDoubleArray> array;
    array->SetName(std::string(fieldName(f)).c_str());
    array->SetArray(const_cast<double*>(v.data()), static_cast<vtkIdType>(v.size()), 1);
    image->GetPointData()->AddArray(array);
  }
}

double maxAbsOf(const std::vector<double>& values) {
  double m = 0;
  for (double x : values) m = std::max(m, std::abs(x));
  return m;
}

/// The polylines of marching squares on one field at one level, as lists of (u, v).
std::vector<std::vector<Vec2>> gridContours(vtkImageData* image, Field field, double level) {
  vtkNew<vtkContourFilter> contour;
  contour->SetInputData(image);
  contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                  std::string(fieldName(field)).c_str());
  contour->SetValue(0, level);
  contour->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  contour->ComputeScalarsOff();
  vtkNew<vtkStripper> stripper;  // segments sharing a vertex → polylines
  stripper->SetInputConnection(contour->GetOutputPort());
  stripper->JoinContiguousSegmentsOn();
  stripper->Update();
  vtkPolyData* strips = stripper->GetOutput();

  std::vector<std::vector<Vec2>> polylines;
  vtkCellArray* lines = strips->GetLines();
  vtkNew<vtkIdList> ids;
  // An edge to a sample out of reach (NaN) gives a NaN point: the polyline is cut there, and
  // ends a cell short of where the field stops.
  for (lines->InitTraversal(); lines->GetNextCell(ids);) {
    polylines.emplace_back();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      double x[3];
      strips->GetPoint(ids->GetId(k), x);
      if (std::isfinite(x[0]) && std::isfinite(x[1]))
        polylines.back().emplace_back(x[0], x[1]);
      else if (!polylines.back().empty())
        polylines.emplace_back();
    }
  }
  std::erase_if(polylines, [](const std::vector<Vec2>& p) { return p.size() < 2; });
  return polylines;
}

/// A polyline of marching squares, joined with the others it shares an end with.
struct GridCurve {
  std::vector<Vec2> points;
  bool closed = false;  ///< the last point joins the first (not repeated in `points`)
};

/// Joins polylines that share an endpoint (marching squares' points are exact, so shared ends
/// are equal), so that every curve is one polyline, and marks the ones that close on themselves.
std::vector<GridCurve> wholeCurves(std::vector<std::vector<Vec2>> pieces) {
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t a = 0; a < pieces.size() && !joined; ++a)
      for (std::size_t b = a + 1; b < pieces.size() && !joined; ++b) {
        std::vector<Vec2>& p = pieces[a];
        std::vector<Vec2>& q = pieces[b];
        if (p.empty() || q.empty() || p.front() == p.back()) continue;
        if (p.back() == q.back() || p.front() == q.front()) std::reverse(q.begin(), q.end());
        if (p.back() == q.front()) {
          p.insert(p.end(), q.begin() + 1, q.end());
        } else if (p.front() == q.back()) {
          q.insert(q.end(), p.begin() + 1, p.end());
          p.swap(q);
        } else {
          continue;
        }
        q.clear();
        joined = true;
      }
  }
  std::vector<GridCurve> curves;
  for (std::vector<Vec2>& piece : pieces) {
    if (piece.size() < 2) continue;
    GridCurve c;
    c.closed = piece.size() > 2 && piece.front() == piece.back();
    if (c.closed) piece.pop_back();
    c.points = std::move(piece);
    curves.push_back(std::move(c));
  }
  return curves;
}

/// Which coordinate a vertex on the plane's boundary must keep (0 for u, 1 for v), or −1; a
/// vertex within 1e-9 of a cell of the boundary is put exactly on it (the grid's last column,
/// u0 + (n − 1) · spacing, can miss u1 by a rounding).
int holdOnBoundary(const Plane& p, Vec2& uv) {
  const auto snap = [](double& x, const std::array<double, 2>& range, double spacing) {
    for (double edge : range)
      if (std::abs(x - edge) <= 1e-9 * spacing) {
        x = edge;
        return true;
      }
    return false;
  };
  if (snap(uv[0], p.uRange, p.uSpacing())) return 0;
  if (snap(uv[1], p.vRange, p.vSpacing())) return 1;
  return -1;
}

Vec2 clampedTo(const Plane& p, const Vec2& uv) {
  return Vec2(std::clamp(uv[0], p.uRange[0], p.uRange[1]),
              std::clamp(uv[1], p.vRange[0], p.vRange[1]));
}

/// A refined polyline cut to the plane's disc (Plane::discRadiusDeg > 0): its pieces inside,
/// each ending where it leaves the disc on the point of the circle where the field takes its
/// level. A closed polyline that stays inside is returned whole (closed).
struct DiscPiece {
  std::vector<Vec2> points;
  bool closed = false;
};
std::vector<DiscPiece> cutToDisc(std::vector<Vec2> points, bool closed, const LevelCurve& curve,
                                 double tolerance, double cell) {
  const Plane& plane = curve.plane;
  const double radius = plane.discRadiusDeg;
  const auto inside = [&](const Vec2& p) { return plane.contains(p[0], p[1]); };
  if (std::all_of(points.begin(), points.end(), inside)) return {{std::move(points), closed}};
  if (closed) {  // start at a vertex outside, and come back to it
    const auto out = std::find_if_not(points.begin(), points.end(), inside);
    std::rotate(points.begin(), out, points.end());
    points.push_back(points.front());
  }
  // Where the segment from a (inside) to b (outside) meets the circle, moved onto the level.
  const auto edgePoint = [&](const Vec2& a, const Vec2& b) {
    const Vec2 d = b - a;
    const double qa = d.squaredNorm(), qb = 2 * a.dot(d), qc = a.squaredNorm() - radius * radius;
    const double t =
        std::clamp((-qb + std::sqrt(std::max(0.0, qb * qb - 4 * qa * qc))) / (2 * qa), 0.0, 1.0);
    Vec2 p = a + t * d;
    refineOntoCircle(curve, p, radius, tolerance, cell);
    return p;
  };
  std::vector<DiscPiece> pieces;
  std::vector<Vec2> piece;
  for (std::size_t n = 0; n < points.size(); ++n) {
    const bool in = inside(points[n]);
    if (n > 0 && in != inside(points[n - 1])) {
      const Vec2 p = in ? edgePoint(points[n], points[n - 1]) : edgePoint(points[n - 1], points[n]);
      piece.push_back(p);
      if (!in) {
        pieces.push_back({std::move(piece), false});
        piece.clear();
      }
    }
    if (in) piece.push_back(points[n]);
  }
  if (piece.size() >= 2) pieces.push_back({std::move(piece), false});
  std::erase_if(pieces, [](const DiscPiece& p) { return p.points.size() < 2; });
  return pieces;
}

}  // namespace

vtkSmartPointer<vtkImageData> toImageData(const SampledPlane& sampled) {
  const Plane& p = sampled.plane;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(p.uCount(), p.vCount(), 1);
  image->SetOrigin(p.uRange[0], p.vRange[0], 0);
  image->SetSpacing(p.uSpacing(), p.vSpacing(), 1);
  addArrays(image, sampled.values);
  image->GetPointData()->SetActiveScalars(std::string(fieldName(Field::DetD)).c_str());
  return image;
}

vtkSmartPointer<vtkImageData> toImageData(const SampledVolume& sampled) {
  const Volume& v = sampled.volume;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(v.count(0), v.count(1), v.count(2));
  image->SetOrigin(v.ranges[0][0], v.ranges[1][0], v.ranges[2][0]);
  image->SetSpacing(v.spacing(0), v.spacing(1), v.spacing(2));
  addArrays(image, sampled.values);
  if (v.ballRadiusDeg > 0) {
    // Samples outside the ball are outside the domain: hidden points (VTK's blanking, which
    // ParaView and VTK's filters honour), their values those of the same rotations inside.
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    ghosts->SetNumberOfValues(static_cast<vtkIdType>(v.size()));
    ghosts->FillValue(vtkDataSetAttributes::HIDDENPOINT);
    v.forEachSampleInDomain([&](std::size_t index, const Vec3&) {
      ghosts->SetValue(static_cast<vtkIdType>(index), 0);
    });
    image->GetPointData()->AddArray(ghosts);
  }
  return image;
}

vtkSmartPointer<vtkPolyData> levelCurves(const SampledPlane& sampled, vtkImageData* image,
                                         const Mechanism& m, const Parametrisation& c, Field field,
                                         const std::vector<double>& levels) {
  const Plane& plane = sampled.plane;
  const double cell = std::max(plane.uSpacing(), plane.vSpacing());

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> fieldIds, representation;
  fieldIds->SetName("field");
  representation->SetName("representation");
  vtkNew<vtkDoubleArray> levelValues;
  levelValues->SetName("level");
  const Manipulator* paper = paperDesignOf(m);
  const int legs = m.dof();
  const std::vector<Quantity> actuatorNames = m.actuators();  // L1 … Ln, or a1 … an
  std::vector<vtkSmartPointer<vtkDoubleArray>> lengths;
  for (int i = 0; i < legs; ++i) {
    lengths.push_back(vtkSmartPointer<vtkDoubleArray>::New());
    lengths[i]->SetName(actuatorNames[static_cast<std::size_t>(i)].name.c_str());
  }

  for (double level : levels) {
    // The curve families to trace: det D = 0 as its two factors' zero sets (see the header).
    std::vector<Field> traced{field};
    const auto& factors = describe(field).zeroSetFactors;
    if (factors && level == 0) traced = {(*factors)[0], (*factors)[1]};
    // det C = 0 of a family with working modes is the boundary of their reach, past which det C
    // is not defined: the zero set of its margin `reach`, which changes sign there.
    if (field == Field::DetC && level == 0 && hasField(m, Field::Reach)) traced = {Field::Reach};
    for (Field piece : traced) {
      // A field zero everywhere has no level set to trace at 0: its samples are rounding, and
      // marching squares would draw their noise (the panel says so in words instead).
      if (level == 0 && isZeroEverywhere(piece, sampled, m)) continue;
      // Only the parametrisation's factor of det D is drawn as its lines (representation 1).
      const bool parametrisationsOwn = factors && level == 0 && piece == (*factors)[1];
      const LevelCurve curve{m, c, plane, piece, level};
      const double tolerance = levelTolerance(piece, maxAbsOf(sampled[piece]));
      for (const GridCurve& polyline : wholeCurves(gridContours(image, piece, level))) {
        std::vector<Vec2> refined;
        for (Vec2 uv : polyline.points) {
          refineOntoLevel(curve, uv, tolerance, cell, 12, holdOnBoundary(plane, uv));
          // Inside the range: a vertex refined past the boundary is moved back onto it and
          // refined along it (and, near a corner, kept inside).
          if (const Vec2 inside = clampedTo(plane, uv); inside != uv) {
            uv = inside;
            refineOntoLevel(curve, uv, tolerance, cell, 12, holdOnBoundary(plane, uv));
            uv = clampedTo(plane, uv);
          }
          // Out of reach (a family with working modes): NaN, left out. The paper's family has
          // none, and its refinement is not slowed by the test.
          if (paper || std::isfinite(curve.residual(uv))) refined.push_back(uv);
        }
        if (refined.size() < 2) continue;
        // Within the rotation vector's ball: what lies outside it repeats orientations inside.
        std::vector<DiscPiece> kept =
            plane.discRadiusDeg > 0
                ? cutToDisc(std::move(refined), polyline.closed, curve, tolerance, cell)
                : std::vector<DiscPiece>{{std::move(refined), polyline.closed}};
        for (const DiscPiece& part : kept) {
          vtkNew<vtkIdList> ids;
          for (const Vec2& uv : part.points) {
            ids->InsertNextId(points->InsertNextPoint(uv[0], uv[1], 0.0));
            if (paper) {
              const Vec3 l = actuatorLengths(
                  *paper, orientation(c, radians(plane.angles(uv[0], uv[1]))).rotation);
              for (int i = 0; i < 3; ++i) lengths[i]->InsertNextValue(l[i]);
            } else {
              const std::array<double, kMaxDof> q = plane.coordinates(uv[0], uv[1]);
              const SampleQuantities at =
                  poseQuantities(m, c, std::span<const double>(q.data(), plane.coordinateCount));
              for (int i = 0; i < legs; ++i) lengths[i]->InsertNextValue(at.lengths[i]);
            }
          }
          if (part.closed) ids->InsertNextId(ids->GetId(0));
          lines->InsertNextCell(ids);
          fieldIds->InsertNextValue(static_cast<int>(field));
          levelValues->InsertNextValue(level);
          representation->InsertNextValue(parametrisationsOwn ? 1 : 0);
        }
      }
    }
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetLines(lines);
  out->GetCellData()->AddArray(fieldIds);
  out->GetCellData()->AddArray(levelValues);
  out->GetCellData()->AddArray(representation);
  for (auto& a : lengths) out->GetPointData()->AddArray(a);
  return out;
}

vtkSmartPointer<vtkPolyData> touchPoints(const SampledPlane& sampled, const Mechanism& m,
                                         const Parametrisation& c, Field field,
                                         const std::vector<Vec2>& at,
                                         const std::vector<std::vector<Vec2>>& curves) {
  const Plane& plane = sampled.plane;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIntArray> fieldIds, representation;
  fieldIds->SetName("field");
  representation->SetName("representation");
  vtkNew<vtkDoubleArray> levels;
  levels->SetName("level");
  const std::vector<Quantity> actuatorNames = m.actuators();  // L1 … Ln, or a1 … an
  std::vector<vtkSmartPointer<vtkDoubleArray>> lengths;
  for (int i = 0; i < m.dof(); ++i) {
    lengths.push_back(vtkSmartPointer<vtkDoubleArray>::New());
    lengths[i]->SetName(actuatorNames[static_cast<std::size_t>(i)].name.c_str());
  }
  const auto addPoint = [&](const Vec2& uv) {
    const std::array<double, kMaxDof> q = plane.coordinates(uv[0], uv[1]);
    const SampleQuantities here =
        poseQuantities(m, c, std::span<const double>(q.data(), plane.coordinateCount));
    for (int i = 0; i < m.dof(); ++i) lengths[i]->InsertNextValue(here.lengths[i]);
    return points->InsertNextPoint(uv[0], uv[1], 0.0);
  };
  const auto addCell = [&] {
    fieldIds->InsertNextValue(static_cast<int>(field));
    levels->InsertNextValue(0);
    representation->InsertNextValue(kTouchRepresentation);
  };
  // The cell arrays' order is the cells': vertices first, then lines.
  for (const Vec2& uv : at) {
    const vtkIdType id = addPoint(uv);
    verts->InsertNextCell(1, &id);
    addCell();
  }
  vtkNew<vtkCellArray> lines;
  for (const std::vector<Vec2>& curve : curves) {
    vtkNew<vtkIdList> ids;
    for (const Vec2& uv : curve) ids->InsertNextId(addPoint(uv));
    lines->InsertNextCell(ids);
    addCell();
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetVerts(verts);
  out->SetLines(lines);
  out->GetCellData()->AddArray(fieldIds);
  out->GetCellData()->AddArray(levels);
  out->GetCellData()->AddArray(representation);
  for (auto& a : lengths) out->GetPointData()->AddArray(a);
  return out;
}

}  // namespace loci
