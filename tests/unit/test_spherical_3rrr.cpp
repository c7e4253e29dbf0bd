/// @file test_spherical_3rrr.cpp
/// @brief The spherical 3-RRR (kinematics/families/spherical_3rrr.hpp) against computations of
/// its own: the inverse kinematics solved here from the constraint equation in θ_i
/// (A cos θ + B sin θ = cos α2 − C0, by atan2 and acos), the Jacobians against central
/// differences of it on SO(3), the Agile Eye's closed form det D_ω · det C = r11 r22 r33 +
/// r13 r21 r32 (Bonev, Chablat & Wenger 2006), and the forward kinematics back to every pose.
#include "kinematics/families/spherical_3rrr.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include "family_designs.hpp"
#include "kinematics/mechanism.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/rotation.hpp"

namespace loci {
namespace {

const std::vector<std::string> kModes{"+++", "++-", "+-+", "+--", "-++", "-+-", "--+", "---"};

std::array<int, 3> signsOf(const std::string& mode) {
  return {mode[0] == '+' ? 1 : -1, mode[1] == '+' ? 1 : -1, mode[2] == '+' ? 1 : -1};
}

/// Leg i's actuator angle in working mode `sign` (radians), solved from the constraint
/// w(θ) · v = cos α2, w(θ) = p u + cos θ w⊥ + sin θ (u × w0) with w⊥ = w0 − p u: A cos θ +
/// B sin θ = cos α2 − p (u · v), A = w⊥ · v, B = (u × w0) · v; of its two roots the one with
/// sign((u × w) · v) = sign. Nothing where |cos α2 − p (u · v)| > √(A² + B²).
std::optional<double> legAngle(const Spherical3RrrDesign& d, int i, int sign, const Mat3& r) {
  const Vec3 v = r * d.v0[i];
  const double p = d.u[i].dot(d.w0[i]);
  const Vec3 across = d.w0[i] - p * d.u[i], normal = d.u[i].cross(d.w0[i]);
  const double a = across.dot(v), b = normal.dot(v);
  const double rhs = std::cos(d.alpha2Deg * std::numbers::pi / 180) - p * d.u[i].dot(v);
  const double radius = std::hypot(a, b);
  if (std::abs(rhs) > radius) return std::nullopt;
  const double base = std::atan2(b, a), spread = std::acos(rhs / radius);
  for (const double theta : {base + spread, base - spread}) {
    const Vec3 w = p * d.u[i] + std::cos(theta) * across + std::sin(theta) * normal;
    if ((d.u[i].cross(w).dot(v) > 0) == (sign > 0)) return theta;
  }
  return std::nullopt;
}

/// The difference of two angles (degrees) in (−180°, 180°].
double angleGap(double a, double b) {
  return std::remainder(a - b, 360.0);
}

/// The angle of Aᵀ B, from |A − B|_F = 2√2 sin(angle / 2): accurate at small angles (where the
/// trace's acos is not, below 1e-8).
double rotationDistance(const Mat3& a, const Mat3& b) {
  return 2 * std::asin(std::min(1.0, (a - b).norm() / (2 * std::sqrt(2.0))));
}

// The inverse kinematics, C and D_ω against those built here from the constraint equation alone,
// for random designs, orientations and every working mode.
TEST(Spherical3Rrr, InverseKinematicsAgreesWithTheConstraintSolvedForTheAngle) {
  std::mt19937 random(11);
  int compared = 0, outOfReach = 0;
  for (int n = 0; n < 400; ++n) {
    const Spherical3RrrDesign d = test::randomSpherical3RrrDesign(random);
    const Mat3 r = test::randomRotationFrom(random);
    const std::string& mode = kModes[static_cast<std::size_t>(n % 8)];
    const auto m = makeSpherical3Rrr(d, signsOf(mode));
    const PoseKinematics k = m->kinematics({Vec3::Zero(), r});
    std::array<std::optional<double>, 3> theta;
    bool reachable = true;
    for (int i = 0; i < 3; ++i) {
      theta[i] = legAngle(d, i, signsOf(mode)[i], r);
      reachable = reachable && theta[i].has_value();
    }
    ASSERT_EQ(k.reachable, reachable) << "design " << n;
    if (!reachable) {
      ++outOfReach;
      EXPECT_TRUE(std::isnan(k.detDOmega) && std::isnan(k.detC) && k.c.hasNaN());
      for (int i = 0; i < 3; ++i)  // the legs that do reach keep their angles
        EXPECT_EQ(std::isnan(k.actuators[i]), !theta[i].has_value());
      continue;
    }
    ++compared;
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(std::abs(angleGap(k.actuators[i], *theta[i] * 180 / std::numbers::pi)), 1e-9);
      const Vec3 w = intermediateAxis(d, i, *theta[i]), v = r * d.v0[i];
      EXPECT_NEAR(k.c(i, i), d.u[i].cross(w).dot(v), 1e-10);
      EXPECT_LE((k.dOmega.row(i).transpose() - w.cross(v)).norm(), 1e-10);
    }
    EXPECT_NEAR(k.detDOmega, k.dOmega.determinant(), 1e-15);
    EXPECT_NEAR(k.detC, k.c.diagonal().prod(), 1e-15);
    // Each row w_i × v_i is sin α2 long: Hadamard's bound sin³ α2, the normalised one within 1.
    const double sine = std::sin(d.alpha2Deg * std::numbers::pi / 180);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(k.dOmega.row(i).norm(), sine, 1e-12);
    const double normalised = m->normalisedDetDOmega({Vec3::Zero(), r});
    EXPECT_NEAR(normalised, k.detDOmega / (sine * sine * sine), 1e-12);
    EXPECT_LE(std::abs(normalised), 1 + 1e-12);
  }
  EXPECT_GT(compared, 80);  // both outcomes occur among random designs
  EXPECT_GT(outOfReach, 80);
}

// C θ̇ = D_ω ω with θ̇ from central differences of the angles along R ← exp(h e_j) R, in every
// working mode, at orientations each mode reaches.
TEST(Spherical3Rrr, TheJacobiansAgreeWithCentralDifferencesInEveryWorkingMode) {
  std::mt19937 random(5);
  int checked = 0;
  for (int n = 0; n < 400; ++n) {
    const Spherical3RrrDesign d = test::randomSpherical3RrrDesign(random);
    const Mat3 r = test::randomRotationFrom(random);
    for (const std::string& mode : kModes) {
      const auto m = makeSpherical3Rrr(d, signsOf(mode));
      const PoseKinematics k = m->kinematics({Vec3::Zero(), r});
      // Away from the workspace's boundary, where θ̇ is finite.
      if (!k.reachable || k.c.diagonal().cwiseAbs().minCoeff() < 0.05) continue;
      ++checked;
      for (int j = 0; j < 3; ++j) {
        const double h = 1e-6;
        const Vec3 step = h * Vec3::Unit(j);
        const PoseKinematics up = m->kinematics({Vec3::Zero(), rotationExp(step) * r});
        const PoseKinematics down = m->kinematics({Vec3::Zero(), rotationExp(-step) * r});
        ASSERT_TRUE(up.reachable && down.reachable);
        Vec3 rate;
        for (int i = 0; i < 3; ++i)
          rate[i] = angleGap(up.actuators[i], down.actuators[i]) * std::numbers::pi / 180 / (2 * h);
        const Vec3 predicted = k.dOmega * Vec3::Unit(j), actual = k.c * rate;
        EXPECT_LE((predicted - actual).norm(), 1e-6) << mode << " design " << n << " axis " << j;
      }
    }
  }
  EXPECT_GT(checked, 800);
}

// The Agile Eye (Bonev, Chablat & Wenger 2006): det D_ω · det C = r11 r22 r33 + r13 r21 r32 in
// every working mode, factor +1, at 1000 random orientations.
TEST(Spherical3Rrr, TheAgileEyesDeterminantsMultiplyToTheClosedForm) {
  std::mt19937 random(2006);
  double worst = 0;
  for (int n = 0; n < 1000; ++n) {
    const Mat3 r = test::randomRotationFrom(random);
    const double closed = r(0, 0) * r(1, 1) * r(2, 2) + r(0, 2) * r(1, 0) * r(2, 1);
    for (const std::string& mode : kModes) {
      const PoseKinematics k =
          makeSpherical3Rrr(agileEyeDesign(), signsOf(mode))->kinematics({Vec3::Zero(), r});
      ASSERT_TRUE(k.reachable);  // α1 = α2 = 90°: Δ_i = |u_i × v_i|², every orientation
      worst = std::max(worst, std::abs(k.detDOmega * k.detC - closed));
    }
  }
  EXPECT_LE(worst, 1e-12);
}

// det D_ω by the legs' square roots (Mechanism::typeIIRadicals): det D_ω · Π |u_i × v_i|² equals
// Σ_S (Π_{i∈S} C_ii) T_S, with the C_ii and det D_ω of the inverse kinematics, and the Δ_i are
// the legs' margins of reach, for random designs, orientations and every working mode.
TEST(Spherical3Rrr, DetDOmegaByTheLegsSquareRootsIsItsDeterminant) {
  std::mt19937 random(57);
  int checked = 0;
  double worst = 0, worstRadicand = 0;
  for (int n = 0; n < 300; ++n) {
    const Spherical3RrrDesign d = test::randomSpherical3RrrDesign(random);
    const Mat3 r = test::randomRotationFrom(random);
    const Pose pose{Vec3::Zero(), r};
    for (const std::string& mode : kModes) {
      const auto m = makeSpherical3Rrr(d, signsOf(mode));
      ASSERT_EQ(m->typeIIRadicalForm().legs, 3);
      std::array<double, 3> radicands;
      std::array<double, 8> terms;
      m->typeIIRadicals(pose, radicands, terms);
      for (int i = 0; i < 3; ++i)
        worstRadicand = std::max(
            worstRadicand, std::abs(radicands[i] - m->reachRate(i, pose, Vec3::Zero()).value));
      const PoseKinematics k = m->kinematics(pose);
      if (!k.reachable) continue;
      double sum = 0, norms = 1;
      for (int s = 0; s < 8; ++s) {
        double product = terms[s];
        for (int i = 0; i < 3; ++i)
          if (s & (1 << i)) product *= k.c(i, i);
        sum += product;
      }
      for (int i = 0; i < 3; ++i) norms *= d.u[i].cross(r * d.v0[i]).squaredNorm();
      worst = std::max(worst, std::abs(k.detDOmega * norms - sum));
      ++checked;
    }
  }
  EXPECT_GE(checked, 400);
  EXPECT_LE(worst, 1e-13);
  EXPECT_LE(worstRadicand, 1e-15);
  EXPECT_EQ(makeSpherical3Rrr(agileEyeDesign(), {1, 1, 1})->typeIIRadicalForm().termDegree, 6);
}

// At the identity the Agile Eye's w_i are ±(u_i × v_i): in "---" they are w0 (θ = 0), in "+++"
// the opposite (θ = 180°).
TEST(Spherical3Rrr, TheAgileEyesHomePoseIsModeMinusMinusMinusAtZero) {
  const Mat3 identity = Mat3::Identity();
  const PoseKinematics minus =
      makeSpherical3Rrr(agileEyeDesign(), {-1, -1, -1})->kinematics({Vec3::Zero(), identity});
  const PoseKinematics plus =
      makeSpherical3Rrr(agileEyeDesign(), {1, 1, 1})->kinematics({Vec3::Zero(), identity});
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(minus.actuators[i], 0, 1e-12);
    EXPECT_NEAR(minus.c(i, i), -1, 1e-15);
    EXPECT_NEAR(plus.actuators[i], 180, 1e-12);
    EXPECT_NEAR(plus.c(i, i), 1, 1e-15);
  }
  EXPECT_NEAR(minus.detDOmega, -1, 1e-15);  // rows (w0_i × v0_i) = −x, −y, −z
  EXPECT_NEAR(plus.detDOmega, 1, 1e-15);
}

