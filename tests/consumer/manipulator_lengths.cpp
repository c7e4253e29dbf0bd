// A manipulator file read by the installed reader (loci::manipulator_file), and its actuator
// lengths at (30°, 130°, 230°), xyz convention: for the paper's file, 400.1622, 233.9549 and
// 667.0713 mm. A bad file is reported with the reader's message (file:line:column), exit 2.
#include <cstdio>

#include "io/input_error.hpp"
#include "io/manipulator_file.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/pose.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: manipulator_lengths FILE.toml\n");
    return 2;
  }
  try {
    const loci::Manipulator m = loci::loadManipulatorFile(argv[1]);
    const loci::PoseAnalysis pose =
        loci::analysePose(m, *loci::findParametrisation("xyz"), loci::Vec3(30, 130, 230));
    std::printf("L1 = %.4f mm\nL2 = %.4f mm\nL3 = %.4f mm\n", pose.lengths[0], pose.lengths[1],
                pose.lengths[2]);
  } catch (const loci::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
