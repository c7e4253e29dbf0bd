/// @file parametrisation.hpp
/// @brief Rotation parametrisations: how three coordinates q = (q1, q2, q3) give the rotation R.
///
/// Every parametrisation gives R(q) and its partial derivatives ∂R/∂q_j; from those,
/// angularVelocityMap() gives E(q) with ω = E q̇, for any of them. Two families implement the
/// interface: products of three basic rotations (every Euler sequence; the paper's `xyz` and
/// `zyx`), and charts that are not products (the rotation vector). Coordinates are degrees at
/// every interface and radians inside.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kinematics/rotation.hpp"
#include "kinematics/types.hpp"

namespace loci {

/// R and its partial derivatives ∂R/∂q_j at one orientation.
struct Orientation {
  Mat3 rotation;                   ///< R: frame B relative to frame A
  std::array<Mat3, 3> derivative;  ///< ∂R/∂q_j, j = 1, 2, 3 (per radian)
};

/// One coordinate of a parametrisation, as scene files and figures name it.
struct Coordinate {
  std::string_view key;                   ///< in scene files: `theta1`, `r1`, ...
  std::string_view label;                 ///< in figures: θ₁, r₁, ...
  std::array<double, 2> defaultRangeDeg;  ///< the range a plane spans when the scene gives none
};

/// One factor of a product of basic rotations: Rot(axis, weights · q).
/// Euler sequences use unit weights; weights such as (−1, 0, 1) express the torsion factor of
/// tilt-and-torsion angles, Rz(σ − φ).
struct RotationFactor {
  Axis axis;
  std::array<double, 3> weights;
};

/// A rotation parametrisation. Adding one is one entry in parametrisations()
/// (parametrisation.cpp).
class Parametrisation {
 public:
  std::string_view name;     ///< `xyz`, `zyx`, `rotvec`
  std::string_view formula;  ///< for help texts and figure titles
  std::array<Coordinate, 3> coordinates;

  virtual ~Parametrisation() = default;

  /// R(q) and ∂R/∂q_j for coordinates q in radians.
  virtual Orientation orientation(const Vec3& qRad) const = 0;

  /// Coordinates q (radians) of a rotation: R(q) = rotation. One of the coordinates that give
  /// it, where several do (every parametrisation covers some rotations more than once); for
  /// printing, coordinatesInRangeDeg.
  virtual Vec3 coordinatesOf(const Mat3& rotation) const = 0;

  /// R = Rot(factor 0) · Rot(factor 1) · Rot(factor 2), when R is such a product (the fast
  /// sampler builds R from the factors); nullptr otherwise.
  virtual const std::array<RotationFactor, 3>* axisFactors() const { return nullptr; }

  /// How fast R(q(t)) can turn along the line q(t) = q0 + t q̇ (radians, q̇ per unit t) while
  /// |q(t)| ≤ qNorm: |ω| ≤ rate and |dω/dt| ≤ acceleration, ω the angular velocity (E q̇).
  struct TurnBounds {
    double rate;
    double acceleration;
  };
  virtual TurnBounds turnBounds(const Vec3& qDot, double qNorm) const = 0;

  /// det E(q) (ω = E q̇) and its gradient ∂ det E / ∂q_j (per radian), in closed form: exact
  /// where E is singular too.
  struct DetEAndGradient {
    double value;
    Vec3 gradient;
  };
  virtual DetEAndGradient detEAndGradient(const Vec3& qRad) const = 0;
  /// A bound on |d² det E/dt²| along the line q(t) = q0 + t q̇ (radians) while |q(t)| ≤ qNorm.
  virtual double detEBend(const Vec3& qDot, double qNorm) const = 0;

  /// The radius (degrees) of the ball |q| ≤ radius that the coordinates are confined to, for a
  /// chart whose domain is a ball (the rotation vector's, 180°); 0 when they are not confined.
  virtual double ballRadiusDeg() const { return 0; }

