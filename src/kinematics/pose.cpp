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
  p.detDOmega = p.dOmega.determinant();
  p.detE = p.e.determinant();
  // D = D_ω E (docs/MATHEMATICS.md), so det D = det E · det D_ω: computed so, det D is zero
  // wherever det D_ω or det E is, rather than the rounding of D's own determinant there.
  p.detD = p.detE * p.detDOmega;
  p.conditionNumber = conditionNumber(p.lengths, p.dOmega);
  p.singularity = classifySingularity(m, p.lengths, p.detDOmega, tolerance);
  p.representationSingular = std::abs(p.detE) <= tolerance.determinant;
  return p;
}

}  // namespace loci
