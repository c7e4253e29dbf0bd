/// @file sampling.cpp
#include "fields/sampling.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <thread>

#include "fields/parallel.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/rotation.hpp"
#include "kinematics/singularity.hpp"

namespace loci {
namespace {

/// Which fields a kernel writes, and where: out[f] is null for a field not wanted.
using Outputs = std::array<double*, kAllFields.size()>;

/// The wanted fields of `out`, with their value functions, for the inner loop.
struct Writer {
  struct Target {
    double (*value)(const SampleQuantities&);
    double* destination;
  };
  std::vector<Target> targets;
  bool usesLengths = false;

  explicit Writer(const Outputs& out) {
    for (const FieldDescriptor& d : fieldDescriptors())
      if (double* q = out[static_cast<std::size_t>(d.id)]) {
        targets.push_back({d.value, q});
        usesLengths = usesLengths || d.usesLengths;
      }
  }
  /// `+ 0.0` makes −0 (det E · det D_ω where det D_ω is 0) +0: a field that vanishes holds one
  /// zero, so that VTK's range of it, taken over threads, is not −0 in one run and 0 in the
  /// next (it is written into the .vti).
  void write(std::size_t at, const SampleQuantities& q) const {
    for (const Target& t : targets) t.destination[at] = t.value(q) + 0.0;
  }
};

/// The parametrisation's factors, if it is a product of rotations by one coordinate each with
/// weight 1 (every Euler sequence); the fast kernel needs that, others go through the per-pose
/// functions.
struct SingleAngleFactors {
  bool ok = true;
  std::array<int, 3> angle{};  // which θ factor k turns by
  std::array<Axis, 3> axis{};
};

SingleAngleFactors singleAngleFactors(const Parametrisation& c) {
  SingleAngleFactors s;
  const std::array<RotationFactor, 3>* factors = c.axisFactors();
  if (factors == nullptr) return {.ok = false};
  for (int k = 0; k < 3; ++k) {
    int nonzero = 0;
    for (int j = 0; j < 3; ++j)
      if ((*factors)[k].weights[j] != 0) {
        ++nonzero;
        s.angle[k] = j;
        s.ok = s.ok && (*factors)[k].weights[j] == 1;
      }
    s.ok = s.ok && nonzero == 1;
    s.axis[k] = (*factors)[k].axis;
  }
  return s;
}

Vec3 unitAxis(Axis a) {
  return Vec3::Unit(static_cast<int>(a));
}

/// Sines and cosines of a grid's angles (degrees → radians once).
struct TrigTable {
  std::vector<double> c, s;
  TrigTable(int n, double first, double spacing) : c(n), s(n) {
    for (int i = 0; i < n; ++i) {
      const double a = radians(first + i * spacing);
      c[i] = std::cos(a);
      s[i] = std::sin(a);
    }
  }
};

/// A basic rotation as F(θ) = P0 + cos θ P1 + sin θ P2, and a vector x turned by M F(θ) as
/// M P0 x + cos θ (M P1 x) + sin θ (M P2 x).
struct Turning {
  Vec3 constant, cosine, sine;
  Vec3 at(double c, double s) const { return constant + c * cosine + s * sine; }
};
Turning turning(const Mat3& m, Axis axis, const Vec3& x) {
  const Mat3 p0 = basicRotation(axis, 0, 0);
  return {m * (p0 * x), m * ((basicRotation(axis, 1, 0) - p0) * x),
          m * ((basicRotation(axis, 0, 1) - p0) * x)};
}

/// The sign of the permutation k → angle[k] (E's columns are in angle order).
double permutationSign(const std::array<int, 3>& angle) {
  int inversions = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) inversions += angle[a] > angle[b];
  return inversions % 2 ? -1.0 : 1.0;
}

/// Rows [rowBegin, rowEnd) of a plane into `out` (index i + j·uCount).
///
/// Along a row only u turns, and it turns one factor F_p, so R = A · F_p(u) · C with A (the
/// factors before it) and C (after it) the same along the row; R B_i = A F_p(u) (C B_i) and
/// row i of D_ω, 2 A_i × R B_i, are linear in (1, cos u, sin u): six products each (Turning). E's
/// column for factor k's angle is (F0 ⋯ F_{k−1}) a_k, the axis a_k carried into frame A, so det E =
/// ± det[a0, F0 a1, F0 F1 a2] = ± det[a0, a1, F1 a2] (F0 turns about a0): it depends on the middle
/// factor's angle alone.
void sampleRows(const Manipulator& m, const Parametrisation& c, const Plane& plane, int rowBegin,
                int rowEnd, const Outputs& out) {
  const int nu = plane.uCount();
  const Writer writer(out);
  const double scale = detDOmegaBound(m);
  const SingleAngleFactors f = singleAngleFactors(c);
  if (!f.ok) {  // general parametrisations: the per-pose functions
    for (int j = rowBegin; j < rowEnd; ++j)
      for (int i = 0; i < nu; ++i)
        writer.write(static_cast<std::size_t>(j) * nu + i,
                     poseQuantities(m, c, plane.angles(plane.u(i), plane.v(j))));
    return;
  }
  int p = 0;  // the factor that turns with u
  while (f.angle[p] != plane.uAxis()) ++p;
  const TrigTable u(nu, plane.uRange[0], plane.uSpacing());
  const double fc = std::cos(radians(plane.fixedValue())),
               fs = std::sin(radians(plane.fixedValue()));
  const double sign = permutationSign(f.angle);
  const Vec3 a0 = unitAxis(f.axis[0]), a1 = unitAxis(f.axis[1]), a2 = unitAxis(f.axis[2]);
  const auto detE = [&](const Vec3& f1a2) { return sign * a0.dot(a1.cross(f1a2)); };
  // det E along the row when the middle factor turns with u.
  const Turning middle = turning(Mat3::Identity(), f.axis[1], a2);

  for (int j = rowBegin; j < rowEnd; ++j) {
    const double vc = std::cos(radians(plane.v(j))), vs = std::sin(radians(plane.v(j)));
    std::array<Mat3, 3> factor;
    for (int k = 0; k < 3; ++k)
      if (k != p)
        factor[k] = f.angle[k] == plane.fixedAxis() ? basicRotation(f.axis[k], fc, fs)
                                                    : basicRotation(f.axis[k], vc, vs);
    Mat3 before = Mat3::Identity(), after = Mat3::Identity();
    for (int k = 0; k < p; ++k) before = before * factor[k];
    for (int k = p + 1; k < 3; ++k) after = after * factor[k];
    // R B_i, and row i of D_ω, 2 A_i × R B_i, both linear in (1, cos u, sin u).
    std::array<Turning, 3> legs, rows;
    for (int leg = 0; leg < 3; ++leg) {
      legs[leg] = turning(before, f.axis[p], after * m.platform[leg]);
      const Vec3 twiceA = 2.0 * m.base[leg];
      rows[leg] = {twiceA.cross(legs[leg].constant), twiceA.cross(legs[leg].cosine),
                   twiceA.cross(legs[leg].sine)};
    }
    const double rowDetE = p == 1 ? 0.0 : detE(factor[1] * a2);

    for (int i = 0; i < nu; ++i) {
      const double cu = u.c[i], su = u.s[i];
      const Vec3 r0 = rows[0].at(cu, su), r1 = rows[1].at(cu, su), r2 = rows[2].at(cu, su);
      SampleQuantities q;
      q.detDOmega = r0.dot(r1.cross(r2));  // det D_ω by its rows
      q.detE = p == 1 ? detE(middle.at(cu, su)) : rowDetE;
      q.detDOmegaScale = scale;
      q.normalisedDetDOmega = scale > 0 ? q.detDOmega / scale : 0.0;
      if (writer.usesLengths) {
        for (int leg = 0; leg < 3; ++leg)
          q.lengths[leg] = (legs[leg].at(cu, su) - m.base[leg]).norm();
        q.detC = determinantC(q.lengths.head<3>());
      }
      writer.write(static_cast<std::size_t>(j) * nu + i, q);
    }
  }
}

/// Rows [rowBegin, rowEnd) of a plane of a design of any family into `out`: one call of the
/// family's evaluateRow a row (its own loop, no virtual call a sample).
void sampleRowsOf(const Mechanism& mechanism, const Parametrisation& c, const Plane& plane,
                  int rowBegin, int rowEnd, const Outputs& out) {
  const int nu = plane.uCount();
  const Writer writer(out);
  std::vector<double> us(nu);
  for (int i = 0; i < nu; ++i) us[i] = plane.u(i);
  const int legs = mechanism.dof();
  std::vector<double> detDOmega(nu), normalised(nu), detE(nu), detC(nu), reach(nu);
  std::vector<std::vector<double>> lengths(legs);
  // Only what the wanted fields read.
  const auto wanted = [&](Field f) { return out[static_cast<std::size_t>(f)] != nullptr; };
  PoseBatchOutputs batch;
  if (wanted(Field::DetDOmega) || wanted(Field::DetD)) batch.detDOmega = detDOmega.data();
  if (wanted(Field::DetDOmegaNormalised)) batch.normalisedDetDOmega = normalised.data();
  if (wanted(Field::DetE) || wanted(Field::DetD)) batch.detE = detE.data();
  if (wanted(Field::Reach)) batch.reach = reach.data();
  if (writer.usesLengths) {
    batch.detC = detC.data();
    for (int leg = 0; leg < legs; ++leg) {
      lengths[leg].resize(nu);
      batch.actuators[leg] = lengths[leg].data();
    }
  }
  for (int j = rowBegin; j < rowEnd; ++j) {
    const std::array<double, kMaxDof> first = plane.coordinates(us[0], plane.v(j));
    mechanism.evaluateRow(c, PoseVector::Map(first.data(), plane.coordinateCount), plane.uAxis(),
                          us, batch);
    for (int i = 0; i < nu; ++i) {
      SampleQuantities q;
      q.detDOmega = detDOmega[i];
      q.detE = detE[i];
      q.normalisedDetDOmega = normalised[i];
      q.reach = reach[i];
      if (writer.usesLengths) {
        q.detC = detC[i];
        for (int leg = 0; leg < legs; ++leg) q.lengths[leg] = lengths[leg][i];
      }
      writer.write(static_cast<std::size_t>(j) * nu + i, q);
    }
  }
}

}  // namespace

