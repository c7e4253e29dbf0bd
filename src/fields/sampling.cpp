/// @file sampling.cpp
#include "fields/sampling.hpp"

namespace loci {

SampledPlane samplePlane(const Manipulator& m, const Convention& c, const Plane& plane) {
  SampledPlane s{plane, {}};
  for (auto& v : s.values) v.resize(plane.size());
  const int nu = plane.uCount(), nv = plane.vCount();
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const auto all = evaluateAllFields(m, c, plane.angles(plane.u(i), plane.v(j)));
      const std::size_t k = static_cast<std::size_t>(j) * nu + i;
      for (std::size_t f = 0; f < all.size(); ++f) s.values[f][k] = all[f];
    }
  return s;
}

}  // namespace loci
