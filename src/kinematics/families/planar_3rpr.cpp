/// @file planar_3rpr.cpp
#include "kinematics/families/planar_3rpr.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <unsupported/Eigen/Polynomials>

#include "kinematics/families/prismatic_legs.hpp"

namespace loci {
namespace {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

Mat3 turnAboutZ(double phiRad) {
  const double c = std::cos(phiRad), s = std::sin(phiRad);
  Mat3 r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

/// u_i(φ) = R(φ) b_i − a_i in the plane (mm).
Vec2 legOffset(const Planar3RprDesign& d, int i, double phiRad) {
  const Vec3 u = turnAboutZ(phiRad) * d.platform[i] - d.base[i];
  return Vec2(u[0], u[1]);
}

/// For a fixed φ: |p + u_i|² = L_i², less the first, is linear in p, M p = r with rows
/// 2 (u_i − u_1)ᵀ and r_i = L_i² − L_1² − |u_i|² + |u_1|² (i = 2, 3). Substituted into the
/// first, with p = adj(M) r / Δ, Δ = det M: F(φ) = |adj(M) r + Δ u_1|² − L_1² Δ², a
/// trigonometric polynomial of degree at most 4: M, r and u_1 are of degree 1 in cos φ, sin φ,
/// and Δ too (det(R β_2, R β_3) does not depend on φ). (Its fourth harmonic cancels as well:
/// degree 3, the classical degree 6 in tan(φ/2); loci does not rely on that.)
struct Elimination {
  Mat2 m;
  Vec2 r;
  Vec2 u1;
  double f;
};

Elimination eliminate(const Planar3RprDesign& d, const Vec3& squared, double phiRad) {
  Elimination e;
  e.u1 = legOffset(d, 0, phiRad);
  for (int i = 1; i < 3; ++i) {
    const Vec2 u = legOffset(d, i, phiRad);
    e.m.row(i - 1) = 2 * (u - e.u1).transpose();
    e.r[i - 1] = squared[i] - squared[0] - u.squaredNorm() + e.u1.squaredNorm();
  }
  Mat2 adjugate;
  adjugate << e.m(1, 1), -e.m(0, 1), -e.m(1, 0), e.m(0, 0);
  const double delta = e.m.determinant();
  e.f = (adjugate * e.r + delta * e.u1).squaredNorm() - squared[0] * delta * delta;
  return e;
}

/// F's Fourier coefficients (degree ≤ 4) from 16 samples, exact; `scale`, the largest of the
/// terms F is the difference of over the samples, against which F ≡ 0 is judged.
struct Fourier {
  std::array<double, 5> a{}, b{};
  double scale = 0;
};

/// The coefficients (constant first) of P(t) = (1 + t²)⁴ F(2 atan t): cos kφ (1 + t²)⁴ and
/// sin kφ (1 + t²)⁴ are the real and imaginary parts of (1 + it)^{4+k} (1 − it)^{4−k}, since
/// e^{iφ} = (1 + it) / (1 − it). (F of degree 3 leaves P the factor 1 + t²: roots ±i, which are
/// not real, so they are never candidates.)
Eigen::VectorXd halfAnglePolynomial(const Fourier& f) {
  constexpr int kDegree = 4;
  const auto& a = f.a;
  const auto& b = f.b;
  using Complex = std::complex<double>;
  Eigen::VectorXd p = Eigen::VectorXd::Zero(2 * kDegree + 1);
  for (int k = 0; k <= kDegree; ++k) {
    std::vector<Complex> product{1.0};
    const auto times = [&](Complex c1) {  // product *= (1 + c1 t)
      std::vector<Complex> next(product.size() + 1, 0.0);
      for (std::size_t j = 0; j < product.size(); ++j) {
        next[j] += product[j];
        next[j + 1] += c1 * product[j];
      }
      product = next;
    };
    for (int j = 0; j < kDegree + k; ++j) times(Complex(0, 1));
    for (int j = 0; j < kDegree - k; ++j) times(Complex(0, -1));
    for (std::size_t j = 0; j < product.size(); ++j)
      p[static_cast<Eigen::Index>(j)] += a[k] * product[j].real() + b[k] * product[j].imag();
  }
  return p;
}

Fourier fourierOf(const Planar3RprDesign& d, const Vec3& squared) {
  constexpr int kDegree = 4, kSamples = 16;
  Fourier out;
  for (int n = 0; n < kSamples; ++n) {
    const double phi = 2 * std::numbers::pi * n / kSamples;
    const Elimination e = eliminate(d, squared, phi);
    Mat2 adjugate;
    adjugate << e.m(1, 1), -e.m(0, 1), -e.m(1, 0), e.m(0, 0);
    const double delta = e.m.determinant();
    out.scale = std::max({out.scale, (adjugate * e.r).squaredNorm(), (delta * e.u1).squaredNorm(),
                          squared[0] * delta * delta});
    for (int k = 0; k <= kDegree; ++k) {
      out.a[k] += e.f * std::cos(k * phi) * (k == 0 ? 1.0 : 2.0) / kSamples;
      out.b[k] += e.f * std::sin(k * phi) * 2.0 / kSamples;
    }
  }
  return out;
}

/// The angles of P's roots that are real or nearly so (complete: every real root is among
/// them), and φ = 180° (t = ∞), which P cannot show when its leading coefficient vanishes.
std::vector<double> candidateAngles(const Eigen::VectorXd& polynomial) {
  std::vector<double> angles{std::numbers::pi};
  Eigen::Index degree = polynomial.size() - 1;
  const double largest = polynomial.cwiseAbs().maxCoeff();
  if (!(largest > 0)) return angles;
  while (degree > 0 && std::abs(polynomial[degree]) <= 1e-14 * largest) --degree;
  if (degree == 0) return angles;
  Eigen::PolynomialSolver<double, Eigen::Dynamic> solver;
  solver.compute(polynomial.head(degree + 1).eval());
  for (const std::complex<double>& t : solver.roots())
    if (std::abs(t.imag()) <= 1e-3 * (1 + std::abs(t))) angles.push_back(2 * std::atan(t.real()));
  return angles;
}

/// The three legs' equations |p + u_i|² − L_i² at (x, y, φ), and their Jacobian, D_ω's rows.
struct Residual {
  Vec3 g;
  Mat3 jacobian;
};

Residual residualAt(const Planar3RprDesign& d, const Vec3& squared, const Vec3& pose) {
  const Pose at{Vec3(pose[0], pose[1], 0), turnAboutZ(pose[2])};
  const PoseKinematics k = prismaticKinematics(at, d.base, d.platform, true);
  Residual r;
  for (int i = 0; i < 3; ++i) r.g[i] = k.actuators[i] * k.actuators[i] - squared[i];
  r.jacobian = k.dOmega;
  return r;
}

/// Newton's method on the three equations from `start` (x, y in mm, φ in radians); the least-
/// squares step where the Jacobian is singular (two modes meeting).
Vec3 polish(const Planar3RprDesign& d, const Vec3& squared, Vec3 pose) {
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Residual r = residualAt(d, squared, pose);
    const Vec3 step = r.jacobian.jacobiSvd(Eigen::ComputeFullU | Eigen::ComputeFullV).solve(r.g);
    pose -= step;
    if (step.norm() <= 1e-15 * (1 + pose.head<2>().norm())) break;
  }
  return pose;
}

/// The circles |p + u_1| = L_1 and |p + u_2| = L_2 meet at (up to) two points p.
std::vector<Vec2> circlesMeet(const Vec2& c1, double r1, const Vec2& c2, double r2) {
  const Vec2 between = c2 - c1;
  const double distance = between.norm();
  if (!(distance > 0)) return {};
  const double along = (r1 * r1 - r2 * r2 + distance * distance) / (2 * distance);
  const double across2 = r1 * r1 - along * along;
  if (across2 < 0) return {c1 + along * between / distance};
  const Vec2 unit = between / distance, normal(-unit[1], unit[0]);
  const double across = std::sqrt(across2);
  return {c1 + along * unit + across * normal, c1 + along * unit - across * normal};
}

double wrapToHalfOpen(double phiDeg) {
  double wrapped = std::remainder(phiDeg, 360.0);  // [−180, 180]
  if (wrapped <= -180.0) wrapped += 360.0;
  return wrapped == 0 ? 0.0 : wrapped;  // never −0
}

double designScale(const Planar3RprDesign& d) {
  double scale = 0;
  for (int i = 0; i < 3; ++i) scale = std::max({scale, d.base[i].norm(), d.platform[i].norm()});
  return scale;
}

class Planar3Rpr final : public Mechanism {
 public:
  explicit Planar3Rpr(const Planar3RprDesign& d) : d_(d) {}

