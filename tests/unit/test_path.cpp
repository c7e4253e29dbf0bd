/// @file test_path.cpp
/// @brief Paths against independent computations: a synthetic path through a known singular
/// pose at a known time; the crossings of a long path against the sign changes of det D_ω over
/// a million samples; its least clearance against the clearance at dense samples; a near miss
/// out and back; a path of lengths made from a path of rotations, followed back to them; and
/// one that runs through the fold, where its mode is lost.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "kinematics/clearance.hpp"
#include "kinematics/forward_position.hpp"
#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/path.hpp"
#include "kinematics/rotation.hpp"
#include "kinematics/singularity.hpp"
#include "test_support.hpp"

namespace loci {
namespace {

const Parametrisation& xyz() {
  return *findParametrisation("xyz");
}

Mat3 rotationAt(const Vec3& anglesDeg) {
  return xyz().orientation(radians(anglesDeg)).rotation;
}

double detAt(const Vec3& anglesDeg) {
  return jacobianDOmega(paperManipulator(), rotationAt(anglesDeg)).determinant();
}

/// The check pose and its nearest singular pose (by the clearance, itself tested by brute force).
struct Known {
  Vec3 pose{30, 130, 230};
  Vec3 singular;
  Known() {
    singular = degrees(
        xyz().coordinatesOf(singularityClearance(paperManipulator(), rotationAt(pose)).nearest));
  }
};

/// The linear interpolation of `rows` at t.
Vec3 interpolate(const std::vector<PathRow>& rows, double t) {
  std::size_t k = 0;
  while (k + 2 < rows.size() && rows[k + 1].t <= t) ++k;
  const double f = (t - rows[k].t) / (rows[k + 1].t - rows[k].t);
  return rows[k].values + f * (rows[k + 1].values - rows[k].values);
}

TEST(Path, TurnBoundsHoldAlongRandomLinesOfEveryParametrisation) {
  // ω(t) = vee(Ṙ Rᵀ) and dω/dt by central differences along q(t) = q0 + t q̇, against the
  // parametrisation's bounds (the crossings' certificates rest on them).
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (const Parametrisation& p : parametrisations())
    for (int line = 0; line < 20; ++line) {
      const Vec3 q0 =
          radians(Vec3(180 * u(test::rng()), 180 * u(test::rng()), 180 * u(test::rng())));
      const Vec3 qDot(2 * u(test::rng()), 2 * u(test::rng()), 2 * u(test::rng()));
      const double qNorm = std::max(q0.norm(), (q0 + qDot).norm());
      const Parametrisation::TurnBounds bounds = p.turnBounds(qDot, qNorm);
      const auto omega = [&](double t) {
        constexpr double h = 1e-6;
        const Mat3 r = p.orientation(q0 + t * qDot).rotation;
        const Mat3 dr = (p.orientation(q0 + (t + h) * qDot).rotation -
                         p.orientation(q0 + (t - h) * qDot).rotation) /
                        (2 * h);
        return vee(dr * r.transpose());
      };
      for (double t = 0.05; t < 1; t += 0.1) {
        EXPECT_LE(omega(t).norm(), bounds.rate * (1 + 1e-6) + 1e-8) << p.name;
        const double h = 1e-4;
        EXPECT_LE(((omega(t + h) - omega(t - h)) / (2 * h)).norm(),
                  bounds.acceleration * (1 + 1e-3) + 1e-5)
            << p.name;
        ++checked;
      }
    }
  EXPECT_EQ(checked, 26 * 20 * 10);
}

TEST(Path, CrossesAKnownSingularPoseAtItsTime) {
  const Known known;
  // Through the singular pose at t = 0.5, in two rows and in five uneven ones.
  const Vec3 end = known.pose + 2 * (known.singular - known.pose);
  for (const std::vector<PathRow>& rows :
       {std::vector<PathRow>{{0, known.pose}, {1, end}},
        std::vector<PathRow>{{0, known.pose},
                             {0.1, known.pose + 0.2 * (known.singular - known.pose)},
                             {0.45, known.pose + 0.9 * (known.singular - known.pose)},
                             {0.7, known.pose + 1.4 * (known.singular - known.pose)},
                             {1, end}}}) {
    const AnglePathReport r = analyseAnglePath(paperManipulator(), xyz(), rows, radians(1.0));
    ASSERT_EQ(r.crossings.size(), 1u);
    EXPECT_NEAR(r.crossings[0].t, 0.5, 1e-9);
    EXPECT_FALSE(r.crossings[0].touch);
    EXPECT_LT((r.crossings[0].anglesDeg - known.singular).norm(), 1e-6);
    EXPECT_EQ(r.minClearance, 0.0);
    EXPECT_NEAR(r.minClearanceT, 0.5, 1e-9);
    EXPECT_TRUE(r.nearMisses.empty());  // the stretch below the margin holds the crossing
  }
}

/// A long wiggly path of 400 rows.
std::vector<PathRow> wigglyPath() {
  std::vector<PathRow> rows;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.025 * k;
    rows.push_back(
        {t, Vec3(30 + 20 * std::sin(t), 130 + 40 * t, 230 - 10 * t + 5 * std::cos(3 * t))});
  }
  return rows;
}

TEST(Path, FindsEveryCrossingThatAMillionSamplesSee) {
  const std::vector<PathRow> rows = wigglyPath();
  const AnglePathReport r = analyseAnglePath(paperManipulator(), xyz(), rows, radians(1.0));
  std::vector<double> changes;
  const int samples = 1'000'000;
  double previousT = rows.front().t;
  bool previous = detAt(rows.front().values) >= 0;
  for (int k = 1; k <= samples; ++k) {
    const double t = rows.front().t + (rows.back().t - rows.front().t) * k / samples;
    const bool now = detAt(interpolate(rows, t)) >= 0;
    if (now != previous) changes.push_back(0.5 * (t + previousT));
    previous = now;
    previousT = t;
  }
  ASSERT_GE(changes.size(), 4u);
  std::vector<double> found;
  for (const PathCrossing& c : r.crossings)
    if (!c.touch) found.push_back(c.t);
  ASSERT_EQ(found.size(), changes.size());
  const double spacing = (rows.back().t - rows.front().t) / samples;
  for (std::size_t k = 0; k < found.size(); ++k) {
    EXPECT_NEAR(found[k], changes[k], spacing);
    // Bracketed: opposite signs 1e-9 either side.
    const Vec3 before = interpolate(rows, found[k] - 1e-9),
               after = interpolate(rows, found[k] + 1e-9);
    EXPECT_NE(detAt(before) >= 0, detAt(after) >= 0) << "crossing " << k;
  }
}

TEST(Path, ItsLeastClearanceIsTheLeastOfDenseSamples) {
  // A path that stays clear: a small circle about the check pose.
  std::vector<PathRow> rows;
  for (int k = 0; k <= 60; ++k) {
    const double a = 2 * std::numbers::pi * k / 60;
    rows.push_back(
        {static_cast<double>(k), Vec3(30 + 2 * std::cos(a), 130 + 2 * std::sin(a), 230)});
  }
  const AnglePathReport r = analyseAnglePath(paperManipulator(), xyz(), rows, radians(1.0));
  EXPECT_TRUE(r.crossings.empty());
  EXPECT_TRUE(r.nearMisses.empty());
  double least = 1e9, leastT = 0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = 0.03 * k;
    const double c =
        singularityClearance(paperManipulator(), rotationAt(interpolate(rows, t))).angle;
    if (c < least) {
      least = c;
      leastT = t;
    }
  }
  // No sample beats it (beyond its resolution, 1e-6 rad), and it is not below them by more than
  // their spacing allows.
  EXPECT_LE(r.minClearance, least + 1e-6);
  EXPECT_GE(r.minClearance, least - 1e-4);
  EXPECT_NEAR(r.minClearanceT, leastT, 0.1);
  EXPECT_GT(r.minClearance, radians(1.0));
  EXPECT_LT(r.clearancesComputed, 600);
}