int samplingThreads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(std::min(n, 64u));
}

namespace {

/// Rows [rowBegin, rowEnd) of a plane into the outputs: the paper's kernel, or another family's.
using RowKernel = std::function<void(const Plane&, int, int, const Outputs&)>;

RowKernel paperRows(const Manipulator& m, const Parametrisation& c) {
  return [&m, &c](const Plane& p, int begin, int end, const Outputs& out) {
    sampleRows(m, c, p, begin, end, out);
  };
}

RowKernel rowsOf(const Mechanism& mechanism, const Parametrisation& c) {
  if (const Manipulator* m = paperDesignOf(mechanism)) return paperRows(*m, c);
  return [&mechanism, &c](const Plane& p, int begin, int end, const Outputs& out) {
    sampleRowsOf(mechanism, c, p, begin, end, out);
  };
}

/// `fields`' arrays in `values`, `size` samples each, and where the kernels write them.
Outputs allocate(std::array<std::vector<double>, kAllFields.size()>& values,
                 std::span<const Field> fields, std::size_t size) {
  Outputs out{};
  for (Field f : fields) {
    const auto k = static_cast<std::size_t>(f);
    values[k].resize(size);
    out[k] = values[k].data();
  }
  return out;
}

/// The fields a design of `mechanism`'s family has (the paper's: all but L4 … L6).
std::vector<Field> fieldsOf(const Mechanism& mechanism) {
  std::vector<Field> fields;
  for (Field f : kAllFields)
    if (hasField(mechanism, f)) fields.push_back(f);
  return fields;
}

std::vector<Field> paperFields() {
  std::vector<Field> fields;
  for (Field f : kAllFields)
    if (describe(f).leg <= 3 && f != Field::Reach) fields.push_back(f);  // no working modes
  return fields;
}

SampledPlane samplePlaneBy(const RowKernel& rows, const Plane& plane,
                           std::span<const Field> fields) {
  SampledPlane s{plane, {}};
  const Outputs out = allocate(s.values, fields, plane.size());
  inParallel(plane.vCount(), [&](int begin, int end) { rows(plane, begin, end, out); });
  return s;
}

/// Slices [0, count(2)) of the volume into out[f] + slice · count(0) · count(1), each by
/// rows(plane, rowBegin, rowEnd, outputs).
void sampleSlices(const Volume& volume, const Outputs& out, const RowKernel& rows) {
  const std::size_t perSlice = static_cast<std::size_t>(volume.count(0)) * volume.count(1);
  inParallel(volume.count(2), [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      Outputs slice{};
      for (std::size_t f = 0; f < out.size(); ++f)
        if (out[f]) slice[f] = out[f] + perSlice * k;
      const Plane p = volume.slice(k);
      rows(p, 0, p.vCount(), slice);
    }
  });
}