  std::string_view family() const override { return "planar-3rpr"; }
  int dof() const override { return 3; }
  std::vector<Quantity> coordinates(const Parametrisation&) const override {
    return {{"x", "x", Unit::Millimetre}, {"y", "y", Unit::Millimetre}, {"phi", "φ", Unit::Degree}};
  }
  std::vector<Quantity> actuators() const override {
    return {{"L1", "L_{1}", Unit::Millimetre},
            {"L2", "L_{2}", Unit::Millimetre},
            {"L3", "L_{3}", Unit::Millimetre}};
  }
  Capabilities capabilities() const override { return {true, true, true}; }

  // t = (ẋ, ẏ, ω_z) and ċ = (ẋ, ẏ, φ̇): E is the identity.
  PoseAndRates poseOf(const Parametrisation&, const PoseVector& q) const override {
    return {{Vec3(q[0], q[1], 0), turnAboutZ(radians(q[2]))}, SquareMatrix::Identity(3, 3)};
  }
  PoseKinematics kinematics(const Pose& pose) const override {
    return prismaticKinematics(pose, d_.base, d_.platform, true);
  }
  double normalisedDetDOmega(const Pose& pose) const override {
    return hadamardRatio(kinematics(pose).dOmega, 2, d_.characteristicLength);
  }
  double characteristicLength() const override { return d_.characteristicLength; }
  int positionColumns() const override { return 2; }
  SquareMatrix dOmegaRate(const Pose& pose, const PoseVector& twist) const override {
    return prismaticDOmegaRate(pose, d_.base, d_.platform, true, twist);
  }
  RowBounds dOmegaRowBounds(const MotionBound& motion, const SquareMatrix& p) const override {
    return prismaticRowBounds(d_.base, d_.platform, 2, motion, p);
  }
  // The rows are affine in p: in the first two columns p is the same in every row (a rank-one term,
  // degree 1 at most in det), in the third, with the moments taken about the base points, (a_i ×
  // p)_z: degree 2, a conic (docs/MATHEMATICS.md).
  int positionDegree() const override { return 2; }
  // Rows (s_i, (c_i × s_i)_z), c_i = R b_i: each affine in R.
  int rotationDegree() const override { return 3; }
  // Rows in mm, mm and mm² (2 s_x, 2 s_y, 2 c × s); C = diag(2 L_i).
  std::string_view detDOmegaUnit() const override { return "mm⁴"; }
  std::string_view detCUnit() const override { return "mm³"; }
  DesignInput design() const override {
    return prismaticDesignInput(d_.base, d_.platform, d_.characteristicLength);
  }
  void evaluateRow(const Parametrisation& c, const PoseVector& first, int axis,
                   std::span<const double> values, const PoseBatchOutputs& out) const override {
    // R = Rz(φ): the row's turning factor alone.
    const RowRotation turning{Mat3::Identity(), Axis::Z, Mat3::Identity()};
    prismaticRow(
        d_.base, d_.platform, 2, d_.characteristicLength, first, axis, values, out,
        [&](const PoseVector& q) { return Planar3Rpr::poseOf(c, q); }, turning);
  }
  std::optional<std::string> architecturalSingularity() const override {
    // det D_ω at a spread of poses about the platform's place over the base.
    Vec3 centre = Vec3::Zero();
    for (int i = 0; i < 3; ++i) centre += (d_.base[i] - d_.platform[i]) / 3;
    const double l = d_.characteristicLength;
    double largest = 0;
    for (int k = 0; k < 64; ++k) {
      const Vec3 p = centre + l * Vec3(std::sin(1.3 * k), std::cos(0.7 * k + 1), 0);
      largest = std::max(largest, std::abs(normalisedDetDOmega({p, turnAboutZ(0.37 * k + 0.1)})));
    }
    if (largest > 1e-12) return std::nullopt;
    return "det D_omega is zero at every pose tried: the design is architecturally singular";
  }
  std::vector<PoseVector> assemblyModes(const Parametrisation&,
                                        const PoseVector& lengths) const override {
    std::vector<PoseVector> modes;
    for (const Vec3& m : planar3RprAssemblyModes(d_, Vec3(lengths[0], lengths[1], lengths[2])))
      modes.push_back(m);
    return modes;
  }

