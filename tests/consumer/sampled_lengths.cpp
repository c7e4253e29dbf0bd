// The paper's check lengths again, as the samples of L1, L2, L3 at the first grid point of the
// plane θ1 = 30°, θ2 from 130°, θ3 from 230° (xyz): the fields layer's fast sampler.
#include <cstdio>

#include "fields/sampling.hpp"
#include "kinematics/manipulator.hpp"
#include "kinematics/parametrisation.hpp"

int main() {
  const loci::Parametrisation* xyz = loci::findParametrisation("xyz");
  if (xyz == nullptr) {
    std::fprintf(stderr, "no parametrisation xyz\n");
    return 1;
  }
  const loci::Plane plane{
      .axes = {1, 2}, .at = {30}, .uRange = {130, 131}, .vRange = {230, 231}, .step = 1};
  const loci::SampledPlane s = loci::samplePlane(loci::paperManipulator(), *xyz, plane);
  std::printf("sampled L1 = %.4f mm\nsampled L2 = %.4f mm\nsampled L3 = %.4f mm\n",
              s[loci::Field::L1][0], s[loci::Field::L2][0], s[loci::Field::L3][0]);
  return 0;
}
