/// @file test_box_jet.cpp
/// @brief BoxJet's bounds (fields/box_jet.hpp) against the functions they bound: sums, products
/// and square roots of quadratics over boxes, their claims at the centre against the exact value
/// and gradient, and their bounds over the box against |f|, |df/dt| and |d²f/dt²| sampled along
/// lines in it (central differences).
#include "fields/box_jet.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

namespace loci {
namespace {

using Vec2d = Eigen::Vector2d;

/// q(y) = a + bᵀ y + ½ yᵀ H y.
struct Quadratic {
  double a;
  Vec2d b;
  Eigen::Matrix2d h;
  double operator()(const Vec2d& y) const { return a + b.dot(y) + 0.5 * y.dot(h * y); }
  Vec2d gradient(const Vec2d& y) const { return b + h * y; }
  /// Its exact BoxJet over the box (centre c, half-widths σ), its value known within `error`.
  BoxJet<2> jet(const Vec2d& c, const Vec2d& sigma, double error) const {
    BoxJet<2> j;
    j.value = (*this)(c) + error;  // the centre's value off by `error`, as a series' may be
    j.valueError = std::abs(error);
    j.slopes = gradient(c).cwiseProduct(sigma);
    double bend = 0;  // |δᵀ H δ| ≤ Σ |H_ab| σ_a σ_b
    for (int a = 0; a < 2; ++a)
      for (int k = 0; k < 2; ++k) bend += std::abs(h(a, k)) * sigma[a] * sigma[k];
    j.bend = bend;
    j.size = std::abs(j.value) + j.valueError + j.slope() + 0.5 * bend;
    j.rate = j.slope() + 2 * bend;
    return j;
  }
};

Quadratic randomQuadratic(std::mt19937& random, double constant) {
  std::uniform_real_distribution<double> unit(-1, 1);
  Quadratic q{constant, Vec2d(unit(random), unit(random)), Eigen::Matrix2d::Zero()};
  q.h << unit(random), unit(random), 0, unit(random);
  q.h(1, 0) = q.h(0, 1);
  return q;
}

// F = √Δ · g + 3 g² − √Δ (Δ, g quadratics; Δ > 0 over the box, down to a little above 0 at its
// nearest): at the centre, F's value and slopes within their errors of the exact ones; over the
// box, |F|, |dF/dt| and |d²F/dt²| along 40 lines each within size, rate and bend. 2000 boxes of
// half-widths 0.01 to 1, their Δ's least from 1e-4 to 1 of its value at the centre.
TEST(BoxJet, SumsProductsAndSquareRootsBoundTheirFunctions) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(-1, 1), fraction(0, 1);
  int boxes = 0, nearZero = 0;
  double tightest = 1e300;  // the least of bend over the largest |d²F/dt²| sampled
  for (int trial = 0; trial < 20000 && boxes < 2000; ++trial) {
    const Quadratic delta = randomQuadratic(random, 0), g = randomQuadratic(random, unit(random));
    const Vec2d c(unit(random), unit(random));
    const Vec2d sigma =
        Vec2d(fraction(random), fraction(random)) * std::pow(10.0, -2 * fraction(random));
    const double error = 1e-12 * unit(random);
    BoxJet<2> d = delta.jet(c, sigma, 0);
    // Δ's constant so that its least over the box is a given fraction of its centre's value.
    const double wanted = std::pow(10.0, -4 * fraction(random));
    const double spread = d.slope() + 0.5 * d.bend;  // value − lowest
    Quadratic shifted = delta;
    shifted.a += spread / (1 - wanted) - delta(c);  // value = spread / (1 − wanted)
    d = shifted.jet(c, sigma, error);
    const double least = d.lowest();
    if (!(least > 0)) continue;
    ++boxes;
    nearZero += least < 1e-2 * d.value;
    const BoxJet<2> root = squareRoot(d, least);
    const BoxJet<2> gj = g.jet(c, sigma, error);
    const BoxJet<2> f = root * gj + 3.0 * (gj * gj) + (-1.0) * root;
    const auto exact = [&](const Vec2d& y) {
      const double r = std::sqrt(shifted(y)), v = g(y);
      return r * v + 3 * v * v - r;
    };
    // At the centre: value and slopes (in half-widths) within their errors.
    const double h = 1e-6;
    Vec2d slopes;
    for (int a = 0; a < 2; ++a) {
      const Vec2d e = Vec2d::Unit(a) * h;
      slopes[a] = (exact(c + e) - exact(c - e)) / (2 * h) * sigma[a];
    }
    EXPECT_LE(std::abs(f.value - exact(c)), f.valueError + 1e-12);
    EXPECT_LE(std::abs(f.slope() - slopes.cwiseAbs().sum()),
              f.slopeError + 1e-6 * f.slope() + 1e-9);
    // Over the box: along lines x + t δ, |δ_a| ≤ σ_a, at t = 0 within the box.
    double largestBend = 0;
    for (int line = 0; line < 40; ++line) {
      const Vec2d x = c + Vec2d(unit(random), unit(random)).cwiseProduct(sigma);
      const Vec2d direction = Vec2d(unit(random), unit(random)).cwiseProduct(sigma);
      const double step = 1e-4;
      const Vec2d before = x - step * direction, after = x + step * direction;
      if (((before - c).cwiseAbs().array() > sigma.array()).any() ||
          ((after - c).cwiseAbs().array() > sigma.array()).any())
        continue;
      const double at = exact(x), up = exact(after), down = exact(before);
      const double rate = (up - down) / (2 * step);
      const double bend = (up - 2 * at + down) / (step * step);
      EXPECT_LE(std::abs(at), f.size * (1 + 1e-9));
      EXPECT_LE(std::abs(rate), f.rate * (1 + 1e-6) + 1e-9);
      EXPECT_LE(std::abs(bend), f.bend * (1 + 1e-3) + 1e-6) << "least/value " << least / d.value;
      largestBend = std::max(largestBend, std::abs(bend));
    }
    if (largestBend > 1e-3) tightest = std::min(tightest, f.bend / largestBend);
  }
  EXPECT_EQ(boxes, 2000);
  EXPECT_GT(nearZero, 200);
  EXPECT_GE(tightest, 1);
  EXPECT_LT(tightest, 1.5);  // the bounds are not loose everywhere
}

// Intervals: a product's range holds every product of their points.
TEST(BoxJet, IntervalProductsHoldTheirPoints) {
  std::mt19937 random(8);
  std::uniform_real_distribution<double> unit(-2, 2), fraction(0, 1);
  for (int trial = 0; trial < 1000; ++trial) {
    const double a0 = unit(random), a1 = a0 + fraction(random), b0 = unit(random),
                 b1 = b0 + fraction(random);
    const Interval p = Interval{a0, a1} * Interval{b0, b1}, s = Interval{a0, a1} + Interval{b0, b1};
    for (int k = 0; k < 20; ++k) {
      const double x = a0 + (a1 - a0) * fraction(random), y = b0 + (b1 - b0) * fraction(random);
      EXPECT_GE(x * y, p.low - 1e-15);
      EXPECT_LE(x * y, p.high + 1e-15);
      EXPECT_GE(x + y, s.low - 1e-15);
      EXPECT_LE(x + y, s.high + 1e-15);
    }
  }
}

}  // namespace
}  // namespace loci
