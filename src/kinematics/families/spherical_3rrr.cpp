/// @file spherical_3rrr.cpp
#include "kinematics/families/spherical_3rrr.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "kinematics/parametrisation.hpp"
#include "kinematics/rotation.hpp"
#include "kinematics/rotation_equations.hpp"

namespace loci {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;
// Δ_i down to −kReachRounding (mechanism.hpp) is the boundary of reach (C_ii = 0).

/// One leg's inverse kinematics at platform axis v = R v0_i (spherical_3rrr.hpp): C_ii and w_i;
/// unreachable where Δ_i < 0. Where v is along u (|u × v| at rounding) and the leg reaches it,
/// every w_i on the cone about u_i does: the leg is `free` (its actuator turns without moving
/// the platform, type I), C_ii = 0, and w_i, hence D_ω's row and the angle, are undetermined (NaN).
struct LegSolution {
  bool reachable = false;
  bool free = false;
  double delta = 0;               ///< Δ_i = det[u_i, v_i, w_i]², < 0 out of reach
  double c = kNaN;                ///< C_ii = (u_i × w_i) · v_i = ±√Δ_i
  Vec3 w = Vec3::Constant(kNaN);  ///< the intermediate axis w_i
};

/// A leg's margin of reach Δ = det[u, v, w]² = det Gram(u, v, w) = 1 − g² − p² − q² + 2gpq, with
/// g = u · v and `across` = 1 − g² (|u × v|², exact where v is along u).
inline double legMargin(double g, double across, double p, double q) {
  return across - p * p - q * q + 2 * g * p * q;
}

/// |u × v|² below which v is along u to rounding (|u × v| ≤ 1e-12).
constexpr double kInLine = 1e-24;

inline LegSolution solveLeg(const Vec3& u, double p, double q, int sign, const Vec3& v) {
  const double g = u.dot(v);
  const Vec3 n = u.cross(v);
  const double nn = n.squaredNorm();
  const double delta = legMargin(g, nn, p, q);
  LegSolution leg;
  leg.delta = delta;
  if (!(delta >= -kReachRounding)) return leg;
  leg.reachable = true;
  if (nn <= kInLine) {
    leg.free = true;
    leg.c = 0;
    return leg;
  }
  leg.c = delta > 0 ? sign * std::sqrt(delta) : 0.0;
  // w = a u + b v + c' n with u · w = p, v · w = q and det[u, v, w] = c' |n|² = −C_ii.
  leg.w = ((p - g * q) * u + (q - g * p) * v - leg.c * n) / nn;
  return leg;
}

/// The angle (degrees, in (−180°, 180°]) that turns w0 into w about u, both at the arc p = cos α1
/// from u: atan2 of the sine and cosine of their projections on the plane normal to u.
inline double actuatorAngle(const Vec3& u, const Vec3& w0, double p, const Vec3& w) {
  const double angle = degrees(std::atan2(u.dot(w0.cross(w)), w0.dot(w) - p * p));
  return angle <= -180.0 ? angle + 360.0 : angle;
}

/// "12.5°": an angle from a file, for messages.
std::string degreesText(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g°", x);
  return text;
}

double angleOf(const Mat3& r) {
  return std::acos(std::clamp(0.5 * (r.trace() - 1), -1.0, 1.0));
}

/// Newton's method on SO(3) on w_i · R v0_i − cos α2 = 0 (polishRotation), whose Jacobian has
/// rows −(w_i × R v0_i)ᵀ: d(w · exp([δ]×) v)/dδ = (v × w)ᵀ. Returns max_i of the residual.
double polish(const std::array<Vec3, 3>& w, const Spherical3RrrDesign& d, double q, Mat3& r) {
  return polishRotation({[&](const Mat3& at) {
                           Vec3 g;
                           for (int i = 0; i < 3; ++i) g[i] = w[i].dot(at * d.v0[i]) - q;
                           return g;
                         },
                         [&](const Mat3& at) {
                           Mat3 j;
                           for (int i = 0; i < 3; ++i)
                             j.row(i) = -w[i].cross(at * d.v0[i]).transpose();
                           return j;
                         }},
                        r);
}

class Spherical3Rrr final : public Mechanism {
 public:
  Spherical3Rrr(const Spherical3RrrDesign& d, const std::array<int, 3>& signs)
      : d_(d),
        signs_(signs),
        q_(std::cos(radians(d.alpha2Deg))),
        bound_(std::pow(std::sin(radians(d.alpha2Deg)), 3)) {
    const double alpha2 = radians(d.alpha2Deg);
    for (int i = 0; i < 3; ++i) {
      p_[i] = d.u[i].dot(d.w0[i]);
      const double alpha1 = std::acos(std::clamp(p_[i], -1.0, 1.0));
      reachFrom_[i] = std::abs(alpha1 - alpha2);
      reachTo_[i] = kPi - std::abs(kPi - alpha1 - alpha2);
      orthogonal_[i] = std::abs(p_[i]) <= 1e-12 && std::abs(q_) <= 1e-12;
    }
    const Spherical3RrrDesign eye = agileEyeDesign();
    Mat3 base, platform;  // G = [u_1 u_2 u_3]; H from v0 = H (y, z, x)
    for (int i = 0; i < 3; ++i) base.col(i) = d.u[i];
    platform << d.v0[2], d.v0[0], d.v0[1];
    const auto turn = [](const Mat3& m) {
      return (m.transpose() * m - Mat3::Identity()).norm() <= 1e-12 &&
             std::abs(m.determinant() - 1) <= 1e-12;
    };
    agileEye_ = std::abs(q_) <= 1e-12 && turn(base) && turn(platform);
    for (int i = 0; i < 3 && agileEye_; ++i)
      agileEye_ = (d.w0[i] - base * eye.w0[i]).norm() <= 1e-12 &&
                  (d.v0[i] - platform * eye.v0[i]).norm() <= 1e-12;
  }

