/// @file spherical_3rrr.hpp
/// @brief The family `spherical-3rrr`: a platform turned about the mechanism's centre by three
/// legs of two revolute links each, every joint axis through the centre (the Agile Eye of
/// Gosselin & Hamel, wrists, joysticks). Leg i: the actuated joint's axis u_i (base frame); the
/// intermediate joint's axis w_i, at the proximal arc α1_i from u_i, turned about u_i by the
/// actuator's angle θ_i from w0_i; the platform joint's axis v_i = R v0_i, at the distal arc α2
/// from w_i: w_i · v_i = cos α2. Its pose is an orientation, its coordinates the
/// parametrisation's three angles; its actuators θ_i (degrees).
///
/// Each leg's inverse kinematics has two solutions (docs/MATHEMATICS.md, "The spherical 3-RRR"):
/// w_i lies on the cones u_i · w = cos α1_i and v_i · w = cos α2, which meet in two lines or none.
/// With g = u_i · v_i, n = u_i × v_i, p = cos α1_i, q = cos α2, the Gram determinant of
/// (u_i, v_i, w_i) gives det[u_i, v_i, w_i]² = Δ_i = |n|² − p² − q² + 2 g p q, so that
///   C_ii = (u_i × w_i) · v_i = ±√Δ_i,   w_i = ((p − g q) u_i + (q − g p) v_i − C_ii n) / |n|².
/// Working mode "+" for leg i is C_ii > 0. A pose with Δ_i < 0 is out of reach: no w_i exists.
/// Where v_i is along u_i (and the arcs allow it), every w_i on the cone does: the leg is free, its
/// actuator turning without moving the platform (type I, C_ii = 0); its angle and D_ω are then
/// undetermined, NaN, in every working mode.
/// Differentiating w_i · v_i = cos α2 with ẇ_i = θ̇_i u_i × w_i and v̇_i = ω × v_i gives
/// θ̇_i (u_i × w_i) · v_i = ω · (w_i × v_i): C = diag((u_i × w_i) · v_i), D_ω rows (w_i × v_i)ᵀ.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "kinematics/mechanism.hpp"

namespace loci {

struct Spherical3RrrDesign {
  std::array<Vec3, 3> u;   ///< the actuated axes u_i, unit, base frame
  std::array<Vec3, 3> w0;  ///< the intermediate axes at θ_i = 0, unit, base frame
  std::array<Vec3, 3> v0;  ///< the platform's axes, unit, platform frame
  double alpha2Deg = 90;   ///< the distal arc α2 (degrees), w_i · v_i = cos α2
};

/// The Agile Eye in the frames of Bonev, Chablat & Wenger (ICRA 2006): u = x, y, z;
/// w0 = z, x, y; v0 = y, z, x; α1 = α2 = 90°.
Spherical3RrrDesign agileEyeDesign();

/// The symmetric design: base axes on a cone of half-angle γ about −z and platform axes on a cone
/// of half-angle β about +z, both at azimuths 0°, 120°, 240°; w0_i at α1 from u_i towards +z (in
/// the plane of u_i and z). Angles in degrees.
Spherical3RrrDesign symmetricDesign(double alpha1Deg, double alpha2Deg, double betaDeg,
                                    double gammaDeg);

/// Leg i's intermediate axis at actuator angle θ_i (radians): w0_i turned about u_i.
Vec3 intermediateAxis(const Spherical3RrrDesign& design, int leg, double thetaRad);

/// The orientations whose intermediate axes are those of actuators `anglesDeg` (degrees): every
/// assembly mode, of every working mode, by a complete method: w_iᵀ R v0_i = cos α2 are three
/// quadrics in R's unit quaternion, solved all at once (rotation_equations.hpp; eight in ℂ by
/// Bézout), the real ones polished by Newton's method on SO(3) to 1e-13. Modes that meet (two
/// candidates polishing to one rotation) are given once. Throws std::runtime_error when the
/// system has a continuum of solutions.
std::vector<Mat3> spherical3RrrAssemblyModes(const Spherical3RrrDesign& design,
                                             const Vec3& anglesDeg);

/// A design in a working mode: `signs[i]` = +1 where leg i has (u_i × w_i) · v_i > 0, −1 where it
/// is negative.
std::unique_ptr<Mechanism> makeSpherical3Rrr(const Spherical3RrrDesign& design,
                                             const std::array<int, 3>& signs = {1, 1, 1});
MechanismFamily spherical3RrrFamily();

}  // namespace loci