// The modes of the angles of a random pose contain that pose, to 1e-9 rad, for random designs
// and all eight working modes; every mode reproduces the angles in the working mode it is in.
TEST(Spherical3Rrr, ForwardKinematicsFindsEveryPoseOfItsAngles) {
  std::mt19937 random(94);
  int roundTrips = 0;
  double worst = 0;
  for (int n = 0; n < 400; ++n) {
    const Spherical3RrrDesign d = test::randomSpherical3RrrDesign(random);
    const Mat3 r = test::randomRotationFrom(random);
    const std::string& mode = kModes[static_cast<std::size_t>(n % 8)];
    const PoseKinematics k = makeSpherical3Rrr(d, signsOf(mode))->kinematics({Vec3::Zero(), r});
    if (!k.reachable) continue;
    ++roundTrips;
    const std::vector<Mat3> modes =
        spherical3RrrAssemblyModes(d, Vec3(k.actuators[0], k.actuators[1], k.actuators[2]));
    ASSERT_LE(modes.size(), 8u);
    double nearest = 4;
    for (const Mat3& found : modes) {
      nearest = std::min(nearest, rotationDistance(found, r));
      // Each mode meets the three constraints with the angles' intermediate axes.
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(
            intermediateAxis(d, i, k.actuators[i] * std::numbers::pi / 180).dot(found * d.v0[i]),
            std::cos(d.alpha2Deg * std::numbers::pi / 180), 1e-12);
    }
    worst = std::max(worst, nearest);
    EXPECT_LE(nearest, 1e-9) << "design " << n << " mode " << mode;
  }
  EXPECT_GT(roundTrips, 80);
  RecordProperty("worst_round_trip_rad", std::to_string(worst));
}

