/// @file parametrisation.cpp
/// @brief The table of rotation parametrisations, and R, ∂R/∂q for each family.
#include "kinematics/parametrisation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <utility>

namespace loci {
namespace {

constexpr std::array<double, 3> kQ1{1, 0, 0};
constexpr std::array<double, 3> kQ2{0, 1, 0};
constexpr std::array<double, 3> kQ3{0, 0, 1};

constexpr std::array<double, 2> kFullTurn{0, 360};
constexpr std::array<Coordinate, 3> kEulerAngles{
    {{"theta1", "θ₁", kFullTurn}, {"theta2", "θ₂", kFullTurn}, {"theta3", "θ₃", kFullTurn}}};
// The rotation vector's ball |r| ≤ 180° fits the cube [−180°, 180°]³.
constexpr std::array<double, 2> kHalfTurns{-180, 180};
constexpr std::array<Coordinate, 3> kRotationVector{
    {{"r1", "r₁", kHalfTurns}, {"r2", "r₂", kHalfTurns}, {"r3", "r₃", kHalfTurns}}};

const AxisProduct kXyz{"xyz",
                       "R = Rx(θ1) Ry(θ2) Rz(θ3)  (XYZ Euler angles, paper eq. 4)",
                       kEulerAngles,
                       {{{Axis::X, kQ1}, {Axis::Y, kQ2}, {Axis::Z, kQ3}}}};
const AxisProduct kZyx{"zyx",
                       "R = Rz(θ3) Ry(θ2) Rx(θ1)  (roll, pitch, yaw, paper section 5)",
                       kEulerAngles,
                       {{{Axis::Z, kQ3}, {Axis::Y, kQ2}, {Axis::X, kQ1}}}};
const RotationVector kRotvec{"rotvec", "R = exp([r]×)  (the rotation vector r, degrees)",
                             kRotationVector};

// Bonev & Gosselin's tilt-and-torsion angles: azimuth φ, tilt θ, torsion σ.
constexpr std::array<Coordinate, 3> kTiltTorsionAngles{
    {{"phi", "φ", kFullTurn}, {"theta", "θ", kFullTurn}, {"sigma", "σ", kFullTurn}}};
const AxisProduct kTiltTorsion{"tilt-torsion",
                               "R = Rz(φ) Ry(θ) Rz(σ − φ)  (azimuth, tilt, torsion)",
                               kTiltTorsionAngles,
                               {{{Axis::Z, kQ1}, {Axis::Y, kQ2}, {Axis::Z, {-1, 0, 1}}}},
                               tiltTorsionInRange};

/// The twelve axis sequences abc: six Tait–Bryan (three different axes) and six proper Euler
/// (the first axis again last).
constexpr std::array<const char*, 12> kSequences{"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                                                 "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

Axis axisOf(char c) {
  return c == 'x' ? Axis::X : c == 'y' ? Axis::Y : Axis::Z;
}

/// `intrinsic-abc`, R = R_a(θ1) R_b(θ2) R_c(θ3) (about the moving axes), and `extrinsic-abc`,
/// R = R_c(θ3) R_b(θ2) R_a(θ1) (about the fixed axes, a first), for every sequence but the two
/// the paper names (intrinsic-xyz is `xyz`, extrinsic-xyz is `zyx`: aliases).
struct AxisSequences {
  std::vector<std::string> names, formulas;  // storage for the string_views
  std::vector<AxisProduct> products;

  AxisSequences() {
    names.reserve(2 * kSequences.size());
    formulas.reserve(2 * kSequences.size());
    for (bool intrinsic : {true, false})
      for (const char* abc : kSequences) {
        if (std::string(abc) == "xyz") continue;  // the paper's own: xyz and zyx
        const auto rot = [](char axis, int angle) {
          return std::string("R") + axis + "(θ" + std::to_string(angle) + ")";
        };
        names.push_back(std::string(intrinsic ? "intrinsic-" : "extrinsic-") + abc);
        formulas.push_back("R = " +
                           (intrinsic
                                ? rot(abc[0], 1) + " " + rot(abc[1], 2) + " " + rot(abc[2], 3)
                                : rot(abc[2], 3) + " " + rot(abc[1], 2) + " " + rot(abc[0], 1)) +
                           (intrinsic ? "  (about the moving axes)" : "  (about the fixed axes)"));
      }
    std::size_t k = 0;
    for (bool intrinsic : {true, false})
      for (const char* abc : kSequences) {
        if (std::string(abc) == "xyz") continue;
        const RotationFactor a{axisOf(abc[0]), kQ1}, b{axisOf(abc[1]), kQ2}, c{axisOf(abc[2]), kQ3};
        products.emplace_back(names[k], formulas[k], kEulerAngles,
                              intrinsic ? std::array{a, b, c} : std::array{c, b, a});
        ++k;
      }
  }
};

const AxisSequences& axisSequences() {
  static const AxisSequences sequences;
  return sequences;
}

/// Other names of the paper's two conventions.
constexpr std::array<std::pair<std::string_view, std::string_view>, 2> kAliases{
    {{"intrinsic-xyz", "xyz"}, {"extrinsic-xyz", "zyx"}}};

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
  return s;
}

/// Whether "%.*f" prints x and `end` alike with `decimals` decimals (never, for decimals < 0).
bool printsAs(double x, int decimals, double end) {
  if (decimals < 0) return false;
  decimals = std::min(decimals, 30);
  char a[80], b[80];
  std::snprintf(a, sizeof a, "%.*f", decimals, x);
  std::snprintf(b, sizeof b, "%.*f", decimals, end);
  return std::strcmp(a, b) == 0;
}

/// x (degrees) turned by whole turns into [0°, 360°); exact (fmod is, and so is adding 360° to
/// a value in (−360°, 0°)).
double intoFullTurn(double x, int decimals) {
  x = std::fmod(x, 360.0);
  if (x < 0) x += 360;
  if (x >= 360 || printsAs(x, decimals, 360)) x = 0;  // −1e-17 + 360 rounds to 360
  return x + 0.0;                                     // −0 → +0
}

/// x (degrees) turned by whole turns into (−180°, 180°]; exact (Sterbenz: x and 360° are within
/// a factor of two of each other where one is subtracted from the other).
double intoHalfTurns(double x, int decimals) {
  x = std::fmod(x, 360.0);
  if (x > 180) x -= 360;
  if (x <= -180) x += 360;
  if (printsAs(x, decimals, -180)) x = 180;
  return x + 0.0;
}

}  // namespace

Vec3 eulerAnglesInRange(const Vec3& q, int decimals) {
  return {intoFullTurn(q[0], decimals), intoFullTurn(q[1], decimals), intoFullTurn(q[2], decimals)};
}

Vec3 tiltTorsionInRange(const Vec3& q, int decimals) {
  // R = Rz(φ) Ry(θ) Rz(σ − φ), and Rz(180°) Ry(−θ) Rz(−180°) = Ry(θ): so (φ, θ, σ) and
  // (φ + 180°, −θ, σ) are one rotation, and a tilt θ of (−180°, 0°) is the tilt −θ.
  double phi = q[0], theta = intoHalfTurns(q[1], -1);
  if (theta < 0) {
    theta = -theta;
    phi += 180;
  }
  return {intoHalfTurns(phi, decimals), theta + 0.0, intoHalfTurns(q[2], decimals)};
}

Vec3 rotationVectorInRange(const Vec3& r, int) {
  // exp([r]×) is periodic along r's axis with a period of 360°: the angle |r| into (−180°, 180°]
  // along the same axis. The ball is closed: nothing prints as an end it leaves out.
  const double angle = r.norm();
  Vec3 q = r;
  if (angle > 180) {
    double a = std::fmod(angle, 360.0);
    if (a > 180) a -= 360;
    q = r * (a / angle);
  }
  return q + Vec3::Zero();  // −0 → +0
}

Orientation AxisProduct::orientation(const Vec3& qRad) const {
  std::array<Mat3, 3> factor, factorDerivative;
  for (int k = 0; k < 3; ++k) {
    const RotationFactor& f = factors_[k];
    const double angle = f.weights[0] * qRad[0] + f.weights[1] * qRad[1] + f.weights[2] * qRad[2];
    const double c = std::cos(angle), s = std::sin(angle);
    factor[k] = basicRotation(f.axis, c, s);
    factorDerivative[k] = basicRotationDerivative(f.axis, c, s);
  }

  Orientation o;
  o.rotation = factor[0] * factor[1] * factor[2];
  const std::array<Mat3, 3> withDerivativeAt{factorDerivative[0] * factor[1] * factor[2],
                                             factor[0] * factorDerivative[1] * factor[2],
                                             factor[0] * factor[1] * factorDerivative[2]};
  for (int j = 0; j < 3; ++j) {
    o.derivative[j].setZero();
    for (int k = 0; k < 3; ++k)
      if (const double w = factors_[k].weights[j]; w != 0)
        o.derivative[j] += w * withDerivativeAt[k];
  }
  return o;
}

Vec3 AxisProduct::coordinatesOf(const Mat3& rotation) const {
  const Vec3 alpha =
      rotation.eulerAngles(static_cast<int>(factors_[0].axis), static_cast<int>(factors_[1].axis),
                           static_cast<int>(factors_[2].axis));
  Mat3 weights;
  for (int k = 0; k < 3; ++k)
    weights.row(k) =
        Eigen::RowVector3d(factors_[k].weights[0], factors_[k].weights[1], factors_[k].weights[2]);
  // Each coordinate in [0, 2π), as the figures' axes run: a whole turn of one coordinate turns
  // every factor by whole turns (the weights are whole numbers), so R is unchanged.
  Vec3 q = weights.inverse() * alpha;
  for (int j = 0; j < 3; ++j) {
    q[j] = std::fmod(q[j], 2 * std::numbers::pi);
    if (q[j] < 0) q[j] += 2 * std::numbers::pi;
    if (q[j] >= 2 * std::numbers::pi) q[j] = 0;  // −1e-17 + 2π rounds to 2π
    q[j] += 0.0;                                 // −0 → +0
  }
  return q;
}

Vec3 RotationVector::coordinatesOf(const Mat3& rotation) const {
  const Eigen::AngleAxisd turn(rotation);
  return turn.angle() * turn.axis();
}

Parametrisation::TurnBounds AxisProduct::turnBounds(const Vec3& qDot, double) const {
  double rate = 0;
  for (const RotationFactor& f : factors_)
    rate += std::abs(f.weights[0] * qDot[0] + f.weights[1] * qDot[1] + f.weights[2] * qDot[2]);
  return {rate, rate * rate};
}

Parametrisation::DetEAndGradient AxisProduct::detEAndGradient(const Vec3& qRad) const {
  Mat3 weights;
  for (int k = 0; k < 3; ++k)
    weights.row(k) =
        Eigen::RowVector3d(factors_[k].weights[0], factors_[k].weights[1], factors_[k].weights[2]);
  const Vec3 a0 = Vec3::Unit(static_cast<int>(factors_[0].axis));
  const Vec3 a1 = Vec3::Unit(static_cast<int>(factors_[1].axis));
  const Vec3 a2 = Vec3::Unit(static_cast<int>(factors_[2].axis));
  const Eigen::RowVector3d w1 = weights.row(1);
  const double angle = w1.dot(qRad), c = std::cos(angle), s = std::sin(angle);
  const double detW = weights.determinant();
  const Vec3 turned = basicRotation(factors_[1].axis, c, s) * a2;
  const Vec3 turnedDerivative = basicRotationDerivative(factors_[1].axis, c, s) * a2;
  const double value = detW * a0.dot(a1.cross(turned));
  const double slope = detW * a0.dot(a1.cross(turnedDerivative));  // per radian of factor 1
  return {value, slope * w1.transpose()};
}

double AxisProduct::detEBend(const Vec3& qDot, double) const {
  Mat3 weights;
  for (int k = 0; k < 3; ++k)
    weights.row(k) =
        Eigen::RowVector3d(factors_[k].weights[0], factors_[k].weights[1], factors_[k].weights[2]);
  const double rate = weights.row(1).dot(qDot.transpose());
  return std::abs(weights.determinant()) * rate * rate;
}

double RotationVector::detEBend(const Vec3& qDot, double) const {
  return qDot.squaredNorm() / 6;
}

Parametrisation::DetEAndGradient RotationVector::detEAndGradient(const Vec3& r) const {
  const double theta = r.norm();
  if (theta < 0.05) {
    // The series 1 − θ²/12 + θ⁴/360 − θ⁶/20160 + θ⁸/1814400: its derivative over θ stays exact
    // as θ → 0, where the closed form's h cos h − sin h cancels; the next terms are below 1e-21.
    const double t2 = theta * theta;
    return {1 + t2 * (-1.0 / 12 + t2 * (1.0 / 360 + t2 * (-1.0 / 20160 + t2 / 1814400))),
            (-1.0 / 6 + t2 * (1.0 / 90 + t2 * (-1.0 / 3360 + t2 / 226800))) * r};
  }
  // 2 (1 − cos θ) / θ² = (sin h / h)², h = θ / 2, without the cancellation of 1 − cos θ.
  const double h = theta / 2, sinc = std::sin(h) / h;
  const double value = sinc * sinc;
  const double slope = sinc * (h * std::cos(h) - std::sin(h)) / (h * h);  // d value / dθ
  return {value, (slope / theta) * r};
}

Parametrisation::TurnBounds RotationVector::turnBounds(const Vec3& qDot, double qNorm) const {
  const double rate = qDot.norm();
  const double growth = qNorm < 1e-4 ? 0.5 + qNorm  // the series 1/2 + θ/3 + θ²/8 + …
                                     : ((qNorm - 1) * std::exp(qNorm) + 1) / (qNorm * qNorm);
  return {rate, growth * rate * rate};
}

Orientation RotationVector::orientation(const Vec3& r) const {
  const double theta2 = r.squaredNorm(), theta = std::sqrt(theta2);
  const Mat3 k = skew(r);
  Orientation o;
  if (theta < 1e-4) {
    // Near r = 0 the closed forms lose digits (∂R/∂r_j divides by θ²: rounding ε/θ), so the
    // exponential series, R = Σ Kⁿ/n! with K = [r]×, to K⁴ (error θ⁵/120 < 1e-21), and its
    // derivative Σ_k K^k [e_j]× K^(n−1−k) / n! to n = 3 (error below θ³/24 < 1e-13).
    const Mat3 k2 = k * k;
    o.rotation = Mat3::Identity() + k + k2 / 2 + k2 * k / 6 + k2 * k2 / 24;
    for (int j = 0; j < 3; ++j) {
      const Mat3 e = skew(Vec3::Unit(j));
      o.derivative[j] = e + (e * k + k * e) / 2 + (e * k2 + k * e * k + k2 * e) / 6;
    }
    return o;
  }
  o.rotation =
      Mat3::Identity() + (std::sin(theta) / theta) * k + ((1 - std::cos(theta)) / theta2) * k * k;
  const Mat3 iMinusR = Mat3::Identity() - o.rotation;
  for (int j = 0; j < 3; ++j)
    o.derivative[j] = (r[j] * k + skew(r.cross(iMinusR.col(j)))) * o.rotation / theta2;
  return o;
}

const std::vector<std::reference_wrapper<const Parametrisation>>& parametrisations() {
  static const std::vector<std::reference_wrapper<const Parametrisation>> all = [] {
    std::vector<std::reference_wrapper<const Parametrisation>> list{kXyz, kZyx};
    for (const AxisProduct& p : axisSequences().products) list.emplace_back(p);
    list.emplace_back(kTiltTorsion);
    list.emplace_back(kRotvec);
    return list;
  }();
  return all;
}

const Parametrisation* findParametrisation(std::string_view name) {
  for (const auto& [alias, paperName] : kAliases)
    if (name == alias) name = paperName;
  for (const Parametrisation& p : parametrisations())
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<const Parametrisation*> parametrisationsWithKeys(
    const std::array<std::string_view, 3>& keys) {
  std::vector<const Parametrisation*> found;
  for (const Parametrisation& p : parametrisations())
    if (p.coordinates[0].key == keys[0] && p.coordinates[1].key == keys[1] &&
        p.coordinates[2].key == keys[2])
      found.push_back(&p);
  return found;
}

const Parametrisation& defaultParametrisation() {
  return kXyz;
}

std::string parametrisationNames() {
  std::string sequences;
  for (const char* abc : kSequences)
    sequences += (sequences.empty() ? "" : ", ") + std::string(abc);
  return "xyz, zyx, tilt-torsion, rotvec, and intrinsic-abc or extrinsic-abc for abc one of " +
         sequences;
}

std::optional<RowRotation> rowRotation(const Parametrisation& p, const Vec3& qRad, int axis) {
  const std::array<RotationFactor, 3>* factors = p.axisFactors();
  if (factors == nullptr) return std::nullopt;
  // Each factor turns by one coordinate with weight 1, and exactly one of them by `axis`.
  int turning = -1;
  std::array<int, 3> angle{};
  for (int k = 0; k < 3; ++k) {
    int nonzero = 0;
    for (int j = 0; j < 3; ++j)
      if ((*factors)[k].weights[j] != 0) {
        if ((*factors)[k].weights[j] != 1) return std::nullopt;
        angle[k] = j;
        ++nonzero;
      }
    if (nonzero != 1) return std::nullopt;
    if (angle[k] == axis) {
      if (turning >= 0) return std::nullopt;
      turning = k;
    }
  }
  if (turning < 0) return std::nullopt;
  RowRotation r{Mat3::Identity(), (*factors)[turning].axis, Mat3::Identity()};
  for (int k = 0; k < 3; ++k) {
    if (k == turning) continue;
    const double a = qRad[angle[k]];
    const Mat3 f = basicRotation((*factors)[k].axis, std::cos(a), std::sin(a));
    (k < turning ? r.before : r.after) = (k < turning ? r.before : r.after) * f;
  }
  return r;
}

}  // namespace loci