SampledVolume sampleVolumeBy(const RowKernel& rows, const Volume& volume,
                             std::span<const Field> fields) {
  SampledVolume s{volume, {}};
  sampleSlices(volume, allocate(s.values, fields, volume.size()), rows);
  return s;
}

void sampleVolumeInto(const RowKernel& rows, const Volume& volume, Field field,
                      std::span<double> out) {
  if (out.size() != volume.size()) throw std::invalid_argument("sampleVolume: wrong buffer size");
  Outputs outputs{};
  outputs[static_cast<std::size_t>(field)] = out.data();
  sampleSlices(volume, outputs, rows);
}

}  // namespace

SampledPlane samplePlane(const Manipulator& m, const Parametrisation& c, const Plane& plane) {
  return samplePlaneBy(paperRows(m, c), plane, paperFields());
}

SampledVolume sampleVolume(const Manipulator& m, const Parametrisation& c, const Volume& volume,
                           std::span<const Field> fields) {
  return sampleVolumeBy(paperRows(m, c), volume, fields);
}

void sampleVolume(const Manipulator& m, const Parametrisation& c, const Volume& volume, Field field,
                  std::span<double> out) {
  sampleVolumeInto(paperRows(m, c), volume, field, out);
}

SampledPlane samplePlane(const Mechanism& mechanism, const Parametrisation& c, const Plane& plane) {
  return samplePlaneBy(rowsOf(mechanism, c), plane, fieldsOf(mechanism));
}

SampledPlane samplePlane(const Mechanism& mechanism, const Parametrisation& c, const Plane& plane,
                         std::span<const Field> fields) {
  return samplePlaneBy(rowsOf(mechanism, c), plane, fields);
}

SampledVolume sampleVolume(const Mechanism& mechanism, const Parametrisation& c,
                           const Volume& volume, std::span<const Field> fields) {
  return sampleVolumeBy(rowsOf(mechanism, c), volume, fields);
}

void sampleVolume(const Mechanism& mechanism, const Parametrisation& c, const Volume& volume,
                  Field field, std::span<double> out) {
  sampleVolumeInto(rowsOf(mechanism, c), volume, field, out);
}

}  // namespace loci
