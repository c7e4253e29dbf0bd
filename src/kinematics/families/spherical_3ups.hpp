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

}  // namespace loci