// The sampler's row (v_i linear in the row's cos and sin, no rotation formed) gives what the
// per-pose kinematics gives, NaN out of reach, for a product parametrisation and the rotation
// vector.
TEST(Spherical3Rrr, TheRowSamplerAgreesWithThePerPoseKinematics) {
  const auto m = makeSpherical3Rrr(symmetricDesign(60, 80, 40, 50), {1, -1, 1});
  std::vector<double> values;
  for (int k = 0; k < 181; ++k) values.push_back(-180 + 2.0 * k);
  int reachable = 0, outOfReach = 0;
  for (const char* name : {"zyx", "rotvec"}) {
    const Parametrisation& c = *findParametrisation(name);
    for (int axis = 0; axis < 3; ++axis) {
      PoseVector first(3);
      first << 20, -35, 50;
      std::vector<double> det(values.size()), detC(values.size()), a2(values.size());
      PoseBatchOutputs out;
      out.detDOmega = det.data();
      out.detC = detC.data();
      out.actuators[1] = a2.data();
      m->evaluateRow(c, first, axis, values, out);
      for (std::size_t k = 0; k < values.size(); ++k) {
        PoseVector q = first;
        q[axis] = values[k];
        const PoseKinematics expected = m->kinematics(m->poseOf(c, q).pose);
        if (!expected.reachable) {
          ++outOfReach;
          EXPECT_TRUE(std::isnan(det[k]) && std::isnan(detC[k]) && std::isnan(a2[k]));
          continue;
        }
        ++reachable;
        EXPECT_NEAR(det[k], expected.detDOmega, 1e-12) << name << " axis " << axis;
        EXPECT_NEAR(detC[k], expected.detC, 1e-12);
        EXPECT_LE(std::abs(angleGap(a2[k], expected.actuators[1])), 1e-9);
      }
    }
  }
  EXPECT_GT(reachable, 300);
  EXPECT_GT(outOfReach, 100);
}

