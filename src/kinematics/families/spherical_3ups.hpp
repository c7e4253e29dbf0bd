/// @file spherical_3ups.hpp
/// @brief The family `spherical-3ups`: the paper's manipulator (Alıcı & Shirinzadeh 2004), a
/// platform on a spherical joint at the base's origin O turned by three prismatic legs from
/// A_i to B_i. Its pose is an orientation, its coordinates the parametrisation's three angles.
#pragma once

#include <memory>

#include "kinematics/manipulator.hpp"
#include "kinematics/mechanism.hpp"

namespace loci {

std::unique_ptr<Mechanism> makeSpherical3Ups(const Manipulator& design);
MechanismFamily spherical3UpsFamily();

/// The geometry of a design of this family (its A_i, B_i), or null for another family's: the
/// fields' samplers draw this family with kernels of their own (fields/sampling.cpp).
const Manipulator* paperDesignOf(const Mechanism& mechanism);

}  // namespace loci
