/// @file test_assembly_mode_path.cpp
/// @brief A path of a spherical 3-RRR's actuator angles followed by one assembly mode
/// (kinematics/assembly_mode_path.hpp): the actuators of a path of poses, computed by the
/// inverse kinematics, give the poses back; where the poses cross det D_ω = 0 the mode passes a
/// type II singularity, found where det D_ω is zero; where the mode reaches a leg's boundary of
/// reach it changes working mode there (type I).
#include "kinematics/assembly_mode_path.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/families/spherical_3rrr.hpp"
#include "kinematics/parametrisation.hpp"

namespace loci {
namespace {

/// scenes/manipulators/spherical-3rrr-general.toml: axes in no special directions, proximal
/// arcs of 65°, 72° and 58°, a distal arc of 80°.
Spherical3RrrDesign generalDesign() {
  Spherical3RrrDesign d;
  d.u = {Vec3(0.9016, 0.1002, -0.4208).normalized(), Vec3(-0.3478, 0.795, -0.4969).normalized(),
         Vec3(-0.5513, -0.6515, -0.5212).normalized()};
  d.w0 = {Vec3(0.7014, 0.3958, 0.5928).normalized(), Vec3(-0.496, 0.5772, 0.6488).normalized(),
          Vec3(-0.3876, -0.8209, 0.4194).normalized()};
  d.v0 = {Vec3(0.8, 0.05, 0.6).normalized(), Vec3(-0.3, 0.75, 0.59).normalized(),
          Vec3(-0.45, -0.6, 0.66).normalized()};
  d.alpha2Deg = 80;
  return d;
}

struct PosePath {
  std::vector<ActuatorRow> rows;
  std::vector<Mat3> rotations;  ///< of the poses whose actuators the rows are
};

/// ZYX angles (θ1 from `from` to `to`, θ2 and θ3 fixed) in working mode `mode`, `n` steps, t from
/// 0 to 1: the rows of their actuators (every pose in the mode's reach).
PosePath posePath(const Mechanism& design, const char* mode, double from, double to, double t2,
                  double t3, int n) {
  const Parametrisation& c = *findParametrisation("zyx");
  const auto m = design.inWorkingMode(mode);
  PosePath p;
  for (int k = 0; k <= n; ++k) {
    PoseVector q(3);
    q << from + (to - from) * k / n, t2, t3;
    const Pose pose = m->poseOf(c, q).pose;
    const PoseKinematics kinematics = m->kinematics(pose);
    EXPECT_TRUE(kinematics.reachable) << q.transpose();
    p.rows.push_back({static_cast<double>(k) / n, kinematics.actuators});
    p.rotations.push_back(pose.rotation);
  }
  return p;
}

/// The mode, among those at the first row, whose pose is `rotation`.
int modeOf(const Mechanism& m, const Parametrisation& c, const PoseVector& actuators,
           const Mat3& rotation) {
  const std::vector<PoseVector> modes = m.assemblyModes(c, actuators);
  for (std::size_t k = 0; k < modes.size(); ++k)
    if ((m.poseOf(c, modes[k]).pose.rotation - rotation).norm() < 1e-9) return static_cast<int>(k);
  return -1;
}

/// The actuators at t of rows interpolated linearly.
PoseVector actuatorsAt(const std::vector<ActuatorRow>& rows, double t) {
  std::size_t k = 0;
  while (k + 2 < rows.size() && rows[k + 1].t < t) ++k;
  const double f = (t - rows[k].t) / (rows[k + 1].t - rows[k].t);
  return rows[k].actuators + f * (rows[k + 1].actuators - rows[k].actuators);
}

// Away from singularities the followed mode is the path of poses itself, at every row to 1e-9,
// in working mode +++ throughout.
TEST(AssemblyModePath, TheActuatorsOfAPathOfPosesGiveThePosesBack) {
  const Parametrisation& c = *findParametrisation("zyx");
  const auto m = makeSpherical3Rrr(generalDesign());
  const PosePath path = posePath(*m, "+++", -20, 20, 10, 20, 40);
  const int mode = modeOf(*m, c, path.rows.front().actuators, path.rotations.front());
  ASSERT_GE(mode, 0);
  const ActuatorPathReport r = followAssemblyMode(*m, c, path.rows, mode);
  EXPECT_TRUE(r.events.empty());
  ASSERT_EQ(r.coordinates.size(), path.rows.size());
  for (std::size_t k = 0; k < r.coordinates.size(); ++k) {
    EXPECT_LE((m->poseOf(c, r.coordinates[k]).pose.rotation - path.rotations[k]).norm(), 1e-9)
        << "row " << k;
    EXPECT_EQ(r.workingModes[k], "+++") << "row " << k;
  }
  // The mode asked by working mode: the same pose is one of +++'s.
  EXPECT_EQ(assemblyModeCount(*m, c, path.rows.front().actuators, "+++") +
                assemblyModeCount(*m, c, path.rows.front().actuators, "---") +
                assemblyModeCount(*m, c, path.rows.front().actuators, "-++") +
                assemblyModeCount(*m, c, path.rows.front().actuators, "++-") +
                assemblyModeCount(*m, c, path.rows.front().actuators, "+-+") +
                assemblyModeCount(*m, c, path.rows.front().actuators, "+--") +
                assemblyModeCount(*m, c, path.rows.front().actuators, "-+-") +
                assemblyModeCount(*m, c, path.rows.front().actuators, "--+"),
            assemblyModeCount(*m, c, path.rows.front().actuators));
}

// Poses of working mode --- that cross det D_ω = 0: the followed mode passes the singularity,
// once, where det D_ω of its pose is zero to 1e-6 (its scale: 1) and its actuators are the path's
// there, and ends at the path's last pose.
TEST(AssemblyModePath, AModeCrossingDetDOmegaZeroPassesATypeIISingularity) {
  const Parametrisation& c = *findParametrisation("zyx");
  const auto m = makeSpherical3Rrr(generalDesign());
  const PosePath path = posePath(*m, "---", -40, -30, -60, -180, 20);
  const auto inMode = m->inWorkingMode("---");
  // The poses' det D_ω changes sign once along them.
  int changes = 0;
  for (std::size_t k = 0; k + 1 < path.rows.size(); ++k) {
    const double a = inMode->kinematics({Vec3::Zero(), path.rotations[k]}).detDOmega;
    const double b = inMode->kinematics({Vec3::Zero(), path.rotations[k + 1]}).detDOmega;
    changes += (a > 0) != (b > 0);
  }
  ASSERT_EQ(changes, 1);
  const int mode = modeOf(*m, c, path.rows.front().actuators, path.rotations.front());
  ASSERT_GE(mode, 0);
  const ActuatorPathReport r = followAssemblyMode(*m, c, path.rows, mode);
  ASSERT_EQ(r.events.size(), 1u);
  const AssemblyModeEvent& e = r.events.front();
  EXPECT_EQ(e.kind, AssemblyModeEvent::Kind::TypeII);
  const Pose at = m->poseOf(c, e.coordinates).pose;
  EXPECT_LE(std::abs(inMode->kinematics(at).detDOmega), 1e-6);
  EXPECT_LE((inMode->kinematics(at).actuators - actuatorsAt(path.rows, e.t)).norm(), 1e-6);
  EXPECT_LE((m->poseOf(c, r.coordinates.back()).pose.rotation - path.rotations.back()).norm(),
            1e-9);
}

// From the first row of the same actuators the mode in working mode -++ reaches leg 3's boundary
// of reach and goes on in -+-: a type I event, where leg 3's margin of reach is zero to 1e-7.
TEST(AssemblyModePath, AModeReachingALegsBoundaryChangesWorkingMode) {
  const Parametrisation& c = *findParametrisation("zyx");
  const auto m = makeSpherical3Rrr(generalDesign());
  const PosePath path = posePath(*m, "---", -40, -30, -60, -180, 20);
  ASSERT_EQ(assemblyModeCount(*m, c, path.rows.front().actuators, "-++"), 1);
  const ActuatorPathReport r = followAssemblyMode(*m, c, path.rows, 0, "-++");
  EXPECT_EQ(r.workingModes.front(), "-++");
  EXPECT_EQ(r.workingModes.back(), "-+-");
  ASSERT_EQ(r.events.size(), 1u);
  const AssemblyModeEvent& e = r.events.front();
  EXPECT_EQ(e.kind, AssemblyModeEvent::Kind::TypeI);
  EXPECT_EQ(e.leg, 3);
  EXPECT_EQ(e.workingMode, "-+-");
  const Pose at = m->poseOf(c, e.coordinates).pose;
  EXPECT_LE(std::abs(m->reachRate(2, at, Vec3::Zero()).value), 1e-7);
  EXPECT_LE(
      (m->inWorkingMode("-+-")->kinematics(at).actuators - actuatorsAt(path.rows, e.t)).norm(),
      1e-4);
}

}  // namespace
}  // namespace loci