  /// Coordinates (degrees) of the same rotation in this parametrisation's documented range
  /// (docs/MATHEMATICS.md, "Coordinates' ranges"): Euler triples in [0°, 360°)³; tilt-and-torsion
  /// φ, σ in (−180°, 180°] and θ in [0°, 180°]; the rotation vector within |r| ≤ 180°. With
  /// `decimals` ≥ 0, the coordinates are for printing with that many decimals ("%.*f"): a value
  /// that would print as the open end of a half-open range is given as its closed end instead
  /// (359.9999996 as 0, since "%.6f" prints it as "360.000000"). Never −0.
  Vec3 inRangeDeg(const Vec3& qDeg, int decimals = -1) const { return range_(qDeg, decimals); }

  /// The coordinates (degrees) of `rotation` in the documented range: inRangeDeg of
  /// coordinatesOf.
  Vec3 coordinatesInRangeDeg(const Mat3& rotation) const {
    return inRangeDeg(degrees(coordinatesOf(rotation)));
  }

  /// The functions that wrap coordinates (degrees) into one documented range each.
  using RangeFunction = Vec3 (*)(const Vec3& qDeg, int decimals);

 protected:
  Parametrisation(std::string_view name, std::string_view formula,
                  std::array<Coordinate, 3> coordinates, RangeFunction range)
      : name(name), formula(formula), coordinates(coordinates), range_(range) {}

 private:
  RangeFunction range_;
};

/// Euler triples (every axis sequence): each angle into [0°, 360°).
Vec3 eulerAnglesInRange(const Vec3& qDeg, int decimals = -1);
/// Tilt-and-torsion (φ, θ, σ): θ into [0°, 180°] (a negative tilt θ is the tilt −θ at the
/// azimuth φ + 180°, R unchanged), then φ and σ into (−180°, 180°].
Vec3 tiltTorsionInRange(const Vec3& qDeg, int decimals = -1);
/// The rotation vector: within the ball |r| ≤ 180° (r − 360° r̂ beyond it, the same rotation).
Vec3 rotationVectorInRange(const Vec3& qDeg, int decimals = -1);

/// A product of three basic rotations, R = Rot(a0, w0 · q) Rot(a1, w1 · q) Rot(a2, w2 · q).
class AxisProduct final : public Parametrisation {
 public:
  AxisProduct(std::string_view name, std::string_view formula,
              std::array<Coordinate, 3> coordinates, std::array<RotationFactor, 3> factors,
              RangeFunction range = eulerAnglesInRange)
      : Parametrisation(name, formula, coordinates, range), factors_(factors) {}

  /// R by the product; ∂R/∂q_j = Σ_k w_kj · F0 ⋯ F'_k ⋯ F2 (product rule).
  Orientation orientation(const Vec3& qRad) const override;
  /// The factors' angles α by Eigen's Euler-angle extraction for the factors' axes, then
  /// q = W⁻¹ α for the factors' weights W, each coordinate in [0, 2π).
  Vec3 coordinatesOf(const Mat3& rotation) const override;
  const std::array<RotationFactor, 3>* axisFactors() const override { return &factors_; }
  /// ω = Σ_k (w_k · q̇) a_k with a_k factor k's axis turned by the factors before it, so
  /// |ω| ≤ Σ_k |w_k · q̇| = S, and ȧ_k = ω_(<k) × a_k gives |dω/dt| ≤ S².
  TurnBounds turnBounds(const Vec3& qDot, double qNorm) const override;
  /// E = [a_0, F_0 a_1, F_0 F_1 a_2] W (W the factors' weights, row k = w_k), so det E =
  /// det W · a_0 · (a_1 × F_1 a_2), a function of factor 1's angle w_1 · q alone.
  DetEAndGradient detEAndGradient(const Vec3& qRad) const override;
  /// With factor 1's axis a_1 and a_2 = (a_2 · a_1) a_1 + a_2⊥, det E = det W (cos α a_0 ·
  /// (a_1 × a_2⊥) − sin α a_0 · a_2⊥), α = w_1 · q: a sinusoid in α of amplitude at most |det W|,
  /// so |d² det E/dt²| ≤ |det W| (w_1 · q̇)².
  double detEBend(const Vec3& qDot, double qNorm) const override;