  std::string_view family() const override { return "spherical-3rrr"; }
  int dof() const override { return 3; }
  std::vector<Quantity> coordinates(const Parametrisation& c) const override {
    std::vector<Quantity> q;
    for (const Coordinate& k : c.coordinates)
      q.push_back({std::string(k.key), std::string(k.label), Unit::Degree});
    return q;
  }
  std::vector<Quantity> actuators() const override {
    return {{"a1", "a_{1}", Unit::Degree},
            {"a2", "a_{2}", Unit::Degree},
            {"a3", "a_{3}", Unit::Degree}};
  }
  Capabilities capabilities() const override { return {true, true, true}; }

  PoseAndRates poseOf(const Parametrisation& c, const PoseVector& q) const override {
    const Orientation o = c.orientation(radians(Vec3(q[0], q[1], q[2])));
    return {{Vec3::Zero(), o.rotation}, angularVelocityMap(o)};
  }

  PoseKinematics kinematics(const Pose& pose) const override {
    PoseKinematics k;
    k.actuators = PoseVector::Constant(3, kNaN);
    k.c = SquareMatrix::Constant(3, 3, kNaN);
    k.dOmega = SquareMatrix::Constant(3, 3, kNaN);
    k.detC = k.detDOmega = kNaN;
    // Each leg that reaches its angle; C, D_ω and the determinants only where all three do (a
    // free leg leaves its angle, its row of D_ω and det D_ω NaN, and C_ii = 0).
    std::array<LegSolution, 3> legs;
    for (int i = 0; i < 3; ++i) {
      legs[i] = solveLeg(d_.u[i], p_[i], q_, signs_[i], pose.rotation * d_.v0[i]);
      if (legs[i].reachable)
        k.actuators[i] = actuatorAngle(d_.u[i], d_.w0[i], p_[i], legs[i].w);
      else
        k.reachable = false;
    }
    if (!k.reachable) return k;
    k.c.setZero();
    for (int i = 0; i < 3; ++i) {
      k.c(i, i) = legs[i].c;
      k.dOmega.row(i) = legs[i].w.cross(pose.rotation * d_.v0[i]).transpose();
    }
    k.detC = legs[0].c * legs[1].c * legs[2].c;
    k.detDOmega = k.dOmega.determinant();
    return k;
  }

  // Every row w_i × v_i has the length sin α2 (unit vectors at the distal arc): Hadamard's bound
  // of det D_ω is sin³ α2, the same at every pose, and det D_ω over it is dimensionless, in
  // [−1, 1].
  double normalisedDetDOmega(const Pose& pose) const override {
    return kinematics(pose).detDOmega / bound_;
  }
  double characteristicLength() const override { return 1; }  // no position: unused
  int positionColumns() const override { return 0; }
  // Type I where a leg is stretched out or folded, (u_i × w_i) · v_i = 0: |C_ii| (the sine of
  // the angle between the leg's two planes) at most the determinant tolerance.
  Singularity classify(const PoseKinematics& k, double normalised,
                       const SingularityTolerance& tolerance) const override {
    if (!k.reachable) return Singularity::None;
    const bool typeI = k.c.diagonal().cwiseAbs().minCoeff() <= tolerance.determinant;
    const bool typeII = std::abs(normalised) <= tolerance.determinant;
    return typeI && typeII ? Singularity::TypeIII
           : typeI         ? Singularity::TypeI
           : typeII        ? Singularity::TypeII
                           : Singularity::None;
  }
  std::string_view detDOmegaUnit() const override { return ""; }  // unit vectors' products
  std::string_view typeIMeaning() const override {
    return "a leg stretched out or folded, the boundary of its reach";
  }
  std::string_view detCUnit() const override { return ""; }

