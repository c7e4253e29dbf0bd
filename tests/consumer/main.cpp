// The paper's check (section 5): the actuator lengths of its manipulator at (30°, 130°, 230°),
// xyz convention, 400.1622, 233.9549 and 667.0713 mm.
#include <cstdio>

#include "kinematics/manipulator.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/pose.hpp"

int main() {
  const loci::Parametrisation* xyz = loci::findParametrisation("xyz");
  if (xyz == nullptr) {
    std::fprintf(stderr, "no parametrisation xyz\n");
    return 1;
  }
  const loci::PoseAnalysis pose =
      loci::analysePose(loci::paperManipulator(), *xyz, loci::Vec3(30, 130, 230));
  std::printf("L1 = %.4f mm\nL2 = %.4f mm\nL3 = %.4f mm\n", pose.lengths[0], pose.lengths[1],
              pose.lengths[2]);
  return 0;
}