 private:
  std::array<RotationFactor, 3> factors_;
};

/// The rotation vector r (Euler's axis times angle): R = exp([r]×), by Rodrigues' formula
/// R = I + (sin θ / θ) [r]× + ((1 − cos θ) / θ²) [r]×², θ = |r|. Not a product of basic
/// rotations; E is the left Jacobian of SO(3), det E = 2 (1 − cos θ) / θ².
class RotationVector final : public Parametrisation {
 public:
  RotationVector(std::string_view name, std::string_view formula,
                 std::array<Coordinate, 3> coordinates)
      : Parametrisation(name, formula, coordinates, rotationVectorInRange) {}

  /// ∂R/∂r_j = (r_j [r]× + [r × (I − R) e_j]×) R / θ² (Gallego & Yezzi 2015, eq. 9); for
  /// θ < 1e-4 rad, the exponential series.
  Orientation orientation(const Vec3& qRad) const override;
  /// The axis times the angle, the angle in [0, π] (Eigen's angle-axis conversion).
  Vec3 coordinatesOf(const Mat3& rotation) const override;
  /// ω = J_l(r) ṙ with J_l's singular values at most 1, so |ω| ≤ |ṙ|; and
  /// |dJ_l/dt| ≤ Σ_k k |r|^(k−1) / (k + 1)! · |ṙ| = ((|r| − 1) e^|r| + 1) / |r|² · |ṙ|.
  TurnBounds turnBounds(const Vec3& qDot, double qNorm) const override;
  /// det E = 2 (1 − cos θ) / θ², θ = |r|; its gradient is its derivative in θ times r / θ.
  DetEAndGradient detEAndGradient(const Vec3& qRad) const override;
  /// det E = f(θ) = ∫₀¹ 2 (1 − s) cos(s θ) ds; its Hessian in r has the eigenvalues f''(θ) and
  /// f'(θ)/θ, each at most ∫₀¹ 2 (1 − s) s² ds = 1/6 in size (|sin(s θ)/θ| ≤ s): |q̇|²/6.
  double detEBend(const Vec3& qDot, double qNorm) const override;
  /// |r| ≤ 180°: every rotation once, but for the half-turns (r and −r on the sphere).
  double ballRadiusDeg() const override { return 180; }
};

/// Every parametrisation loci knows, in the order help texts list them.
const std::vector<std::reference_wrapper<const Parametrisation>>& parametrisations();

/// The parametrisation called `name` (`intrinsic-xyz` and `extrinsic-xyz` are the paper's `xyz`
/// and `zyx`), or nullptr.
const Parametrisation* findParametrisation(std::string_view name);

/// The parametrisations whose coordinates are keyed `keys` (`phi`, `theta`, `sigma`), in the
/// order parametrisations() lists them: the convention a header or a scene of another convention
/// was written for.
std::vector<const Parametrisation*> parametrisationsWithKeys(
    const std::array<std::string_view, 3>& keys);

/// The default parametrisation, `xyz` (paper eq. 4).
const Parametrisation& defaultParametrisation();

/// The names of every parametrisation, for messages (the 22 axis sequences beyond the paper's two
/// in one phrase).
std::string parametrisationNames();

/// Along a row of orientations where only coordinate `axis` changes, R(q) = before ·
/// Rot(turning, q_axis) · after: for a parametrisation that is a product of basic rotations each
/// by one coordinate with weight 1 (every Euler sequence), its factors about the one that turns,
/// at coordinates q (radians). Nothing for the others (tilt and torsion, the rotation vector).
struct RowRotation {
  Mat3 before;
  Axis turning;
  Mat3 after;
};
std::optional<RowRotation> rowRotation(const Parametrisation& p, const Vec3& qRad, int axis);

/// R(q) and ∂R/∂q_j for coordinates q in radians.
inline Orientation orientation(const Parametrisation& p, const Vec3& qRad) {
  return p.orientation(qRad);
}

/// E(q) with ω = E q̇, ω the platform's angular velocity in frame A: column j is
/// vee(∂R/∂q_j · Rᵀ), since [ω]× = Ṙ Rᵀ. det E = cos θ2 for `xyz` and `zyx`.
inline Mat3 angularVelocityMap(const Orientation& o) {
  Mat3 e;
  for (int j = 0; j < 3; ++j) e.col(j) = vee(o.derivative[j] * o.rotation.transpose());
  return e;
}

}  // namespace loci