 private:
  Planar3RprDesign d_;
};

Planar3RprDesign designOf(const DesignInput& input) {
  Planar3RprDesign d{};
  legPointsOf(input, d.base, d.platform, 2);
  d.characteristicLength = characteristicLengthOf(input, d.platform);
  return d;
}

}  // namespace

std::vector<Vec3> planar3RprAssemblyModes(const Planar3RprDesign& d, const Vec3& lengths) {
  const Vec3 squared = lengths.cwiseProduct(lengths);
  const double scale = designScale(d) + lengths.maxCoeff();
  const double tolerance = std::max(1e-9, 1e-13 * scale);
  std::vector<Vec3> starts;  // (x, y, φ in radians)
  const Fourier f = fourierOf(d, squared);
  double largest = 0;
  for (int k = 0; k < 5; ++k) largest = std::max({largest, std::abs(f.a[k]), std::abs(f.b[k])});
  if (largest <= 1e-12 * f.scale)
    throw std::runtime_error(
        "these lengths leave the platform a continuum of poses (the design or the lengths are "
        "singular at every turn): it has no isolated assembly modes");
  for (const double phi : candidateAngles(halfAnglePolynomial(f))) {
    const Elimination e = eliminate(d, squared, phi);
    const double delta = e.m.determinant();
    if (std::abs(delta) > 1e-9 * e.m.squaredNorm()) {
      Mat2 adjugate;
      adjugate << e.m(1, 1), -e.m(0, 1), -e.m(1, 0), e.m(0, 0);
      const Vec2 p = adjugate * e.r / delta;
      starts.emplace_back(p[0], p[1], phi);
    } else {  // the differences do not fix p: where leg 1's circle meets another's (the one
              // whose centre is the farther from its centre: concentric circles do not meet)
      const Vec2 u2 = legOffset(d, 1, phi), u3 = legOffset(d, 2, phi);
      const bool second = (u2 - e.u1).norm() >= (u3 - e.u1).norm();
      for (const Vec2& p :
           circlesMeet(-e.u1, lengths[0], second ? -u2 : -u3, lengths[second ? 1 : 2]))
        starts.emplace_back(p[0], p[1], phi);
    }
  }
  std::vector<Vec3> modes;  // (x, y, φ in degrees)
  for (const Vec3& start : starts) {
    const Vec3 pose = polish(d, squared, start);
    const Pose at{Vec3(pose[0], pose[1], 0), turnAboutZ(pose[2])};
    const PoseVector reached = prismaticKinematics(at, d.base, d.platform, true).actuators;
    if (!((reached - PoseVector(lengths)).cwiseAbs().maxCoeff() <= tolerance)) continue;
    const Vec3 mode(pose[0] == 0 ? 0.0 : pose[0], pose[1] == 0 ? 0.0 : pose[1],
                    wrapToHalfOpen(degrees(pose[2])));
    const bool known = std::any_of(modes.begin(), modes.end(), [&](const Vec3& m) {
      return (m.head<2>() - mode.head<2>()).norm() <= 1e-6 * (1 + scale) &&
             std::abs(wrapToHalfOpen(m[2] - mode[2])) <= 1e-6;
    });
    if (!known) modes.push_back(mode);
  }
  std::sort(modes.begin(), modes.end(), [](const Vec3& a, const Vec3& b) {
    if (std::abs(a[2]) != std::abs(b[2])) return std::abs(a[2]) < std::abs(b[2]);
    return a[2] != b[2] ? a[2] < b[2] : (a[0] != b[0] ? a[0] < b[0] : a[1] < b[1]);
  });
  return modes;
}

std::unique_ptr<Mechanism> makePlanar3Rpr(const Planar3RprDesign& design) {
  return std::make_unique<Planar3Rpr>(design);
}

MechanismFamily planar3RprFamily() {
  return {"planar-3rpr",
          "a platform in the plane held by three legs of variable length on revolute joints "
          "at a_i (base) and b_i (platform); its pose (x, y, phi)",
          {{"base", 3, 2, true, "a_1, a_2, a_3 in the base frame (mm)", "mm", {}},
           {"platform", 3, 2, true, "b_1, b_2, b_3 in the platform frame (mm)", "mm", {}},
           characteristicLengthKey()},
          {true, true, true},
          nullptr,
          [](const DesignInput& input) { return makePlanar3Rpr(designOf(input)); }};
}

}  // namespace loci