  void evaluateRow(const Parametrisation& c, const PoseVector& first, int axis,
                   std::span<const double> values, const PoseBatchOutputs& out) const override {
    // Along a row of a product parametrisation, R = before · Rot(s) · after: v_i is linear in
    // (1, cos s, sin s), and no rotation is formed (but for det E, when asked).
    const std::optional<RowRotation> turning =
        rowRotation(c, radians(Vec3(first[0], first[1], first[2])), axis);
    std::array<std::array<Vec3, 3>, 3> form;
    if (turning) {
      const Mat3 p0 = basicRotation(turning->turning, 0, 0);
      const Mat3 p1 = basicRotation(turning->turning, 1, 0) - p0;
      const Mat3 p2 = basicRotation(turning->turning, 0, 1) - p0;
      for (int i = 0; i < 3; ++i) {
        const Vec3 b = turning->after * d_.v0[i];
        form[i] = {turning->before * (p0 * b), turning->before * (p1 * b),
                   turning->before * (p2 * b)};
      }
    }
    bool anyActuator = false;
    for (int i = 0; i < 3; ++i) anyActuator = anyActuator || out.actuators[i] != nullptr;
    PoseVector q = first;
    Mat3 d;
    for (std::size_t k = 0; k < values.size(); ++k) {
      q[axis] = values[k];
      std::array<Vec3, 3> v;
      if (turning) {
        const double s = radians(values[k]), cs = std::cos(s), ss = std::sin(s);
        for (int i = 0; i < 3; ++i) v[i] = form[i][0] + cs * form[i][1] + ss * form[i][2];
        if (out.detE) out.detE[k] = poseOf(c, q).e.determinant();
      } else {
        const PoseAndRates pose = poseOf(c, q);
        if (out.detE) out.detE[k] = pose.e.determinant();
        for (int i = 0; i < 3; ++i) v[i] = pose.pose.rotation * d_.v0[i];
      }
      double detC = 1, reach = kNaN;
      bool reachable = true;
      std::array<double, 3> angle{};
      // Every leg when the margin of reach is asked for; else up to the first that cannot.
      for (int i = 0; i < 3 && (reachable || out.reach); ++i) {
        const LegSolution leg = solveLeg(d_.u[i], p_[i], q_, signs_[i], v[i]);
        reach = i == 0 ? leg.delta : std::min(reach, leg.delta);
        reachable = reachable && leg.reachable;
        detC *= leg.c;
        d.row(i) = leg.w.cross(v[i]).transpose();
        if (anyActuator) angle[i] = actuatorAngle(d_.u[i], d_.w0[i], p_[i], leg.w);
      }
      const double det = reachable ? d.determinant() : kNaN;
      if (out.detDOmega) out.detDOmega[k] = det;
      if (out.normalisedDetDOmega) out.normalisedDetDOmega[k] = det / bound_;
      if (out.detC) out.detC[k] = reachable ? detC : kNaN;
      if (out.reach) out.reach[k] = reach;
      for (int i = 0; i < 3; ++i)
        if (out.actuators[i]) out.actuators[i][k] = reachable ? angle[i] : kNaN;
    }
  }

  // dD_ω/dt: row i is d(w_i × v_i)/dt = ẇ_i × v_i + w_i × (ω × v_i), ẇ_i = θ̇_i u_i × w_i, with
  // θ̇_i = (w_i × v_i) · ω / C_ii (spherical_3rrr.hpp); infinite or NaN where C_ii = 0.
  SquareMatrix dOmegaRate(const Pose& pose, const PoseVector& twist) const override {
    const Vec3 omega = twist.head<3>();
    SquareMatrix rate(3, 3);
    for (int i = 0; i < 3; ++i) {
      const Vec3 v = pose.rotation * d_.v0[i];
      const LegSolution leg = solveLeg(d_.u[i], p_[i], q_, signs_[i], v);
      const Vec3 row = leg.w.cross(v);
      const Vec3 wRate = (row.dot(omega) / leg.c) * d_.u[i].cross(leg.w);
      rate.row(i) = (wRate.cross(v) + leg.w.cross(omega.cross(v))).transpose();
    }
    return rate;
  }

  // Bounds on the rows r_i = w_i × v_i of D_ω over `motion` (docs/MATHEMATICS.md, "Clearance and
  // paths of the spherical 3-RRR"): |r_i| = sin α2; with Ω, A the turn's rate and acceleration
  // and c a lower bound on |C_ii| over the orientations within `spread` of `around`:
  // |θ̇_i| ≤ T = sin α2 Ω / c, |ẇ_i| ≤ sin α1 T, |ṙ_i| ≤ sin α1 T + Ω,
  // |Ċ_ii| ≤ sin α1 (T + Ω), |θ̈_i| ≤ (|ṙ_i| Ω + sin α2 A + |Ċ_ii| T) / c,
  // |ẅ_i| ≤ sin α1 (|θ̈_i| + T²), |r̈_i| ≤ |ẅ_i| + 2 |ẇ_i| Ω + A + Ω²; times ‖P‖₂ for D_ω P.
  // Infinite where the orientations reach the boundary of reach (c = 0) and they turn.
  RowBounds dOmegaRowBounds(const MotionBound& motion, const SquareMatrix& p) const override {
    return rowBoundsOf(motion, Eigen::JacobiSVD<SquareMatrix>(p).singularValues()[0]);
  }

