/// @file test_spherical_3rrr_motion.cpp
/// @brief The spherical 3-RRR in motion: the rates of D_ω and of the legs' margins of reach
/// against central differences, their bounds against sampled derivatives, the boundary of a
/// working mode's reach against the spherical triangle (ψ_i = angle(u_i, v_i) within
/// [|α1 − α2|, π − |π − α1 − α2|]), the clearance against sampled orientations and the Agile
/// Eye's closed form (singular exactly where some v_i = ±u_i, Bonev, Chablat & Wenger 2006), and
/// paths against scans of Δ_i and det D_ω.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>

#include "family_designs.hpp"
#include "kinematics/families/spherical_3rrr.hpp"
#include "kinematics/mechanism.hpp"
#include "kinematics/mechanism_clearance.hpp"
#include "kinematics/mechanism_path.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/rotation.hpp"

namespace loci {
namespace {

constexpr double kPi = std::numbers::pi;

const Parametrisation& xyz() {
  return *findParametrisation("xyz");
}

/// Leg i's margin of reach, from the spherical triangle: how far ψ_i = angle(u_i, v_i) is inside
/// [|α1 − α2|, π − |π − α1 − α2|] (radians; negative outside).
double triangleMargin(const Spherical3RrrDesign& d, int i, const Mat3& r) {
  const Vec3 v = r * d.v0[i];
  const double psi = std::atan2(d.u[i].cross(v).norm(), d.u[i].dot(v));
  const double alpha1 = std::acos(d.u[i].dot(d.w0[i])), alpha2 = d.alpha2Deg * kPi / 180;
  return std::min(psi - std::abs(alpha1 - alpha2), kPi - std::abs(kPi - alpha1 - alpha2) - psi);
}

double angleBetween(const Mat3& a, const Mat3& b) {
  return 2 * std::asin(std::min(1.0, (a - b).norm() / (2 * std::sqrt(2.0))));
}

std::array<int, 3> signsOf(int k) {
  return {k & 4 ? -1 : 1, k & 2 ? -1 : 1, k & 1 ? -1 : 1};
}

// dD_ω/dt and dΔ_i/dt against central differences (h = 1e-6) as random designs turn, in every
// working mode, away from the boundary of reach.
TEST(Spherical3RrrMotion, TheRatesAreCentralDifferences) {
  std::mt19937 random(11);
  int checked = 0;
  for (int n = 0; n < 60; ++n) {
    const Spherical3RrrDesign d = test::randomSpherical3RrrDesign(random);
    const Mat3 r = test::randomRotationFrom(random);
    const Vec3 omega = test::randomUnitFrom(random);
    for (int k = 0; k < 8; ++k) {
      const auto m = makeSpherical3Rrr(d, signsOf(k));
      const Pose pose{Vec3::Zero(), r};
      const PoseKinematics at = m->kinematics(pose);
      if (!at.reachable || at.c.diagonal().cwiseAbs().minCoeff() < 0.05) continue;
      const double h = 1e-6;
      const Pose up{Vec3::Zero(), rotationExp(h * omega) * r};
      const Pose down{Vec3::Zero(), rotationExp(-h * omega) * r};
      const SquareMatrix difference =
          (m->kinematics(up).dOmega - m->kinematics(down).dOmega) / (2 * h);
      EXPECT_LE((m->dOmegaRate(pose, omega) - difference).norm(), 1e-6) << n << " " << k;
      for (int leg = 0; leg < 3; ++leg) {
        const double rate = m->reachRate(leg, pose, omega).rate;
        const double differenced =
            (m->reachRate(leg, up, omega).value - m->reachRate(leg, down, omega).value) / (2 * h);
        EXPECT_NEAR(rate, differenced, 1e-7);
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

// The bounds on D_ω's rows over a ball of orientations (MotionBound's `around` and `spread`) and
// on Δ_i hold along arcs turning at rate 1 about a random axis: |r_i|, |ṙ_i|, |r̈_i| sampled by
// central differences at 400 points of each arc, in every working mode.
TEST(Spherical3RrrMotion, TheBoundsHoldAlongTurns) {
  std::mt19937 random(12);
  int arcs = 0;
  for (int n = 0; n < 40; ++n) {
    const Spherical3RrrDesign d = test::randomSpherical3RrrDesign(random);
    const Mat3 middle = test::randomRotationFrom(random);
    const Vec3 axis = test::randomUnitFrom(random);
    const double spread = 0.2;
    for (int k = 0; k < 8; ++k) {
      const auto m = makeSpherical3Rrr(d, signsOf(k));
      MotionBound motion;
      motion.turnRate = 1;
      motion.around = middle;
      motion.spread = spread;
      const RowBounds rows = m->dOmegaRowBounds(motion, SquareMatrix::Identity(3, 3));
      const auto rowsAt = [&](double s) {
        return SquareMatrix(m->kinematics({Vec3::Zero(), rotationExp(s * axis) * middle}).dOmega);
      };
      for (int leg = 0; leg < 3; ++leg) {
        const RateBound reach = m->reachRateBound(leg, motion);
        const double h = 1e-5;
        for (int j = -200; j <= 200; ++j) {
          const double s = spread * j / 201.0;
          const Pose pose{Vec3::Zero(), rotationExp(s * axis) * middle};
          const double f = m->reachRate(leg, pose, axis).value;
          const double fUp =
              m->reachRate(leg, {Vec3::Zero(), rotationExp((s + h) * axis) * middle}, axis).value;
          const double fDown =
              m->reachRate(leg, {Vec3::Zero(), rotationExp((s - h) * axis) * middle}, axis).value;
          EXPECT_LE(std::abs(f), reach.value);
          EXPECT_LE(std::abs(fUp - fDown) / (2 * h), reach.first + 1e-6);
          EXPECT_LE(std::abs(fUp - 2 * f + fDown) / (h * h), reach.second + 1e-3);
        }
      }
      if (!std::isfinite(rows.rate.maxCoeff())) continue;  // the ball reaches the boundary
      ++arcs;
      const double h = 1e-5;
      for (int j = -200; j <= 200; ++j) {
        const double s = spread * j / 201.0;
        const SquareMatrix r = rowsAt(s), up = rowsAt(s + h), down = rowsAt(s - h);
        for (int i = 0; i < 3; ++i) {
          EXPECT_LE(r.row(i).norm(), rows.size[i] + 1e-12);
          EXPECT_LE((up.row(i) - down.row(i)).norm() / (2 * h), rows.rate[i] + 1e-6);
          EXPECT_LE((up.row(i) - 2 * r.row(i) + down.row(i)).norm() / (h * h),
                    rows.acceleration[i] + 1e-3);
        }
      }
    }
  }
  EXPECT_GT(arcs, 30);
}

// The nearest orientation on the boundary of reach: on it (the triangle's margin of its leg is
// zero), at its angle from the pose, and no random orientation nearer is out of reach (2000
// each, within 0.999 of the angle).
TEST(Spherical3RrrMotion, TheNearestBoundaryOfReachIsTheTrianglesNearest) {
  std::mt19937 random(13);
  int checked = 0;
  for (int n = 0; n < 60; ++n) {
    const Spherical3RrrDesign d = test::randomSpherical3RrrDesign(random);
    const auto m = makeSpherical3Rrr(d, signsOf(n % 8));
    const Mat3 r = test::randomRotationFrom(random);
    const std::optional<ReachBoundary> b = m->nearestReachBoundary({Vec3::Zero(), r});
    if (!m->kinematics({Vec3::Zero(), r}).reachable) {
      EXPECT_FALSE(b);
      continue;
    }
    ASSERT_TRUE(b);
    ++checked;
    double least = kPi;
    for (int i = 0; i < 3; ++i) least = std::min(least, triangleMargin(d, i, r));
    EXPECT_NEAR(b->angle, least, 1e-12);
    EXPECT_NEAR(angleBetween(b->rotation, r), b->angle, 1e-9);
    EXPECT_NEAR(triangleMargin(d, b->leg, b->rotation), 0, 1e-12);
    std::uniform_real_distribution<double> fraction(0, 0.999);
    for (int k = 0; k < 2000; ++k) {
      const Mat3 nearer =
          rotationExp(fraction(random) * b->angle * test::randomUnitFrom(random)) * r;
      ASSERT_TRUE(m->kinematics({Vec3::Zero(), nearer}).reachable);
    }
  }
  EXPECT_GT(checked, 10);
}

/// The Agile Eye's clearance in closed form: the least angle from some v_i to ±u_i.
double agileEyeClearance(const Mat3& r) {
  const Spherical3RrrDesign d = agileEyeDesign();
  double least = kPi;
  for (int i = 0; i < 3; ++i) {
    const double psi = std::acos(std::clamp(d.u[i].dot(r * d.v0[i]), -1.0, 1.0));
    least = std::min({least, psi, kPi - psi});
  }
  return least;
}

// The Agile Eye's clearance is the closed form's, to 1e-9 rad, in every working mode, settled;
// the nearest singular pose has a leg along its base axis.
TEST(Spherical3RrrMotion, TheAgileEyesClearanceIsTheAngleToItsSixCurves) {
  std::mt19937 random(2006);
  for (int n = 0; n < 6; ++n) {
    const Mat3 r = test::randomRotationFrom(random);
    const Vec3 q = xyz().coordinatesInRangeDeg(r);
    const auto m = makeSpherical3Rrr(agileEyeDesign(), signsOf(n));
    const PoseClearance c =
        poseClearance(*m, xyz(), PoseVector(q), ClearanceWithin::Orientation, 1e-9);
    EXPECT_TRUE(c.settled) << n << ": " << c.cellsVisited << " cells";
    EXPECT_NEAR(c.distance, agileEyeClearance(r), 1e-9) << n;
    EXPECT_GE(c.distance, c.lowerBound);
    EXPECT_GT(c.reachLeg, 0);
    const Mat3 nearest = xyz().orientation(radians(Vec3(c.nearest))).rotation;
    EXPECT_NEAR(agileEyeClearance(nearest), 0, 1e-9);
  }
}

// The Agile Eye with its base and platform frames turned (u_i = G e_i, w0_i = G w0_i,
// v0_i = H v0_i) is recognised as one (no type II away from type I): its clearance is the
// preset's at Gᵀ R H, settled with no search; a design a little off it is not recognised.
TEST(Spherical3RrrMotion, TheAgileEyeInTurnedFramesIsStillTheAgileEye) {
  const Spherical3RrrDesign eye = agileEyeDesign();
  const Mat3 g = rotationExp(Vec3(0.3, -0.2, 0.5)), h = rotationExp(Vec3(-0.4, 0.1, 0.7));
  Spherical3RrrDesign turned = eye;
  for (int i = 0; i < 3; ++i) {
    turned.u[i] = g * eye.u[i];
    turned.w0[i] = g * eye.w0[i];
    turned.v0[i] = h * eye.v0[i];
  }
  std::mt19937 random(23);
  for (int k = 0; k < 8; ++k) {
    const auto m = makeSpherical3Rrr(turned, signsOf(k));
    EXPECT_TRUE(m->typeIIOnlyAtTypeI());
    const Mat3 r = test::randomRotationFrom(random);
    const PoseClearance c = poseClearance(*m, xyz(), PoseVector(xyz().coordinatesInRangeDeg(r)),
                                          ClearanceWithin::Orientation, 1e-9);
    EXPECT_TRUE(c.settled);
    EXPECT_EQ(c.cellsVisited, 0);
    EXPECT_NEAR(c.distance, agileEyeClearance(g.transpose() * r * h), 1e-9) << k;
  }
  Spherical3RrrDesign off = turned;
  off.w0[1] = (off.w0[1] + Vec3(0, 1e-6, 0)).normalized();
  EXPECT_FALSE(makeSpherical3Rrr(off, {1, 1, 1})->typeIIOnlyAtTypeI());
  EXPECT_FALSE(
      makeSpherical3Rrr(test::randomSpherical3RrrDesign(random), {1, 1, 1})->typeIIOnlyAtTypeI());
}

// A pose on the boundary by the family's own rounding (Δ_i within [−1e-10, 0], C_ii = 0) has
// clearance 0, type I: a symmetric design whose arcs differ by 2.3e-4°, at a pose whose v_1 is
// 2e-6 rad from u_1 (inside |α1 − α2| = 4e-6 rad: Δ_1 ≈ −1e-11).
TEST(Spherical3RrrMotion, APoseOnTheBoundaryByRoundingHasNoClearance) {
  const Spherical3RrrDesign d = symmetricDesign(60.00023, 60, 30, 40);
  const auto m = makeSpherical3Rrr(d, {1, 1, 1});
  // A turn taking v0_1 onto u_1, then 2e-6 rad about an axis normal to u_1.
  const Mat3 onto = Eigen::Quaterniond::FromTwoVectors(d.v0[0], d.u[0]).toRotationMatrix();
  const Mat3 r = rotationExp(2e-6 * d.u[0].unitOrthogonal()) * onto;
  const PoseKinematics k = m->kinematics({Vec3::Zero(), r});
  ASSERT_TRUE(k.reachable);
  EXPECT_EQ(k.c(0, 0), 0);
  const PoseClearance c = poseClearance(*m, xyz(), PoseVector(xyz().coordinatesInRangeDeg(r)),
                                        ClearanceWithin::Orientation, 1e-9);
  EXPECT_EQ(c.distance, 0);
  EXPECT_EQ(c.reachLeg, 1);
  EXPECT_TRUE(c.settled);
}

// A general design: the clearance's nearest pose is singular (det D_ω = 0 within reach, or the
// boundary of reach), and no orientation sampled nearer is (5000 random ones, within 0.999 of
// the clearance: all in reach, det D_ω of the pose's sign). Where the boundary is the nearest,
// the cells where it touches the ball about the pose cannot be bounded (C_ii → 0 there), and the
// search stops at its work limit (20000 cells here) a little short of it, with a lower bound.
TEST(Spherical3RrrMotion, AGeneralDesignsClearanceHasNoNearerSingularOrientation) {
  std::mt19937 random(14);
  int typeII = 0, typeI = 0;
  for (int n = 0; n < 40; ++n) {
    const Spherical3RrrDesign d = test::randomSpherical3RrrDesign(random);
    const auto m = makeSpherical3Rrr(d, signsOf(n % 8));
    const Mat3 r = test::randomRotationFrom(random);
    const PoseKinematics home = m->kinematics({Vec3::Zero(), r});
    if (!home.reachable || std::abs(home.detDOmega) < 1e-3) continue;
    const Vec3 q = xyz().coordinatesInRangeDeg(r);
    const PoseClearance c =
        poseClearance(*m, xyz(), PoseVector(q), ClearanceWithin::Orientation, 1e-9, 20000);
    const Pose nearest{Vec3::Zero(), xyz().orientation(radians(Vec3(c.nearest))).rotation};
    EXPECT_NEAR(angleBetween(nearest.rotation, r), c.distance, 1e-8);
    EXPECT_LE(c.lowerBound, c.distance);
    if (c.reachLeg > 0) {
      ++typeI;
      EXPECT_NEAR(triangleMargin(d, c.reachLeg - 1, nearest.rotation), 0, 1e-9);
      EXPECT_GE(c.lowerBound, 0.99 * c.distance) << n;
    } else {
      ++typeII;
      EXPECT_LE(std::abs(m->normalisedDetDOmega(nearest)), 1e-8);
    }
    std::uniform_real_distribution<double> fraction(0, 0.999);
    for (int k = 0; k < 5000; ++k) {
      const Mat3 nearer =
          rotationExp(fraction(random) * c.distance * test::randomUnitFrom(random)) * r;
      const PoseKinematics at = m->kinematics({Vec3::Zero(), nearer});
      ASSERT_TRUE(at.reachable);
      ASSERT_EQ(at.detDOmega > 0, home.detDOmega > 0) << n;
    }
  }
  EXPECT_GT(typeII, 0);
  EXPECT_GT(typeI, 1);
}

// A path through one of the Agile Eye's curves (v_1 = u_1 at t = 1/3) is reported there, to
// 1e-9 in t, as a touch of type I (leg 1) where det D_ω falls to zero too, and the clearance
// there is at most 1e-9 rad; a path beside it is clear.
TEST(Spherical3RrrMotion, APathThroughAnAgileEyeCurveTouchesItThere) {
  const Spherical3RrrDesign d = agileEyeDesign();
  // v0_1 = y turned onto u_1 = x (a turn of −90° about z), then 30° about x.
  const Mat3 onCurve = Eigen::AngleAxisd(radians(30.0), Vec3::UnitX()) *
                       Eigen::AngleAxisd(-kPi / 2, Vec3::UnitZ()).toRotationMatrix();
  ASSERT_NEAR((onCurve * d.v0[0] - d.u[0]).norm(), 0, 1e-15);
  const PoseVector q(xyz().coordinatesInRangeDeg(onCurve));
  PoseVector step(3);
  step << 6, -4, 5;
  for (int k = 0; k < 8; ++k) {
    const auto m = makeSpherical3Rrr(d, signsOf(k));
    const std::vector<PoseRow> rows{{0, q - step}, {1.5, q}, {3, q + step}};
    const std::vector<PoseCrossing> crossings = poseCrossings(*m, xyz(), rows);
    ASSERT_EQ(crossings.size(), 1u) << k;
    EXPECT_NEAR(crossings[0].t, 1.5, 1e-9);
    EXPECT_TRUE(crossings[0].touch);
    EXPECT_EQ(crossings[0].reachLeg, 1);
    EXPECT_TRUE(crossings[0].alsoTypeII);
    EXPECT_TRUE(outOfReach(*m, xyz(), rows, crossings).empty());
    const PoseClearance c =
        poseClearance(*m, xyz(), crossings[0].coordinates, ClearanceWithin::Orientation, 1e-9);
    EXPECT_LE(c.distance, 1e-9);
    // The same path 2° aside misses the curve: nothing to report.
    PoseVector aside(3);
    aside << 0, 2, 0;
    const std::vector<PoseRow> beside{{0, q - step + aside}, {3, q + step + aside}};
    EXPECT_TRUE(poseCrossings(*m, xyz(), beside).empty()) << k;
  }
  // Through it in the middle of a stretch: t = 1 of [0, 3].
  const auto m = makeSpherical3Rrr(d, {1, 1, 1});
  const std::vector<PoseRow> rows{{0, q - step}, {3, q + 2 * step}};
  const std::vector<PoseCrossing> crossings = poseCrossings(*m, xyz(), rows);
  ASSERT_EQ(crossings.size(), 1u);
  EXPECT_NEAR(crossings[0].t, 1, 1e-9);
  EXPECT_TRUE(crossings[0].touch && crossings[0].alsoTypeII);
}

// A path that starts on the boundary of reach (at the clearance's nearest pose) meets it there
// (a type I event at t = 0), and no zero of det D_ω is taken from where C_ii = 0: 30 random
// designs and poses, the path from the boundary back to the pose.
TEST(Spherical3RrrMotion, APathFromTheBoundaryMeetsItAtItsStart) {
  std::mt19937 random(16);
  int checked = 0;
  for (int n = 0; n < 200 && checked < 30; ++n) {
    const auto m = makeSpherical3Rrr(test::randomSpherical3RrrDesign(random), signsOf(n % 8));
    const Mat3 r = test::randomRotationFrom(random);
    const std::optional<ReachBoundary> b = m->nearestReachBoundary({Vec3::Zero(), r});
    if (!b || b->angle < 0.05) continue;
    ++checked;
    Vec3 from = xyz().coordinatesInRangeDeg(b->rotation), to = xyz().coordinatesInRangeDeg(r);
    for (int j = 0; j < 3; ++j) from[j] += 360 * std::round((to[j] - from[j]) / 360);
    const std::vector<PoseRow> rows{{0, PoseVector(from)}, {1, PoseVector(to)}};
    const std::vector<PoseCrossing> crossings = poseCrossings(*m, xyz(), rows);
    ASSERT_FALSE(crossings.empty()) << n;
    EXPECT_EQ(crossings[0].t, 0) << n;
    EXPECT_EQ(crossings[0].reachLeg, b->leg + 1) << n;
    for (const PoseCrossing& c : crossings)
      if (c.reachLeg == 0) {
        EXPECT_GT(c.t, 1e-6) << n;
      }
  }
  EXPECT_EQ(checked, 30);
}

/// The sign changes of g along a piece of path, by a scan of `samples` and the times `extra`,
/// and bisection of each to 1e-12; NaN (out of reach) breaks the scan.
template <typename F>
std::vector<double> scannedSignChanges(const F& g, int samples, std::vector<double> extra = {}) {
  std::vector<double> times = extra;
  for (int n = 0; n <= samples; ++n) times.push_back(double(n) / samples);
  std::sort(times.begin(), times.end());
  std::vector<double> found;
  double previous = g(times[0]);
  for (std::size_t n = 1; n < times.size(); ++n) {
    const double value = g(times[n]);
    if (!std::isnan(value) && !std::isnan(previous) && (value > 0) != (previous > 0)) {
      double lo = times[n - 1], hi = times[n];
      while (hi - lo > 1e-12) {
        const double middle = 0.5 * (lo + hi);
        ((g(middle) > 0) == (previous > 0) ? lo : hi) = middle;
      }
      found.push_back(0.5 * (lo + hi));
    }
    previous = value;
  }
  return found;
}

// Paths of general designs that leave and re-enter reach and cross det D_ω = 0 within it: the
// type I events are the scanned sign changes of the triangle's margins (20000 samples) where the
// other legs reach the pose, the type II ones det D_ω's within reach, to 1e-9 in t, none missed
// and none more; outOfReach is where a margin is negative.
TEST(Spherical3RrrMotion, APathsEventsAreTheScannedOnes) {
  std::mt19937 random(15);
  int typeI = 0, typeII = 0;
  for (int n = 0; n < 60; ++n) {
    const Spherical3RrrDesign d = test::randomSpherical3RrrDesign(random);
    const auto m = makeSpherical3Rrr(d, signsOf(n % 8));
    const Mat3 ra = test::randomRotationFrom(random);
    const Vec3 qa = xyz().coordinatesInRangeDeg(ra);
    std::uniform_real_distribution<double> turn(-70, 70);
    const Vec3 qb = qa + Vec3(turn(random), turn(random), turn(random));
    const auto rotationAt = [&](double t) {
      return xyz().orientation(radians(Vec3(qa + t * (qb - qa)))).rotation;
    };
    const std::vector<PoseRow> rows{{0, PoseVector(qa)}, {1, PoseVector(qb)}};
    const std::vector<PoseCrossing> crossings = poseCrossings(*m, xyz(), rows);
    std::vector<double> expectedI, expectedII;
    // Each leg's boundary, where the other legs reach the pose (else it is out of reach anyway).
    for (int leg = 0; leg < 3; ++leg)
      for (double t : scannedSignChanges(
               [&](double s) { return triangleMargin(d, leg, rotationAt(s)); }, 20000)) {
        bool othersReach = true;
        for (int other = 0; other < 3; ++other)
          othersReach =
              othersReach && (other == leg || triangleMargin(d, other, rotationAt(t)) > -1e-12);
        if (othersReach) expectedI.push_back(t);
      }
    const auto detIfReached = [&](double s) {
      return m->kinematics({Vec3::Zero(), rotationAt(s)}).detDOmega;  // NaN out of reach
    };
    // Beside each boundary of reach too, where det D_ω may change sign within a sample of it.
    std::vector<double> beside;
    for (const double t : expectedI)
      for (const double step : {-2e-9, 2e-9, -1e-6, 1e-6, -1e-5, 1e-5})
        if (t + step > 0 && t + step < 1) beside.push_back(t + step);
    for (double t : scannedSignChanges(detIfReached, 20000, beside)) expectedII.push_back(t);
    std::vector<double> foundI, foundII;
    for (const PoseCrossing& c : crossings) {
      EXPECT_FALSE(c.touch) << n << " at " << c.t;
      (c.reachLeg > 0 ? foundI : foundII).push_back(c.t);
    }
    std::sort(expectedI.begin(), expectedI.end());
    ASSERT_EQ(foundI.size(), expectedI.size()) << n;
    for (std::size_t k = 0; k < foundI.size(); ++k) EXPECT_NEAR(foundI[k], expectedI[k], 1e-9);
    if (foundII.size() != expectedII.size())
      for (const PoseCrossing& c : crossings)
        std::printf("n %d: t %.12f leg %d touch %d\n", n, c.t, c.reachLeg, int(c.touch));
    ASSERT_EQ(foundII.size(), expectedII.size()) << n;
    for (std::size_t k = 0; k < foundII.size(); ++k) EXPECT_NEAR(foundII[k], expectedII[k], 1e-9);
    typeI += static_cast<int>(foundI.size());
    typeII += static_cast<int>(foundII.size());
    // Out of reach exactly where a margin is negative (checked at 200 times).
    const auto away = outOfReach(*m, xyz(), rows, crossings);
    for (int j = 0; j < 200; ++j) {
      const double t = (j + 0.5) / 200;
      bool out = false;
      for (const auto& [from, to] : away) out = out || (t > from && t < to);
      double margin = kPi;
      for (int leg = 0; leg < 3; ++leg)
        margin = std::min(margin, triangleMargin(d, leg, rotationAt(t)));
      if (std::abs(margin) > 1e-6) {
        EXPECT_EQ(out, margin < 0) << n << " t " << t;
      }
    }
  }
  EXPECT_GT(typeI, 5);
  EXPECT_GT(typeII, 3);
}

}  // namespace
}  // namespace loci
