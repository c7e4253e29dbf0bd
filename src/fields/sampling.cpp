/// @file sampling.cpp
#include "fields/sampling.hpp"

#include <cmath>
#include <stdexcept>
#include <thread>

#include "kinematics/inverse_position.hpp"
#include "kinematics/rotation.hpp"

namespace loci {
namespace {

/// Which fields a kernel writes, and where: out[f] is null for a field not wanted.
using Outputs = std::array<double*, kAllFields.size()>;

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
  const SingleAngleFactors f = singleAngleFactors(c);
  if (!f.ok) {  // general conventions: the per-pose functions
    for (int j = rowBegin; j < rowEnd; ++j)
      for (int i = 0; i < nu; ++i) {
        const auto all = evaluateAllFields(m, c, plane.angles(plane.u(i), plane.v(j)));
        for (std::size_t field = 0; field < all.size(); ++field)
          if (out[field]) out[field][static_cast<std::size_t>(j) * nu + i] = all[field];
      }
    return;
  }
  int p = 0;  // the factor that turns with u
  while (f.angle[p] != plane.uAxis()) ++p;
  const bool wantLengths = out[static_cast<int>(Field::L1)] || out[static_cast<int>(Field::L2)] ||
                           out[static_cast<int>(Field::L3)];
  const TrigTable u(nu, plane.uRange[0], plane.uSpacing());
  const double fc = std::cos(radians(plane.fixedDeg)), fs = std::sin(radians(plane.fixedDeg));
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
        factor[k] = f.angle[k] == plane.fixedAxis ? basicRotation(f.axis[k], fc, fs)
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
      const double detDOmega = r0.dot(r1.cross(r2));  // det D_ω by its rows
      Vec3 lengths = Vec3::Zero();
      if (wantLengths)
        for (int leg = 0; leg < 3; ++leg)
          lengths[leg] = (legs[leg].at(cu, su) - m.base[leg]).norm();
      const double e = p == 1 ? detE(middle.at(cu, su)) : rowDetE;
      const std::size_t at = static_cast<std::size_t>(j) * nu + i;
      const auto put = [&](Field field, double value) {
        if (double* q = out[static_cast<int>(field)]) q[at] = value;
      };
      put(Field::DetD, e * detDOmega);
      put(Field::DetDOmega, detDOmega);
      put(Field::DetE, e);
      if (wantLengths) {
        put(Field::L1, lengths[0]);
        put(Field::L2, lengths[1]);
        put(Field::L3, lengths[2]);
      }
    }
  }
}

/// Runs work(begin, end) over [0, count) split into one contiguous block per thread.
template <typename Work>
void inParallel(int count, Work work) {
  const int threads = std::min(samplingThreads(), std::max(1, count));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(work, count * t / threads, count * (t + 1) / threads);
  work(0, count / threads);
  for (std::thread& th : pool) th.join();
}

}  // namespace

int samplingThreads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(std::min(n, 64u));
}

SampledPlane samplePlane(const Manipulator& m, const Parametrisation& c, const Plane& plane) {
  SampledPlane s{plane, {}};
  Outputs out{};
  for (std::size_t f = 0; f < s.values.size(); ++f) {
    s.values[f].resize(plane.size());
    out[f] = s.values[f].data();
  }
  inParallel(plane.vCount(), [&](int begin, int end) { sampleRows(m, c, plane, begin, end, out); });
  return s;
}

int cubeSide(double stepDeg) {
  Plane slice;
  slice.stepDeg = stepDeg;
  return slice.uCount();
}

void sampleDetDCube(const Manipulator& m, const Parametrisation& c, double stepDeg,
                    std::span<double> out) {
  const int n = cubeSide(stepDeg);
  const std::size_t perSlice = static_cast<std::size_t>(n) * n;
  if (out.size() != perSlice * n) throw std::invalid_argument("sampleDetDCube: wrong buffer size");
  // Slice k is the plane θ3 = k·spacing (u = θ1, v = θ2), a contiguous block of the result.
  inParallel(n, [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      Plane p;
      p.fixedAxis = 2;
      p.stepDeg = stepDeg;
      p.fixedDeg = p.u(k);
      Outputs slice{};
      slice[static_cast<int>(Field::DetD)] = out.data() + perSlice * k;
      sampleRows(m, c, p, 0, p.vCount(), slice);
    }
  });
}

std::vector<double> sampleDetDCube(const Manipulator& m, const Parametrisation& c, double stepDeg) {
  const std::size_t n = static_cast<std::size_t>(cubeSide(stepDeg));
  std::vector<double> values(n * n * n);
  sampleDetDCube(m, c, stepDeg, values);
  return values;
}

}  // namespace loci