  RowBounds typeIIRowBounds(const MotionBound& motion, const SquareMatrix& p) const override {
    const double norm = Eigen::JacobiSVD<SquareMatrix>(p).singularValues()[0];  // ‖P‖₂
    RowBounds b = rowBoundsOf(motion, norm);
    const double omega = motion.turnRate, acceleration = motion.turnAcceleration;
    for (int i = 0; i < 3; ++i)
      if (orthogonal_[i]) {
        b.size[i] = norm;
        b.rate[i] = 2 * omega * norm;
        b.acceleration[i] = (2 * acceleration + 4 * omega * omega) * norm;
      }
    return b;
  }

  /// dOmegaRowBounds for a matrix P of norm ‖P‖₂ = `norm`.
  RowBounds rowBoundsOf(const MotionBound& motion, double norm) const {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    const double omega = motion.turnRate, acceleration = motion.turnAcceleration;
    const double sinAlpha2 = std::sqrt(std::max(0.0, 1 - q_ * q_));
    RowBounds b{PoseVector(3), PoseVector(3), PoseVector(3)};
    for (int i = 0; i < 3; ++i) {
      b.size[i] = sinAlpha2 * norm;
      if (omega == 0 && acceleration == 0) {
        b.rate[i] = b.acceleration[i] = 0;
        continue;
      }
      const double c = leastC(i, motion.around, motion.spread);
      if (!(c > 0)) {
        b.rate[i] = b.acceleration[i] = kInfinity;
        continue;
      }
      const double sinAlpha1 = std::sqrt(std::max(0.0, 1 - p_[i] * p_[i]));
      const double turn = sinAlpha2 * omega / c;
      const double wRate = sinAlpha1 * turn;
      const double rowRate = wRate + omega;
      const double cRate = sinAlpha1 * (turn + omega);
      const double turnAcceleration =
          (rowRate * omega + sinAlpha2 * acceleration + cRate * turn) / c;
      const double wAcceleration = sinAlpha1 * (turnAcceleration + turn * turn);
      b.rate[i] = rowRate * norm;
      b.acceleration[i] = (wAcceleration + 2 * wRate * omega + acceleration + omega * omega) * norm;
    }
    return b;
  }

  // Q (Mechanism::typeIIMatrix): a leg with both arcs 90° (p = q = 0) has Δ_i = |n|² and
  // r_i = −C_ii (n × v_i) / |n|², so its row times C_ii is −(n × v_i) = u_i − g v_i, smooth and
  // the same in every working mode, where r_i turns by 180° through v_i = ±u_i; its rate is
  // −ġ v_i − g v̇_i (ġ = u_i · v̇_i), its bounds |·| ≤ 1, 2Ω and 2A + 4Ω². Other legs' rows are
  // D_ω's. det Q = det D_ω times those legs' C_ii (the Agile Eye's: r11 r22 r33 + r13 r21 r32).
  // With every leg's arcs 90°, Q's rows u_i − (u_i · v_i) v_i are quadratic in R: det Q is a
  // polynomial of degree 6 in R's entries at most (the Agile Eye's is cubic); else Q holds D_ω's
  // rows, and those the legs' inverse kinematics.
  int rotationDegree() const override {
    return orthogonal_[0] && orthogonal_[1] && orthogonal_[2] ? 6 : 0;
  }
  SquareMatrix typeIIMatrix(const Pose& pose) const override {
    SquareMatrix q = kinematics(pose).dOmega;
    for (int i = 0; i < 3; ++i)
      if (orthogonal_[i]) {
        const Vec3 v = pose.rotation * d_.v0[i];
        q.row(i) = (d_.u[i] - d_.u[i].dot(v) * v).transpose();
      }
    return q;
  }
  // det D_ω by the legs' square roots (docs/MATHEMATICS.md, "Certified, in a volume"): with
  // g = u_i · v_i, n = u_i × v_i, w_i = ((p − g q) u_i + (q − g p) v_i − C_ii n) / |n|² (solveLeg)
  // and n × v_i = g v_i − u_i, row i of D_ω times |n|² is P_i + C_ii Q_i, P_i = (p − g q) n and
  // Q_i = u_i − g v_i, both quadratic in R. D_ω's determinant is linear in each row: det D_ω ·
  // Π |n_i|² = Σ_S (Π_{i∈S} C_ii) det[rows Q_i for i in S, P_i else], each term of degree 6 in R.
  // Δ_i = |n|²(1 − q²) − (p − g q)², so |n_i|² > 0 wherever Δ_i > 0.
  RadicalForm typeIIRadicalForm() const override { return {3, 2, 6}; }
  void typeIIRadicals(const Pose& pose, std::span<double> radicands,
                      std::span<double> terms) const override {
    std::array<Vec3, 3> p, q;
    for (int i = 0; i < 3; ++i) {
      const Vec3 v = pose.rotation * d_.v0[i];
      const double g = d_.u[i].dot(v);
      const Vec3 n = d_.u[i].cross(v);
      radicands[static_cast<std::size_t>(i)] = legMargin(g, n.squaredNorm(), p_[i], q_);
      p[i] = (p_[i] - g * q_) * n;
      q[i] = d_.u[i] - g * v;
    }
    for (int s = 0; s < 8; ++s) {
      Mat3 rows;
      for (int i = 0; i < 3; ++i) rows.row(i) = (s & (1 << i) ? q[i] : p[i]).transpose();
      terms[static_cast<std::size_t>(s)] = rows.determinant();
    }
  }
  SquareMatrix typeIIMatrixRate(const Pose& pose, const PoseVector& twist) const override {
    SquareMatrix rate = dOmegaRate(pose, twist);
    const Vec3 omega = twist.head<3>();
    for (int i = 0; i < 3; ++i)
      if (orthogonal_[i]) {
        const Vec3 v = pose.rotation * d_.v0[i], vRate = omega.cross(v);
        rate.row(i) = (-d_.u[i].dot(vRate) * v - d_.u[i].dot(v) * vRate).transpose();
      }
    return rate;
  }

