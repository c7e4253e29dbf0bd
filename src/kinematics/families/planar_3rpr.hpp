/// @file planar_3rpr.hpp
/// @brief The family `planar-3rpr`: a platform in the plane held by three legs of variable
/// length, each on revolute joints at base point a_i and platform point b_i. Its pose is
/// (x, y, φ): the platform frame's origin (mm) and its turn (degrees) in the base frame.
#pragma once

#include <array>
#include <memory>

#include "kinematics/mechanism.hpp"

namespace loci {

struct Planar3RprDesign {
  std::array<Vec3, 3> base;      ///< a_i in the base frame (mm), z = 0
  std::array<Vec3, 3> platform;  ///< b_i in the platform frame (mm), z = 0
  double characteristicLength;   ///< mm, for normalisedDetDOmega (default: the mean |b_i|)
};

/// Every assembly mode with leg lengths `lengths` (mm): the poses (x, y, φ) in mm and degrees,
/// φ in (−180°, 180°], by a complete method (docs/MATHEMATICS.md, "Forward position of the
/// planar 3-RPR"): for a fixed φ the differences of the legs' equations are linear in (x, y);
/// substituted into the first, they leave one trigonometric polynomial of degree at most 4 in
/// φ, whose roots in tan(φ/2) are the eigenvalues of its companion matrix; the real ones are
/// polished by Newton's method on the three equations. Each mode reproduces the lengths to
/// 1e-9 mm; modes that meet (a type II singularity) are given once. Throws std::runtime_error
/// when the lengths leave a continuum of poses (the polynomial vanishes identically).
std::vector<Vec3> planar3RprAssemblyModes(const Planar3RprDesign& design, const Vec3& lengths);

std::unique_ptr<Mechanism> makePlanar3Rpr(const Planar3RprDesign& design);
MechanismFamily planar3RprFamily();

}  // namespace loci