TEST(Path, ANearMissOutAndBack) {
  const Known known;
  const Vec3 close = known.pose + 0.95 * (known.singular - known.pose);
  const std::vector<PathRow> rows{{0, known.pose}, {1, close}, {2, known.pose}};
  const double atClose = singularityClearance(paperManipulator(), rotationAt(close)).angle;
  ASSERT_LT(atClose, radians(1.0));
  const AnglePathReport r = analyseAnglePath(paperManipulator(), xyz(), rows, radians(1.0));
  EXPECT_TRUE(r.crossings.empty());
  ASSERT_EQ(r.nearMisses.size(), 1u);
  EXPECT_NEAR(r.nearMisses[0].t, 1.0, 1e-4);
  EXPECT_NEAR(r.nearMisses[0].clearance, atClose, 1e-6);
  EXPECT_NEAR(r.minClearance, atClose, 1e-6);
  // With a margin below it, the path is clear and no near miss is reported.
  const AnglePathReport narrow = analyseAnglePath(paperManipulator(), xyz(), rows, 0.5 * atClose);
  EXPECT_TRUE(narrow.nearMisses.empty());
  EXPECT_NEAR(narrow.minClearance, atClose, 1e-6);
}

TEST(Path, APathAlongTheSurfaceIsOneTouchNotAnAvalanche) {
  // B1 = −k A1: row 1 of D_ω vanishes wherever R fixes A1's axis, so rotating about x keeps
  // det D_ω = 0 all along; and at a singular row both stretches see the same zero: once.
  Manipulator m = paperManipulator();
  m.base[0] = Vec3(300, 0, 0);
  m.platform[0] = Vec3(-250, 0, 0);
  const std::vector<PathRow> along{{0, Vec3(0, 0, 0)}, {1, Vec3(10, 0, 0)}, {2, Vec3(20, 0, 0)}};
  const std::vector<PathCrossing> crossings = pathCrossings(m, xyz(), along);
  ASSERT_GE(crossings.size(), 1u);
  EXPECT_LE(crossings.size(), 2u);
  for (const PathCrossing& c : crossings) EXPECT_TRUE(c.touch);
}