  // The Agile Eye in the frames of agileEyeDesign: det D_ω · det C = r11 r22 r33 + r13 r21 r32
  // in every working mode (tested), which is zero only where some v_i = ±u_i (Bonev, Chablat &
  // Wenger 2006), a leg free, C_ii = 0: no type II singularity away from type I.
  // So is any design that is the Agile Eye with its base and platform frames turned: u_i = G e_i,
  // w0_i = G w0_i(eye), v0_i = H v0_i(eye) for rotations G and H, α2 = 90°; its w_i · R v0_i is
  // the Agile Eye's at Gᵀ R H, the same constraints (to 1e-12, agileEye_).
  bool typeIIOnlyAtTypeI() const override { return agileEye_; }

  // Leg i reaches v_i = R v0_i where its angle ψ_i from u_i is within [ψ_from, ψ_to] =
  // [|α1 − α2|, π − |π − α1 − α2|] (the spherical triangle u_i, w_i, v_i); a turn by φ moves v_i
  // by φ at most, and the turn by φ about u_i × v_i moves it by φ along the great circle, so the
  // boundary's nearest orientation is that turn by the least gap, and its angle is the gap.
  std::optional<ReachBoundary> nearestReachBoundary(const Pose& pose) const override {
    std::optional<ReachBoundary> nearest;
    for (int i = 0; i < 3; ++i) {
      const Vec3 v = pose.rotation * d_.v0[i];
      const LegSolution leg = solveLeg(d_.u[i], p_[i], q_, signs_[i], v);
      if (!leg.reachable) return std::nullopt;
      const Vec3 n = d_.u[i].cross(v);
      const double psi = std::atan2(n.norm(), d_.u[i].dot(v));
      const double toFrom = psi - reachFrom_[i], toTo = reachTo_[i] - psi;
      // On the boundary already where Δ_i ≤ 0 (within the rounding solveLeg allows, C_ii = 0).
      const double turn = leg.delta <= 0 ? 0.0 : toFrom <= toTo ? -toFrom : toTo;
      const double angle = std::max(0.0, std::abs(turn));
      if (nearest && nearest->angle <= angle) continue;
      const Vec3 axis = n.norm() > 1e-300 ? Vec3(n.normalized()) : d_.u[i].unitOrthogonal();
      nearest = ReachBoundary{angle, Eigen::AngleAxisd(turn, axis) * pose.rotation, i};
    }
    return nearest;
  }

