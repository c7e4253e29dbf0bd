/// @file box_jet.hpp
/// @brief Bounds on a function over a box of coordinates, as the certificates' three tests need
/// them (touch_certificate.hpp), and their sums, products and square roots: how det D_ω is
/// bounded through its legs' square roots (the spherical 3-RRR's, touch_certificate.cpp).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "fields/touch_certificate.hpp"

namespace loci {

/// A function over a box of D coordinates, as the three tests need it: at the box's centre its
/// value and its slopes ∂f/∂y_a σ_a (their magnitudes sum to g), each within an error, and bounds
/// over the box on |f|, |df/dt| and |d²f/dt²| along every line q(t) = x + t δ with x in the box
/// and |δ_a| ≤ σ_a (σ the half-widths). Sums, products and square roots of such bounds are such
/// bounds (Leibniz's rule on each), which bound det D_ω by its legs' square roots.
template <int D>
struct BoxJet {
  double value = 0, valueError = 0;
  Eigen::Matrix<double, D, 1> slopes = Eigen::Matrix<double, D, 1>::Zero();
  double slopeError = 0;  ///< on Σ_a |slopes_a|
  double size = 0, rate = 0, bend = 0;

  double slope() const { return slopes.cwiseAbs().sum(); }
  /// Bounds on f over the box: f(x) = f(c) + ∇f(c)·(x − c) + ½ (x − c)ᵀ H (x − c).
  double lowest() const { return value - valueError - slope() - slopeError - 0.5 * bend; }
  double highest() const { return value + valueError + slope() + slopeError + 0.5 * bend; }
  /// A lower bound on |f| over the box (≤ 0 where f may be zero there).
  double leastMagnitude() const {
    return std::abs(value) - valueError - slope() - slopeError - 0.5 * bend;
  }
};

template <int D>
inline BoxJet<D> operator+(const BoxJet<D>& f, const BoxJet<D>& g) {
  return {f.value + g.value,   f.valueError + g.valueError,
          f.slopes + g.slopes, f.slopeError + g.slopeError,
          f.size + g.size,     f.rate + g.rate,
          f.bend + g.bend};
}

template <int D>
BoxJet<D> operator*(double k, const BoxJet<D>& f) {
  const double a = std::abs(k);
  return {k * f.value, a * f.valueError, k * f.slopes, a * f.slopeError,
          a * f.size,  a * f.rate,       a * f.bend};
}

/// (f g)' = f' g + f g', (f g)'' = f'' g + 2 f' g' + f g''; the errors of the centre's value and
/// slopes as products of intervals.
template <int D>
BoxJet<D> operator*(const BoxJet<D>& f, const BoxJet<D>& g) {
  BoxJet<D> j;
  j.value = f.value * g.value;
  j.valueError = std::abs(f.value) * g.valueError + std::abs(g.value) * f.valueError +
                 f.valueError * g.valueError;
  j.slopes = f.value * g.slopes + g.value * f.slopes;
  j.slopeError = f.valueError * (g.slope() + g.slopeError) + std::abs(f.value) * g.slopeError +
                 g.valueError * (f.slope() + f.slopeError) + std::abs(g.value) * f.slopeError;
  j.size = f.size * g.size;
  j.rate = f.rate * g.size + f.size * g.rate;
  j.bend = f.bend * g.size + 2 * f.rate * g.rate + f.size * g.bend;
  return j;
}

/// √f over a box where f ≥ `least` > 0 (BoxJet::lowest): with m = √least, |√a − √b| ≤ |a − b| /
/// (2m), (√f)' = f' / (2√f) and (√f)'' = f'' / (2√f) − f'² / (4 f^{3/2}).
template <int D>
BoxJet<D> squareRoot(const BoxJet<D>& f, double least) {
  const double m = std::sqrt(least), root = std::sqrt(f.value);
  BoxJet<D> j;
  j.value = root;
  j.valueError = f.valueError / (2 * m);
  j.slopes = f.slopes / (2 * root);
  j.slopeError = f.slopeError / (2 * m) + (f.slope() + f.slopeError) * j.valueError / (2 * m * m);
  j.size = std::sqrt(f.highest());
  j.rate = f.rate / (2 * m);
  j.bend = f.bend / (2 * m) + f.rate * f.rate / (4 * m * m * m);
  return j;
}

/// A closed interval, for ranges over a box.
struct Interval {
  double low = 0, high = 0;
};
inline Interval operator+(const Interval& a, const Interval& b) {
  return {a.low + b.low, a.high + b.high};
}
inline Interval operator*(const Interval& a, const Interval& b) {
  const double p[] = {a.low * b.low, a.low * b.high, a.high * b.low, a.high * b.high};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}

/// The three tests (touch_certificate.hpp) on a BoxJet: |f(c)| from below, g from above for the
/// first test and from below for the second.
template <int D>
BoxVerdict verdictOf(const BoxJet<D>& j) {
  const double value = std::abs(j.value) - j.valueError, slope = j.slope();
  if (value > slope + j.slopeError + 0.5 * j.bend) return BoxVerdict::NoZero;
  if (slope - j.slopeError > 2 * j.bend) return BoxVerdict::NoTouch;
  if (value > 0.5 * j.bend) return BoxVerdict::NoTouchingZero;
  return BoxVerdict::Undecided;
}

}  // namespace loci
