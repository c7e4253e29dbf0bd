/// @file test_mechanism_clearance.cpp
/// @brief Paths and clearances of the other families (kinematics/mechanism_path.hpp,
/// mechanism_clearance.hpp), each against an independent computation: the rates of D_ω
/// against central differences, their bounds against sampled derivatives, a path's crossings
/// against a dense scan of det D_ω's sign, the clearances against exact roots along rays (det
/// D_ω is a polynomial along any line of positions) and against sampled orientations.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <unsupported/Eigen/Polynomials>

#include "family_designs.hpp"
#include "kinematics/mechanism.hpp"
#include "kinematics/mechanism_clearance.hpp"
#include "kinematics/mechanism_path.hpp"
#include "kinematics/rotation.hpp"

namespace loci {
namespace {

using test::generalHexapod;
using test::merlet;
using test::vectorOf;

const Parametrisation& xyz() {
  return *findParametrisation("xyz");
}

double detAt(const Mechanism& m, const PoseVector& q) {
  return m.kinematics(m.poseOf(xyz(), q).pose).detDOmega;
}

/// The pose moved by the twist times h: p + h ṗ, exp([h ω]×) R.
Pose moved(const Mechanism& m, const Pose& pose, const PoseVector& twist, double h) {
  const bool planar = m.positionColumns() == 2;
  const Vec3 v = planar ? Vec3(twist[0], twist[1], 0) : Vec3(twist.head<3>());
  const Vec3 w = planar ? Vec3(0, 0, twist[2]) : Vec3(twist.tail<3>());
  return {pose.position + h * v, rotationExp(h * w) * pose.rotation};
}

// dD_ω/dt and Jacobi's formula against central differences (h = 1e-6) of D_ω and its
// determinant as the pose moves with random twists.
TEST(MechanismRates, TheRatesOfDOmegaAreCentralDifferences) {
  std::mt19937 random(5);
  std::normal_distribution<double> gauss;
  const std::vector<std::pair<std::unique_ptr<Mechanism>, PoseVector>> cases = [] {
    std::vector<std::pair<std::unique_ptr<Mechanism>, PoseVector>> c;
    c.emplace_back(merlet(), vectorOf({3.2, 6.1, -40}));
    c.emplace_back(generalHexapod(), vectorOf({10, -20, 420, 5, -8, 12}));
    return c;
  }();
  for (const auto& [m, q] : cases) {
    const Pose pose = m->poseOf(xyz(), q).pose;
    const PoseKinematics k = m->kinematics(pose);
    for (int n = 0; n < 5; ++n) {
      PoseVector twist(m->dof());
      for (int j = 0; j < m->dof(); ++j)
        twist[j] = gauss(random) * (j < m->positionColumns() ? 10.0 : 0.1);
      const double h = 1e-6;
      const PoseKinematics up = m->kinematics(moved(*m, pose, twist, h));
      const PoseKinematics down = m->kinematics(moved(*m, pose, twist, -h));
      const SquareMatrix difference = (up.dOmega - down.dOmega) / (2 * h);
      const SquareMatrix rate = m->dOmegaRate(pose, twist);
      EXPECT_LE((rate - difference).norm(), 1e-6 * (1 + rate.norm())) << m->family();
      const double detRate = typeIIDeterminantRate(*m, pose, adjugateOf(k.dOmega), twist);
      const double detDifference = (up.detDOmega - down.detDOmega) / (2 * h);
      EXPECT_NEAR(detRate, detDifference, 1e-6 * std::abs(detDifference)) << m->family();
    }
    // The adjugate, entry by entry against cofactors (determinants of minors), at a pose and
    // at a singular D_ω, where det(D) D⁻¹ is no use.
    SquareMatrix singular = k.dOmega;
    singular.row(0) = singular.row(1);
    for (const SquareMatrix& d : {k.dOmega, singular}) {
      const SquareMatrix adjugate = adjugateOf(d);
      const Eigen::Index size = d.rows();
      for (Eigen::Index i = 0; i < size; ++i)
        for (Eigen::Index j = 0; j < size; ++j) {
          Eigen::MatrixXd minor(size - 1, size - 1);
          for (Eigen::Index r = 0, mr = 0; r < size; ++r) {
            if (r == i) continue;
            for (Eigen::Index c = 0, mc = 0; c < size; ++c)
              if (c != j) minor(mr, mc++) = d(r, c);
            ++mr;
          }
          const double cofactor = ((i + j) % 2 ? -1.0 : 1.0) * minor.determinant();
          EXPECT_NEAR(adjugate(j, i), cofactor, 1e-9 * adjugate.cwiseAbs().maxCoeff())
              << m->family() << " entry " << j << ", " << i;
        }
      EXPECT_GT(adjugate.cwiseAbs().maxCoeff(), 0);
    }
  }
}

// The bounds of typeIIDeterminantBound hold along straight paths of coordinates with turning
// orientations: |f|, |f'| and |f''| sampled (central differences) at 2000 points each.
TEST(MechanismRates, TheBoundsOnDetDOmegaAndItsRatesHoldAlongPaths) {
  const std::vector<std::tuple<std::unique_ptr<Mechanism>, PoseVector, PoseVector>> cases = [] {
    std::vector<std::tuple<std::unique_ptr<Mechanism>, PoseVector, PoseVector>> c;
    c.emplace_back(merlet(), vectorOf({1, 2, -60}), vectorOf({6, 8, 80}));
    c.emplace_back(generalHexapod(), vectorOf({-50, 20, 300, -20, 10, 0}),
                   vectorOf({60, -30, 480, 30, -25, 90}));
    return c;
  }();
  for (const auto& [m, a, b] : cases) {
    const std::vector<PoseRow> rows{{0, a}, {1, b}};
    MotionBound motion;
    const int positions = m->positionColumns();
    for (int j = 0; j < positions; ++j) {
      motion.from[j] = a[j];
      motion.to[j] = b[j];
    }
    motion.speed = (b - a).head(positions).norm();
    if (positions == 3) {
      const auto turn = xyz().turnBounds(
          radians(Vec3((b - a).tail<3>())),
          std::max(radians(Vec3(a.tail<3>())).norm(), radians(Vec3(b.tail<3>())).norm()));
      motion.turnRate = turn.rate;
      motion.turnAcceleration = turn.acceleration;
    } else {
      motion.turnRate = radians(std::abs(b[2] - a[2]));
    }
    const RateBound bound = typeIIDeterminantBound(*m, motion);
    // By name, not by the bindings: clang 14 cannot capture a structured binding.
    const auto f = [&mechanism = *m, from = a, to = b](double t) {
      return detAt(mechanism, from + t * (to - from));
    };
    double value = 0, first = 0, second = 0;
    const double h = 1e-4;
    for (int n = 1; n < 2000; ++n) {
      const double t = n / 2000.0;
      value = std::max(value, std::abs(f(t)));
      first = std::max(first, std::abs(f(t + h) - f(t - h)) / (2 * h));
      second = std::max(second, std::abs(f(t + h) - 2 * f(t) + f(t - h)) / (h * h));
    }
    EXPECT_LE(value, bound.value) << m->family();
    EXPECT_LE(first, bound.first) << m->family();
    EXPECT_LE(second, bound.second) << m->family();
    EXPECT_GT(first, 0);
  }
}

/// Every sign change of det D_ω along a straight piece of path, by a scan of `samples` and
/// bisection of each to 1e-12 in t: the independent answer.
std::vector<double> scannedCrossings(const Mechanism& m, const PoseVector& a, const PoseVector& b,
                                     int samples) {
  const auto f = [&](double t) { return detAt(m, a + t * (b - a)); };
  std::vector<double> crossings;
  double previous = f(0);
  for (int n = 1; n <= samples; ++n) {
    const double t1 = double(n) / samples, value = f(t1);
    if ((value > 0) != (previous > 0)) {
      double lo = double(n - 1) / samples, hi = t1;
      while (hi - lo > 1e-12) {
        const double middle = 0.5 * (lo + hi);
        ((f(middle) > 0) == (previous > 0) ? lo : hi) = middle;
      }
      crossings.push_back(0.5 * (lo + hi));
    }
    previous = value;
  }
  return crossings;
}

// A path across the loci of each family: the crossings poseCrossings finds are those of a scan
// of 20000 samples, to 1e-9 in t, and none is missed; a path that keeps clear has none.
TEST(MechanismPaths, EveryCrossingIsFoundToANanosecondOfT) {
  struct Case {
    std::unique_ptr<Mechanism> m;
    PoseVector a, b;
  };
  std::vector<Case> cases;
  cases.push_back({merlet(), vectorOf({-6, -4, -150}), vectorOf({14, 16, 170})});
  cases.push_back({merlet(), vectorOf({5, 5, 30}), vectorOf({-2, 12, 30})});
  cases.push_back({generalHexapod(), vectorOf({10, -20, 420, 5, -8, 12}),
                   vectorOf({10, -20, 420, 25, 12, 40})});
  // Through the nearest singular position of the pose (its clearance within the positions).
  cases.push_back({generalHexapod(), vectorOf({10, -20, 420, 5, -8, 12}),
                   vectorOf({-22.5, 173, 406.4, 5, -8, 12})});
  for (const Case& c : cases) {
    const std::vector<double> expected = scannedCrossings(*c.m, c.a, c.b, 20000);
    ASSERT_GE(expected.size(), 1u) << c.m->family();  // a test of something
    const std::vector<PoseCrossing> found = poseCrossings(*c.m, xyz(), {{0, c.a}, {1, c.b}});
    ASSERT_EQ(found.size(), expected.size()) << c.m->family();
    for (std::size_t k = 0; k < found.size(); ++k) {
      EXPECT_NEAR(found[k].t, expected[k], 1e-9) << c.m->family() << " crossing " << k;
      EXPECT_FALSE(found[k].touch);
      EXPECT_LE((found[k].coordinates - (c.a + found[k].t * (c.b - c.a))).norm(), 1e-9);
    }
    // The same path in ten rows (times 0, 0.1, …): the same crossings.
    std::vector<PoseRow> rows;
    for (int n = 0; n <= 10; ++n) rows.push_back({n / 10.0, c.a + (n / 10.0) * (c.b - c.a)});
    const std::vector<PoseCrossing> again = poseCrossings(*c.m, xyz(), rows);
    ASSERT_EQ(again.size(), expected.size());
    for (std::size_t k = 0; k < again.size(); ++k) EXPECT_NEAR(again[k].t, expected[k], 1e-9);
  }
  // A short path about a pose well clear of the loci.
  const auto m = merlet();
  EXPECT_TRUE(
      poseCrossings(*m, xyz(), {{0, vectorOf({5, 5, 10})}, {2, vectorOf({5.1, 5.2, 12})}}).empty());
}

/// The least positive root of det D_ω along the ray p0 + ρ u of positions (a polynomial of
/// degree `degree` in ρ, fitted exactly from degree + 1 values), or +∞.
double rayRoot(const Mechanism& m, const PoseVector& q0, const Vec3& u, int degree, double scale) {
  Eigen::MatrixXd vandermonde(degree + 1, degree + 1);
  Eigen::VectorXd values(degree + 1);
  for (int k = 0; k <= degree; ++k) {
    const double rho = scale * k;
    PoseVector q = q0;
    for (int j = 0; j < m.positionColumns(); ++j) q[j] += rho * u[j];
    values[k] = detAt(m, q);
    for (int e = 0; e <= degree; ++e) vandermonde(k, e) = std::pow(double(k), e);
  }
  const Eigen::VectorXd coefficients = vandermonde.fullPivLu().solve(values);
  Eigen::PolynomialSolver<double, Eigen::Dynamic> solver;
  solver.compute(coefficients);
  double least = std::numeric_limits<double>::infinity();
  for (const auto& root : solver.roots())
    if (std::abs(root.imag()) <= 1e-9 * (1 + std::abs(root)) && root.real() > 0)
      least = std::min(least, root.real() * scale);
  return least;
}

// Within the positions: the nearest singular position to 3-RPR poses (a conic) and to
// hexapod poses (a cubic surface). The nearest is singular and at the distance given; no ray
// from the pose (7200 in the plane, 20000 over the sphere) meets det D_ω = 0 nearer than the
// lower bound; and the best ray, refined, meets it within 1e-6 of the distance.
TEST(MechanismClearance, WithinThePositionsNoRayFindsANearerSingularPosition) {
  struct Case {
    std::unique_ptr<Mechanism> m;
    PoseVector q;
  };
  std::vector<Case> cases;
  cases.push_back({merlet(), vectorOf({5, 5, 30})});
  cases.push_back({merlet(), vectorOf({3.2, 6.1, -40})});
  cases.push_back({generalHexapod(), vectorOf({10, -20, 420, 5, -8, 12})});
  cases.push_back({generalHexapod(), vectorOf({-40, 30, 380, 20, 10, -30})});
  for (const Case& c : cases) {
    const Mechanism& m = *c.m;
    const PoseClearance clearance = poseClearance(m, xyz(), c.q, ClearanceWithin::Position);
    ASSERT_EQ(clearance.outcome, PoseClearance::Outcome::Found) << m.family();
    const int positions = m.positionColumns();
    EXPECT_NEAR((clearance.nearest - c.q).head(positions).norm(), clearance.distance,
                1e-9 * clearance.distance);
    EXPECT_EQ((clearance.nearest - c.q).tail(m.dof() - positions).norm(), 0);
    EXPECT_LE(std::abs(m.normalisedDetDOmega(m.poseOf(xyz(), clearance.nearest).pose)), 1e-9);
    EXPECT_GE(clearance.lowerBound, clearance.distance - 1e-9 * m.characteristicLength());
    const int rays = positions == 2 ? 7200 : 20000;
    double best = std::numeric_limits<double>::infinity();
    Vec3 bestDirection = Vec3::UnitX();
    for (int n = 0; n < rays; ++n) {
      Vec3 u;
      if (positions == 2) {
        const double a = 2 * std::numbers::pi * n / rays;
        u = Vec3(std::cos(a), std::sin(a), 0);
      } else {  // a Fibonacci sphere
        const double z = 1 - (2 * n + 1.0) / rays, r = std::sqrt(1 - z * z);
        const double a = n * std::numbers::pi * (3 - std::sqrt(5.0));
        u = Vec3(r * std::cos(a), r * std::sin(a), z);
      }
      const double root = rayRoot(m, c.q, u, m.positionDegree(), m.characteristicLength());
      EXPECT_GE(root, clearance.lowerBound - 1e-9 * m.characteristicLength())
          << m.family() << " ray " << u.transpose();
      if (root < best) {
        best = root;
        bestDirection = u;
      }
    }
    // The ray towards the nearest position meets the surface there.
    const Vec3 towards = [&] {
      Vec3 d = Vec3::Zero();
      for (int j = 0; j < positions; ++j) d[j] = clearance.nearest[j] - c.q[j];
      return Vec3(d.normalized());
    }();
    EXPECT_NEAR(rayRoot(m, c.q, towards, m.positionDegree(), m.characteristicLength()),
                clearance.distance, 1e-6 * clearance.distance);
    EXPECT_LE(clearance.distance, best + 1e-9 * m.characteristicLength());
    EXPECT_GE(bestDirection.dot(towards), 0.99) << m.family();
  }
}

// Within the orientations, a planar 3-RPR: the nearest zero of det D_ω in φ against a scan of
// 72000 turns and bisection, on both sides.
TEST(MechanismClearance, WithinTheOrientationsOfA3RprTheNearestTurnIsTheScansNearest) {
  const auto m = merlet();
  for (const PoseVector& q :
       {vectorOf({5, 5, 30}), vectorOf({3.2, 6.1, -40}), vectorOf({4, 2, 25})}) {
    const PoseClearance clearance = poseClearance(*m, xyz(), q, ClearanceWithin::Orientation);
    ASSERT_EQ(clearance.outcome, PoseClearance::Outcome::Found);
    double nearest = std::numeric_limits<double>::infinity();
    for (const double side : {1.0, -1.0}) {
      PoseVector a = q, b = q;
      b[2] += side * 180;
      const std::vector<double> t = scannedCrossings(*m, a, b, 36000);
      if (!t.empty()) nearest = std::min(nearest, radians(180 * t.front()));
    }
    EXPECT_NEAR(clearance.distance, nearest, 1e-9) << q.transpose();
    EXPECT_NEAR(std::abs(clearance.nearest[2] - q[2]), degrees(clearance.distance), 1e-9);
    EXPECT_LE(std::abs(m->normalisedDetDOmega(m->poseOf(xyz(), clearance.nearest).pose)), 1e-9);
  }
}

// Within the orientations, a hexapod: the nearest is singular and at the geodesic angle given,
// settled to 1e-9 rad; 20000 orientations sampled in the ball of the lower bound (half of them
// near its surface) all have det D_ω of the pose's sign.
TEST(MechanismClearance, WithinTheOrientationsOfAHexapodNoNearerOrientationIsSingular) {
  const auto m = generalHexapod();
  std::mt19937 random(23);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uniform;
  const PoseVector q = vectorOf({10, -20, 420, 5, -8, 12});
  const PoseClearance clearance = poseClearance(*m, xyz(), q, ClearanceWithin::Orientation);
  ASSERT_EQ(clearance.outcome, PoseClearance::Outcome::Found);
  const Pose pose = m->poseOf(xyz(), q).pose;
  const Pose nearest = m->poseOf(xyz(), clearance.nearest).pose;
  EXPECT_EQ((clearance.nearest - q).head<3>().norm(), 0);
  EXPECT_NEAR(Eigen::AngleAxisd(nearest.rotation * pose.rotation.transpose()).angle(),
              clearance.distance, 1e-9);
  EXPECT_LE(std::abs(m->normalisedDetDOmega(nearest)), 1e-9);
  EXPECT_GT(clearance.distance, radians(1));  // a test of something
  EXPECT_TRUE(clearance.settled);
  EXPECT_NEAR(clearance.lowerBound, clearance.distance - 1e-9, 1e-15);
  const double sign = m->kinematics(pose).detDOmega > 0 ? 1 : -1;
  for (int n = 0; n < 20000; ++n) {
    const Vec3 u = Vec3(gauss(random), gauss(random), gauss(random)).normalized();
    const double radius =
        clearance.lowerBound * (n % 2 ? 1 - 1e-3 * uniform(random) : std::cbrt(uniform(random)));
    const Pose turned{pose.position, rotationExp(radius * u) * pose.rotation};
    EXPECT_GT(sign * m->kinematics(turned).detDOmega, 0) << "at " << (radius * u).transpose();
  }
}

// A search stopped by its work limit visits exactly that many cells and says so; what it
// certified is a lower bound of what a longer search finds; a limit below one cell is refused.
TEST(MechanismClearance, AWorkLimitStopsTheSearchWithALowerBound) {
  const auto m = generalHexapod();
  const PoseVector q = vectorOf({10, -20, 420, 5, -8, 12});
  const PoseClearance full = poseClearance(*m, xyz(), q, ClearanceWithin::Position);
  ASSERT_TRUE(full.settled);
  const PoseClearance cut = poseClearance(*m, xyz(), q, ClearanceWithin::Position, 1e-9, 50);
  EXPECT_FALSE(cut.settled);
  EXPECT_EQ(cut.cellsVisited, 50);
  EXPECT_LT(cut.lowerBound, full.distance);
  EXPECT_GE(cut.distance, full.distance - 1e-9 * m->characteristicLength());
  EXPECT_THROW(poseClearance(*m, xyz(), q, ClearanceWithin::Position, 1e-9, 0),
               std::invalid_argument);
  // Stopped before it found any zero: none within where it stopped, and not settled.
  const PoseClearance none =
      poseClearance(*merlet(), xyz(), vectorOf({5, 5, 30}), ClearanceWithin::Orientation, 1e-9, 1);
  EXPECT_EQ(none.outcome, PoseClearance::Outcome::NoneWithin);
  EXPECT_FALSE(none.settled);
  EXPECT_EQ(none.cellsVisited, 1);
}

// Fichter's semi-regular hexapod is singular at ±90° of torsion at every height: at 80° of
// torsion its clearance within the orientations is at most 10°, and within the positions at
// 90° of torsion it is zero.
TEST(MechanismClearance, TheSemiRegularHexapodIsWithinTenDegreesOfItsTorsionSingularity) {
  const auto m = findMechanismFamily("gough-stewart")->make(test::semiRegularInput());
  for (const double z : {200.0, 450.0}) {
    const PoseClearance c =
        poseClearance(*m, xyz(), vectorOf({0, 0, z, 0, 0, 80}), ClearanceWithin::Orientation);
    ASSERT_EQ(c.outcome, PoseClearance::Outcome::Found);
    EXPECT_LE(c.distance, radians(10) + 1e-9) << "z " << z;
    EXPECT_GT(c.distance, radians(1)) << "z " << z;
    const PoseClearance at =
        poseClearance(*m, xyz(), vectorOf({0, 0, z, 0, 0, 90}), ClearanceWithin::Position);
    EXPECT_EQ(at.outcome, PoseClearance::Outcome::Found);
    EXPECT_EQ(at.distance, 0);
  }
}

}  // namespace
}  // namespace loci