  // Δ_i(x) = 1 − x² − p² − q² + 2pqx with x = u_i · v_i; ẋ = u_i · (ω × v_i), |ẋ| ≤ Ω,
  // ẍ = u_i · (ω̇ × v_i + ω × (ω × v_i)), |ẍ| ≤ A + Ω²: |Δ̇_i| ≤ 2 (1 + |pq|) Ω,
  // |Δ̈_i| ≤ 2 Ω² + 2 (1 + |pq|)(A + Ω²).
  ReachRate reachRate(int leg, const Pose& pose, const Vec3& omega) const override {
    const Vec3 v = pose.rotation * d_.v0[leg];
    const double x = d_.u[leg].dot(v), pq = p_[leg] * q_;
    const double xRate = d_.u[leg].dot(omega.cross(v));
    // 1 − x² as |u_i × v_i|², exact where v_i is along u_i (as solveLeg's Δ_i).
    const double across = d_.u[leg].cross(v).squaredNorm();
    return {legMargin(x, across, p_[leg], q_), (2 * pq - 2 * x) * xRate};
  }
  // Near the boundary |u × v|² ≈ p² + q² − 2pqx, so Δ_i's rounding is a few units in the last
  // place of p² + q² + 2|pq| (none for a leg with both arcs 90°, whose Δ_i is |u_i × v_i|²).
  double reachRounding(int leg) const override {
    const double p = p_[leg];
    return 8 * std::numeric_limits<double>::epsilon() * (p * p + q_ * q_ + 2 * std::abs(p * q_)) +
           std::numeric_limits<double>::min();
  }
  RateBound reachRateBound(int leg, const MotionBound& motion) const override {
    const double omega = motion.turnRate, acceleration = motion.turnAcceleration;
    const double slope = 2 * (1 + std::abs(p_[leg] * q_));
    return {1 + p_[leg] * p_[leg] + q_ * q_ + 2 * std::abs(p_[leg] * q_), slope * omega,
            2 * omega * omega + slope * (acceleration + omega * omega)};
  }

  DesignInput design() const override {
    return {{{"u", {d_.u.begin(), d_.u.end()}},
             {"w0", {d_.w0.begin(), d_.w0.end()}},
             {"v0", {d_.v0.begin(), d_.v0.end()}}},
            {{"alpha2", d_.alpha2Deg}},
            {}};
  }

  std::optional<std::string> architecturalSingularity() const override {
    // det D_ω at a spread of orientations the working mode reaches.
    double largest = 0;
    bool any = false;
    for (int k = 0; k < 256; ++k) {
      const Vec3 angles(0.9 * k + 0.3, 2.1 * std::sin(0.7 * k), 1.3 * k);
      const Mat3 r = defaultParametrisation().orientation(angles).rotation;
      const PoseKinematics kinematics = Spherical3Rrr::kinematics({Vec3::Zero(), r});
      if (!kinematics.reachable || std::isnan(kinematics.detDOmega)) continue;
      any = true;
      largest = std::max(largest, std::abs(kinematics.detDOmega) / bound_);
    }
    if (!any || largest > 1e-12) return std::nullopt;
    return "det D_omega is zero at every orientation tried: the design is architecturally singular";
  }

  std::vector<PoseVector> assemblyModes(const Parametrisation& c,
                                        const PoseVector& angles) const override {
    std::vector<PoseVector> modes;
    for (const Mat3& r : spherical3RrrAssemblyModes(d_, Vec3(angles[0], angles[1], angles[2])))
      modes.push_back(c.coordinatesInRangeDeg(r));
    return modes;
  }

  std::string workingMode() const override {
    std::string mode;
    for (const int s : signs_) mode += s > 0 ? '+' : '-';
    return mode;
  }
  std::unique_ptr<Mechanism> inWorkingMode(std::string_view mode) const override {
    std::array<int, 3> signs{};
    const bool valid = mode.size() == 3 && std::all_of(mode.begin(), mode.end(), [](char ch) {
                         return ch == '+' || ch == '-';
                       });
    if (!valid)
      throw std::invalid_argument(
          "working mode \"" + std::string(mode) +
          "\": expected three characters, each '+' or '-', one a leg (\"+++\" … \"---\"; '+' where "
          "(u_i x w_i) . v_i > 0)");
    for (int i = 0; i < 3; ++i) signs[i] = mode[static_cast<std::size_t>(i)] == '+' ? 1 : -1;
    return std::make_unique<Spherical3Rrr>(d_, signs);
  }

 private:
  Spherical3RrrDesign d_;
  std::array<int, 3> signs_;
  /// A lower bound on |C_ii| = √Δ_i over the orientations within `spread` of `around`: ψ_i is
  /// within `spread` of its value there, and Δ_i, concave in cos ψ_i, is least at an end.
  double leastC(int i, const Mat3& around, double spread) const {
    const Vec3 v = around * d_.v0[i];
    const double psi = std::atan2(d_.u[i].cross(v).norm(), d_.u[i].dot(v));
    const double from = std::max(0.0, psi - spread), to = std::min(kPi, psi + spread);
    if (from < reachFrom_[i] || to > reachTo_[i]) return 0;
    const auto delta = [&](double angle) {
      const double x = std::cos(angle);
      return legMargin(x, 1 - x * x, p_[i], q_);
    };
    // Less a margin for the rounding of Δ near zero, so that the bound stays one.
    return std::sqrt(std::max(0.0, std::min(delta(from), delta(to)) - 1e-15));
  }