TEST(Path, FollowsTheModeOfAPathOfLengthsBackToItsRotations) {
  const Manipulator m = paperManipulator();
  std::vector<PathRow> rows;
  std::vector<Mat3> truth;
  for (int k = 0; k <= 200; ++k) {
    const Vec3 angles(30 + 1.0 * std::sin(0.05 * k), 130 + 0.02 * k, 230 - 0.01 * k);
    truth.push_back(rotationAt(angles));
    rows.push_back({0.1 * k, actuatorLengths(m, truth.back())});
  }
  const std::vector<AssemblyMode> start = forwardPosition(m, rows.front().values);
  int mode = -1;
  for (std::size_t k = 0; k < start.size(); ++k)
    if (test::angleBetween(start[k].rotation, truth.front()) < 1e-9) mode = static_cast<int>(k);
  ASSERT_GE(mode, 0);
  const LengthPathReport r = followModeAlongPath(m, rows, mode);
  EXPECT_TRUE(r.events.empty());
  ASSERT_EQ(r.rotations.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k)
    EXPECT_LT(test::angleBetween(r.rotations[k], truth[k]), 1e-9) << "row " << k;
  EXPECT_GT(r.minClearance, 0);
}

TEST(Path, AModeIsLostWhereTheLengthsLeaveItsFold) {
  const Manipulator m = paperManipulator();
  const Known known;
  const Vec3 from = actuatorLengths(m, rotationAt(known.pose));
  const Vec3 fold = actuatorLengths(m, rotationAt(known.singular));  // on the singular surface
  std::vector<PathRow> rows;
  for (int k = 0; k <= 12; ++k) rows.push_back({0.1 * k, from + 0.1 * k * (fold - from)});
  const LengthPathReport r = followModeAlongPath(m, rows, 0);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, ModeEvent::Kind::Lost);
  EXPECT_NEAR(r.events[0].t, 1.0, 1e-8);  // the lengths of the singular pose, reached at t = 1
  EXPECT_LT(test::angleBetween(r.events[0].rotation, rotationAt(known.singular)), 1e-3);
  EXPECT_EQ(r.minClearance, 0.0);
  EXPECT_THROW(followModeAlongPath(m, rows, 6), std::out_of_range);  // six modes at the start
}

}  // namespace
}  // namespace loci