// The symmetric preset with β = γ = atan √2 (54.7356°) and α1 = α2 = 90° is orthogonal, as the
// Agile Eye: its base axes are mutually perpendicular, and w0_i is perpendicular to u_i.
TEST(Spherical3Rrr, TheSymmetricPresetAtTheMagicAngleIsOrthogonal) {
  const double magic = std::atan(std::sqrt(2.0)) * 180 / std::numbers::pi;
  const Spherical3RrrDesign d = symmetricDesign(90, 90, magic, magic);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(d.u[i].dot(d.u[(i + 1) % 3]), 0, 1e-15);
    EXPECT_NEAR(d.v0[i].dot(d.v0[(i + 1) % 3]), 0, 1e-15);
    EXPECT_NEAR(d.u[i].dot(d.w0[i]), 0, 1e-15);
    EXPECT_GT(d.w0[i].z(), d.u[i].z());  // towards +z
    EXPECT_NEAR(d.u[i].z(), -std::cos(magic * std::numbers::pi / 180), 1e-15);
  }
  // A general symmetric design: w0_i at α1 from u_i.
  const Spherical3RrrDesign g = symmetricDesign(50, 75, 30, 40);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(std::acos(g.u[i].dot(g.w0[i])) * 180 / std::numbers::pi, 50, 1e-12);
}