  std::array<double, 3> p_;                    ///< cos α1_i = u_i · w0_i
  std::array<double, 3> reachFrom_, reachTo_;  ///< ψ_i's range of reach (radians)
  std::array<bool, 3> orthogonal_;             ///< both arcs 90° (typeIIMatrix)
  bool agileEye_ = false;  ///< the Agile Eye in turned frames (typeIIOnlyAtTypeI)
  double q_;               ///< cos α2
  double bound_;           ///< sin³ α2, Hadamard's bound of det D_ω
};

const char* const kLegWords[] = {"u", "w0", "v0"};

/// The keys `u`, `w0`, `v0` (three directions each, normalised) and `alpha2` of a general design.
Spherical3RrrDesign generalDesignOf(const DesignInput& input) {
  Spherical3RrrDesign d;
  for (const char* key : kLegWords) {
    const auto it = input.points.find(key);
    if (it == input.points.end())
      throw DesignError(
          key, std::string("needs `") + key + "` (three directions), or a `geometry` preset");
    std::array<Vec3, 3>& axes = std::string(key) == "u"    ? d.u
                                : std::string(key) == "w0" ? d.w0
                                                           : d.v0;
    for (int i = 0; i < 3; ++i) {
      const Vec3& given = it->second[static_cast<std::size_t>(i)];
      if (!(given.norm() > 0))
        throw DesignError(key, std::string("`") + key + "` row " + std::to_string(i + 1) +
                                   " is the zero vector: each row is an axis' direction");
      axes[i] = given.normalized();
    }
  }
  const auto alpha2 = input.numbers.find("alpha2");
  if (alpha2 == input.numbers.end())
    throw DesignError("alpha2", "needs `alpha2` (degrees), the distal arc: w_i . v_i = cos alpha2");
  d.alpha2Deg = alpha2->second;
  return d;
}

/// Each number a preset needs, in degrees, in its range.
double presetAngle(const DesignInput& input, const std::string& key, double low, double high,
                   bool closed) {
  const auto it = input.numbers.find(key);
  if (it == input.numbers.end())
    throw DesignError(key, "geometry = \"symmetric\" needs `" + key + "` (degrees)");
  const double x = it->second;
  const bool inside = closed ? (x >= low && x <= high) : (x > low && x < high);
  if (!inside)
    throw DesignError(key, "must be in " + std::string(closed ? "[" : "(") +
                               std::to_string(static_cast<int>(low)) + "°, " +
                               std::to_string(static_cast<int>(high)) + "°" + (closed ? "]" : ")") +
                               ", got " + degreesText(x));
  return x;
}

Spherical3RrrDesign designOf(const DesignInput& input) {
  const auto geometry = input.words.find("geometry");
  const std::string preset = geometry == input.words.end() ? "" : geometry->second;
  // Which keys each way of giving a design takes; the others are refused by name.
  const std::vector<std::string> taken =
      preset == "agile-eye"   ? std::vector<std::string>{}
      : preset == "symmetric" ? std::vector<std::string>{"alpha1", "alpha2", "beta", "gamma"}
                              : std::vector<std::string>{"u", "w0", "v0", "alpha2"};
  const auto refuseOthers = [&](const std::string& key) {
    if (std::find(taken.begin(), taken.end(), key) != taken.end()) return;
    throw DesignError(key, preset.empty() ? "is for geometry = \"symmetric\" only"
                                          : "is not taken with geometry = \"" + preset +
                                                "\", which gives the design");
  };
  for (const auto& [key, points] : input.points) refuseOthers(key);
  for (const auto& [key, number] : input.numbers) refuseOthers(key);
  Spherical3RrrDesign d;
  if (preset == "agile-eye") {
    d = agileEyeDesign();
  } else if (preset == "symmetric") {
    d = symmetricDesign(
        presetAngle(input, "alpha1", 0, 180, false), presetAngle(input, "alpha2", 0, 180, false),
        presetAngle(input, "beta", 0, 180, true), presetAngle(input, "gamma", 0, 180, false));
  } else {
    d = generalDesignOf(input);
  }
  if (!(d.alpha2Deg > 0 && d.alpha2Deg < 180))
    throw DesignError("alpha2", "must be in (0°, 180°), got " + degreesText(d.alpha2Deg));
  for (int i = 0; i < 3; ++i)
    if (!(d.u[i].cross(d.w0[i]).norm() > 1e-9))
      throw DesignError(preset.empty() ? "w0" : "alpha1",
                        "leg " + std::to_string(i + 1) +
                            ": w0 is along u, so the actuator turns the intermediate axis "
                            "about itself (the proximal arc alpha1 is 0° or 180°)");
  return d;
}

}  // namespace

Spherical3RrrDesign agileEyeDesign() {
  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  return {{x, y, z}, {z, x, y}, {y, z, x}, 90};
}

