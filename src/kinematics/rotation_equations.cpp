/// @file rotation_equations.cpp
#include "kinematics/rotation_equations.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

#include "kinematics/rotation.hpp"

namespace loci {
namespace {

/// The monomials x^a y^b z^c of degree ≤ 4, by degree: index(a, b, c) is a row of the null
/// space and a column of the Macaulay matrix.
struct Monomials {
  static constexpr int kCount = 35;  // C(4 + 3, 3)
  std::array<std::array<int, 3>, kCount> exponents{};
  std::array<int, 125> indices{};
  std::array<int, 4> countUpToDegree{};  // monomials of degree ≤ d: 1, 4, 10, 20 (35 for 4)

  Monomials() {
    indices.fill(-1);
    int n = 0;
    for (int degree = 0; degree <= 4; ++degree) {
      for (int a = degree; a >= 0; --a)
        for (int b = degree - a; b >= 0; --b) {
          exponents[n] = {a, b, degree - a - b};
          indices[(a * 5 + b) * 5 + degree - a - b] = n++;
        }
      if (degree < 4) countUpToDegree[degree] = n;
    }
  }
  int index(int a, int b, int c) const { return indices[(a * 5 + b) * 5 + c]; }
  int index(const std::array<int, 3>& e) const { return index(e[0], e[1], e[2]); }
};

const Monomials& monomials() {
  static const Monomials m;
  return m;
}

/// M with Aᵀ R(q) B = qᵀ M q for q = (w, x, y, z) and R(q) = (w² − |v|²) I + 2 v vᵀ + 2 w [v]×
/// (v = (x, y, z)): Aᵀ R B = (w² − |v|²) A·B + 2 (A·v)(B·v) + 2 w v·(B × A).
Eigen::Matrix4d quadraticForm(const Vec3& a, const Vec3& b) {
  Eigen::Matrix4d m;
  m(0, 0) = a.dot(b);
  m.block<3, 1>(1, 0) = b.cross(a);
  m.block<1, 3>(0, 1) = b.cross(a).transpose();
  m.block<3, 3>(1, 1) = a * b.transpose() + b * a.transpose() - a.dot(b) * Mat3::Identity();
  return m;
}

Mat3 rotationOf(const Eigen::Vector4d& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

/// The solutions for one turn P of the platform frame (R = R' P, b' = P b), or nothing when the
/// chart fails for this P: a solution at or near its blind spot, or a degenerate system.
std::optional<std::vector<Mat3>> solveInChart(const std::array<RotationEquation, 3>& equations,
                                              const Mat3& turn) {
  const Monomials& mono = monomials();
  // The three quadrics in the chart w = 1: f_i(x, y, z) = (1, v)ᵀ (M_i − c_i I) (1, v).
  Eigen::Matrix<double, 30, Monomials::kCount> macaulay = decltype(macaulay)::Zero();
  for (int i = 0; i < 3; ++i) {
    const Vec3& a = equations[i].a;
    const Vec3 b = turn * equations[i].b;
    const Eigen::Matrix4d q = quadraticForm(a, b) - equations[i].c * Eigen::Matrix4d::Identity();
    // Its terms: (exponents, coefficient), by the entries of the symmetric q.
    std::array<std::pair<std::array<int, 3>, double>, 10> terms{{
        {{0, 0, 0}, q(0, 0)},
        {{1, 0, 0}, 2 * q(0, 1)},
        {{0, 1, 0}, 2 * q(0, 2)},
        {{0, 0, 1}, 2 * q(0, 3)},
        {{2, 0, 0}, q(1, 1)},
        {{0, 2, 0}, q(2, 2)},
        {{0, 0, 2}, q(3, 3)},
        {{1, 1, 0}, 2 * q(1, 2)},
        {{1, 0, 1}, 2 * q(1, 3)},
        {{0, 1, 1}, 2 * q(2, 3)},
    }};
    double largest = 0;
    for (const auto& term : terms) largest = std::max(largest, std::abs(term.second));
    if (!(largest > 0)) return std::nullopt;
    // Rows f_i · x^a y^b z^c for every monomial of degree ≤ 2.
    for (int r = 0; r < mono.countUpToDegree[2]; ++r)
      for (const auto& [e, coefficient] : terms) {
        const std::array<int, 3>& s = mono.exponents[r];
        macaulay(10 * i + r, mono.index(e[0] + s[0], e[1] + s[1], e[2] + s[2])) +=
            coefficient / largest;
      }
  }

  // Its null space: eight columns (the three quadrics' syzygies take the rank to 27 whenever the
  // solutions are isolated points), one per solution's monomials when they are finite and
  // simple; a solution at the chart's blind spot or a multiple one shows in the basis's
  // conditioning and in the solutions' values below, and another turn is tried.
  Eigen::ColPivHouseholderQR<Eigen::Matrix<double, Monomials::kCount, 30>> qr(macaulay.transpose());
  qr.setThreshold(1e-10);
  if (Monomials::kCount - qr.rank() != 8) return std::nullopt;
  const Eigen::Matrix<double, Monomials::kCount, Monomials::kCount> q = qr.householderQ();
  const Eigen::Matrix<double, Monomials::kCount, 8> null = q.rightCols<8>();

  // Eight monomials of degree ≤ 3 whose rows are the best conditioned basis.
  Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 8, 20>> pick(null.topRows<20>().transpose());
  std::array<int, 8> basis;
  for (int k = 0; k < 8; ++k) basis[k] = pick.colsPermutation().indices()[k];
  Eigen::Matrix<double, 8, 8> nb, nh;
  // Multiplication by a generic linear form h = 0.61 x − 0.73 y + 0.31 z.
  const std::array<double, 3> h{0.61, -0.73, 0.31};
  for (int k = 0; k < 8; ++k) {
    nb.row(k) = null.row(basis[k]);
    nh.row(k).setZero();
    for (int a = 0; a < 3; ++a) {
      std::array<int, 3> e = mono.exponents[basis[k]];
      ++e[a];
      nh.row(k) += h[a] * null.row(mono.index(e));
    }
  }
  const Eigen::FullPivLU<Eigen::Matrix<double, 8, 8>> lu(nb);
  if (!lu.isInvertible() || lu.rcond() < 1e-10) return std::nullopt;  // another turn
  const Eigen::Matrix<double, 8, 8> inverse = lu.inverse();
  const Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>> eigen(nh * inverse);
  if (eigen.info() != Eigen::Success) return std::nullopt;
  // Each eigenvector, carried back to every monomial: the solution's values (up to a factor).
  const Eigen::Matrix<std::complex<double>, Monomials::kCount, 8> values =
      null.cast<std::complex<double>>() * inverse.cast<std::complex<double>>() *
      eigen.eigenvectors();

  std::vector<Mat3> solutions;
  for (int k = 0; k < 8; ++k) {
    const std::complex<double> one = values(mono.index(0, 0, 0), k);
    if (!(std::abs(one) > 1e-8 * values.col(k).cwiseAbs().maxCoeff()))
      return std::nullopt;  // a solution near the chart's blind spot: another turn
    Eigen::Vector4d quaternion(1, 0, 0, 0);
    double imaginary = 0;
    for (int a = 0; a < 3; ++a) {
      std::array<int, 3> e{0, 0, 0};
      e[a] = 1;
      const std::complex<double> v = values(mono.index(e), k) / one;
      quaternion[1 + a] = v.real();
      imaginary = std::max(imaginary, std::abs(v.imag()));
    }
    // Complex solutions come in conjugate pairs; a real one has a (nearly) real value, its
    // error growing with the conditioning. Every one nearly real is polished, and polishing
    // shows which are real (the others do not solve the equations).
    if (imaginary > 1e-2 * (1 + quaternion.tail<3>().norm())) continue;
    solutions.push_back(rotationOf(quaternion) * turn);
  }
  return solutions;
}

}  // namespace

std::optional<std::vector<Mat3>> rotationsSolving(
    const std::array<RotationEquation, 3>& equations) {
  // Generic turns of the platform frame, fixed (so results are reproducible): the first that
  // leaves every solution clear of the chart's blind spot is used.
  static const std::array<Mat3, 4> kTurns{
      rotationExp(Vec3(0.3, -0.5, 0.81).normalized() * 0.9375),
      rotationExp(Vec3(-0.7, 0.2, 0.6).normalized() * 2.1),
      rotationExp(Vec3(0.1, 0.9, -0.4).normalized() * 1.3),
      rotationExp(Vec3(0.8, 0.5, 0.3).normalized() * 2.7),
  };
  for (const Mat3& turn : kTurns)
    if (std::optional<std::vector<Mat3>> candidates = solveInChart(equations, turn))
      return candidates;
  return std::nullopt;
}

double polishRotation(const RotationResidual& residual, Mat3& r) {
  double worst = residual.g(r).cwiseAbs().maxCoeff();
  for (int k = 0; k < 60 && worst > 0; ++k) {
    const Vec3 g = residual.g(r);
    const Mat3 j = residual.jacobian(r);
    const Mat3 normal = j.transpose() * j + 1e-14 * j.squaredNorm() * Mat3::Identity();
    Vec3 step = -normal.ldlt().solve(j.transpose() * g);
    bool progress = false;
    for (int halving = 0; halving < 8 && !progress; ++halving, step *= 0.5) {
      const Mat3 next = rotationExp(step) * r;
      const double nextWorst = residual.g(next).cwiseAbs().maxCoeff();
      if (nextWorst < worst) {
        r = next;
        worst = nextWorst;
        progress = true;
      }
    }
    if (!progress) break;  // at rounding
  }
  return worst;
}

}  // namespace loci
