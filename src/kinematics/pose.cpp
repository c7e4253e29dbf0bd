/// @file pose.cpp
#include "kinematics/pose.hpp"

#include <cmath>

#include "kinematics/dexterity.hpp"
#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"

namespace loci {

PoseAnalysis analysePose(const Manipulator& m, const Parametrisation& convention,
                         const Vec3& anglesDeg, const SingularityTolerance& tolerance) {
  PoseAnalysis p;
  p.anglesDeg = anglesDeg;
  p.orientation = orientation(convention, radians(anglesDeg));
  p.lengths = actuatorLengths(m, p.orientation.rotation);
  p.c = jacobianC(p.lengths);
  p.d = jacobianD(m, p.orientation);
  p.dOmega = jacobianDOmega(m, p.orientation.rotation);
  p.e = angularVelocityMap(p.orientation);
  p.detC = determinantC(p.lengths);
  p.detD = p.d.determinant();
  p.detDOmega = p.dOmega.determinant();
  p.detE = p.e.determinant();
  p.conditionNumber = conditionNumber(p.lengths, p.dOmega);
  p.singularity = classifySingularity(m, p.lengths, p.detDOmega, tolerance);
  p.representationSingular = std::abs(p.detE) <= tolerance.determinant;
  return p;
}

}  // namespace loci