TEST(Spherical3Rrr, WorkingModesAreNamedOneCharacterALeg) {
  const auto m = makeSpherical3Rrr(agileEyeDesign());
  EXPECT_EQ(m->workingMode(), "+++");
  EXPECT_EQ(workingModesOf(*m), kModes);
  EXPECT_EQ(m->inWorkingMode("+-+")->workingMode(), "+-+");
  for (const char* bad : {"++", "+-+-", "+x+", "", "−++"})
    EXPECT_THROW(m->inWorkingMode(bad), std::invalid_argument) << bad;
  try {
    m->inWorkingMode("+ +");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "working mode \"+ +\": expected three characters, each '+' or '-', one a leg "
                 "(\"+++\" … \"---\"; '+' where (u_i x w_i) . v_i > 0)");
  }
}

DesignInput generalInput() {
  DesignInput in;
  in.points["u"] = {Vec3(1, 0, 0), Vec3(0, 2, 0), Vec3(0, 0, 1)};
  in.points["w0"] = {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  in.points["v0"] = {Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 0, 0)};
  in.numbers["alpha2"] = 90;
  return in;
}

// A file's keys: the general form (directions normalised), the presets, and each wrong key named.
TEST(Spherical3Rrr, DesignsFromAFilesKeys) {
  const MechanismFamily& family = *findMechanismFamily("spherical-3rrr");
  // The general form with the Agile Eye's axes (one of them not of unit length) is the preset.
  DesignInput preset;
  preset.words["geometry"] = "agile-eye";
  std::mt19937 random(1);
  const Mat3 r = test::randomRotationFrom(random);
  const PoseKinematics a = family.make(generalInput())->kinematics({Vec3::Zero(), r});
  const PoseKinematics b = family.make(preset)->kinematics({Vec3::Zero(), r});
  EXPECT_LE((a.dOmega - b.dOmega).norm(), 1e-15);
  const auto expectKey = [&](const DesignInput& in, const std::string& key,
                             const std::string& message) {
    try {
      family.make(in);
      FAIL() << "accepted, expected a fault in " << key;
    } catch (const DesignError& e) {
      EXPECT_EQ(e.key(), key);
      EXPECT_EQ(std::string(e.what()), message);
    }
  };
  DesignInput noV0 = generalInput();
  noV0.points.erase("v0");
  expectKey(noV0, "v0", "needs `v0` (three directions), or a `geometry` preset");
  DesignInput zero = generalInput();
  zero.points["w0"][1] = Vec3::Zero();
  expectKey(zero, "w0", "`w0` row 2 is the zero vector: each row is an axis' direction");
  DesignInput along = generalInput();
  along.points["w0"][2] = Vec3(0, 0, -3);
  expectKey(along, "w0",
            "leg 3: w0 is along u, so the actuator turns the intermediate axis about itself (the "
            "proximal arc alpha1 is 0° or 180°)");
  DesignInput extra = preset;
  extra.numbers["alpha2"] = 80;
  expectKey(extra, "alpha2", "is not taken with geometry = \"agile-eye\", which gives the design");
  DesignInput symmetric;
  symmetric.words["geometry"] = "symmetric";
  symmetric.numbers = {{"alpha1", 60}, {"alpha2", 90}, {"beta", 30}};
  expectKey(symmetric, "gamma", "geometry = \"symmetric\" needs `gamma` (degrees)");
  symmetric.numbers["gamma"] = 180;
  expectKey(symmetric, "gamma", "must be in (0°, 180°), got 180°");
  DesignInput flat = generalInput();
  flat.numbers["alpha2"] = 0;
  expectKey(flat, "alpha2", "must be in (0°, 180°), got 0°");
  DesignInput stray = generalInput();
  stray.numbers["beta"] = 10;
  expectKey(stray, "beta", "is for geometry = \"symmetric\" only");
}

}  // namespace
}  // namespace loci