Spherical3RrrDesign symmetricDesign(double alpha1Deg, double alpha2Deg, double betaDeg,
                                    double gammaDeg) {
  Spherical3RrrDesign d;
  d.alpha2Deg = alpha2Deg;
  const double alpha1 = radians(alpha1Deg), beta = radians(betaDeg), gamma = radians(gammaDeg);
  for (int i = 0; i < 3; ++i) {
    const double azimuth = radians(120.0 * i);
    const Vec3 radial(std::cos(azimuth), std::sin(azimuth), 0);
    d.u[i] = std::sin(gamma) * radial - std::cos(gamma) * Vec3::UnitZ();
    d.v0[i] = std::sin(beta) * radial + std::cos(beta) * Vec3::UnitZ();
    // The unit vector normal to u_i in the plane of u_i and z, towards +z: u_i turned by 90°
    // about radial × z (γ in (0°, 180°), so the plane is defined).
    const Vec3 towardsZ = (Vec3::UnitZ() - Vec3::UnitZ().dot(d.u[i]) * d.u[i]).normalized();
    d.w0[i] = std::cos(alpha1) * d.u[i] + std::sin(alpha1) * towardsZ;
  }
  return d;
}

Vec3 intermediateAxis(const Spherical3RrrDesign& d, int leg, double thetaRad) {
  return Eigen::AngleAxisd(thetaRad, d.u[leg]) * d.w0[leg];
}

std::vector<Mat3> spherical3RrrAssemblyModes(const Spherical3RrrDesign& d, const Vec3& anglesDeg) {
  const double q = std::cos(radians(d.alpha2Deg));
  std::array<Vec3, 3> w;
  std::array<RotationEquation, 3> equations;
  for (int i = 0; i < 3; ++i) {
    w[i] = intermediateAxis(d, i, radians(anglesDeg[i]));
    equations[i] = {w[i], d.v0[i], q};  // w_iᵀ R v0_i = cos α2
  }
  const std::optional<std::vector<Mat3>> candidates = rotationsSolving(equations);
  if (!candidates)
    throw std::runtime_error(
        "forward position: the system is degenerate (a continuum of orientations, or angles the "
        "method cannot separate)");
  std::vector<Mat3> modes;
  for (Mat3 r : *candidates) {
    if (!(polish(w, d, q, r) <= 1e-12)) continue;  // not a real solution after all
    if (std::any_of(modes.begin(), modes.end(),
                    [&](const Mat3& mode) { return angleOf(mode.transpose() * r) < 1e-5; }))
      continue;  // two candidates that polish to one rotation: one mode
    modes.push_back(r);
  }
  // Nearest the identity first; ties by the quaternion.
  const auto key = [](const Mat3& r) {
    const Eigen::Quaterniond quaternion = unitQuaternion(r);
    return std::array{angleOf(r), quaternion.x(), quaternion.y(), quaternion.z()};
  };
  std::sort(modes.begin(), modes.end(),
            [&](const Mat3& a, const Mat3& b) { return key(a) < key(b); });
  return modes;
}

std::unique_ptr<Mechanism> makeSpherical3Rrr(const Spherical3RrrDesign& design,
                                             const std::array<int, 3>& signs) {
  return std::make_unique<Spherical3Rrr>(design, signs);
}

MechanismFamily spherical3RrrFamily() {
  const auto direction = [](const std::string& name, const std::string& meaning) {
    return DesignKey{name, 3, 3, false, meaning, "", {}};
  };
  const auto angle = [](const std::string& name, const std::string& meaning) {
    return DesignKey{name, 0, 0, false, meaning, "degrees", {}};
  };
  return {
      "spherical-3rrr",
      "a platform turned about a centre by three legs of two revolute links each (the Agile "
      "Eye); actuated axes u_i, intermediate axes w_i, platform axes v_i, all through the "
      "centre; its pose an orientation, its actuators the angles a_i",
      {DesignKey{"geometry",
                 0,
                 0,
                 false,
                 "a preset: \"agile-eye\" (u = x, y, z; w0 = z, x, y; v0 = y, z, x; alpha2 = "
                 "90), or \"symmetric\" (from alpha1, alpha2, beta, gamma); without it, u, w0, "
                 "v0 and alpha2 give the design",
                 "",
                 {"agile-eye", "symmetric"}},
       direction("u", "the actuated axes u_1, u_2, u_3 (base frame; directions, normalised)"),
       direction("w0", "the intermediate axes at zero actuator angle (base frame)"),
       direction("v0", "the platform's joint axes (platform frame)"),
       angle("alpha2", "the distal arc: w_i . v_i = cos alpha2 (the proximal arc is u_i . w0_i)"),
       angle("alpha1", "symmetric: the proximal arc, w0_i at alpha1 from u_i towards +z"),
       angle("beta", "symmetric: the platform axes' cone half-angle about +z"),
       angle("gamma", "symmetric: the base axes' cone half-angle about -z")},
      {true, true, true},
      nullptr,
      [](const DesignInput& input) { return makeSpherical3Rrr(designOf(input)); }};
}

}  // namespace loci
