/// @file common_points.hpp
/// @brief Where the three length level curves of a plane meet: the orientations in the plane with
/// the given actuator lengths — the forward-kinematics solutions that lie in it (the common
/// points of figs. 8–10's curves, which the paper shows without finding).
#pragma once

#include <vector>

#include "fields/refine.hpp"
#include "fields/sampling.hpp"
#include "kinematics/manipulator.hpp"
#include "kinematics/parametrisation.hpp"

namespace loci {

/// The plane points (u, v) (degrees) where L_i = lengths_i for all three i. Seeds: every grid
/// cell across which both L1 − l1 and L2 − l2 change sign (both curves cross it); from each,
/// Newton's method on (L1 − l1, L2 − l2) with the analytic derivatives
/// ∂L_i/∂q_j = −A_iᵀ (∂R/∂q_j) B_i / L_i, kept where it converges to 1e-10 mm within the cell's
/// neighbourhood and L3 is within 1e-6 mm of l3 there; points within 1e-6° are one. A point where
/// the curves are tangent (a singular pose) may be missed; `loci fk` has every mode.
std::vector<Vec2> lengthCommonPoints(const SampledPlane& sampled, const Manipulator& m,
                                     const Parametrisation& c, const Vec3& lengths);

}  // namespace loci
