/// @file common_points.cpp
#include "fields/common_points.hpp"

#include <Eigen/LU>
#include <cmath>

#include "kinematics/inverse_position.hpp"

namespace loci {
namespace {

/// L − l at plane point (u, v) (degrees) and its derivatives in u and v (mm per degree).
struct LengthsAt {
  Vec3 miss;
  Eigen::Matrix<double, 3, 2> slope;
};

LengthsAt lengthsAt(const Manipulator& m, const Parametrisation& c, const Plane& p,
                    const Vec3& lengths, const Vec2& uv) {
  const Orientation o = c.orientation(radians(p.angles(uv[0], uv[1])));
  LengthsAt at{actuatorLengths(m, o.rotation) - lengths, {}};
  for (int i = 0; i < 3; ++i) {
    const double length = at.miss[i] + lengths[i];
    for (int k = 0; k < 2; ++k) {
      const int axis = k == 0 ? p.uAxis() : p.vAxis();
      at.slope(i, k) = -m.base[i].dot(o.derivative[axis] * m.platform[i]) / length * radians(1.0);
    }
  }
  return at;
}

}  // namespace

std::vector<Vec2> lengthCommonPoints(const SampledPlane& sampled, const Manipulator& m,
                                     const Parametrisation& c, const Vec3& lengths) {
  const Plane& p = sampled.plane;
  const std::vector<double>& l1 = sampled[Field::L1];
  const std::vector<double>& l2 = sampled[Field::L2];
  const int nu = p.uCount(), nv = p.vCount();
  const auto changes = [&](const std::vector<double>& f, double level, int i, int j) {
    const auto above = [&](int a, int b) { return f[a + nu * b] >= level; };
    const bool first = above(i, j);
    return first != above(i + 1, j) || first != above(i, j + 1) || first != above(i + 1, j + 1);
  };
  std::vector<Vec2> found;
  for (int j = 0; j + 1 < nv; ++j)
    for (int i = 0; i + 1 < nu; ++i) {
      if (!changes(l1, lengths[0], i, j) || !changes(l2, lengths[1], i, j)) continue;
      Vec2 uv(p.u(i) + 0.5 * p.uSpacing(), p.v(j) + 0.5 * p.vSpacing());
      const Vec2 seed = uv;
      bool converged = false;
      for (int step = 0; step < 30 && !converged; ++step) {
        const LengthsAt at = lengthsAt(m, c, p, lengths, uv);
        const Eigen::Matrix2d jacobian = at.slope.topRows<2>();
        if (!(std::abs(jacobian.determinant()) > 0)) break;
        uv -= jacobian.inverse() * at.miss.head<2>();
        converged = at.miss.head<2>().cwiseAbs().maxCoeff() <= 1e-10 * (1 + lengths.norm());
      }
      const double reach = 3 * std::max(p.uSpacing(), p.vSpacing());
      if (!converged || (uv - seed).cwiseAbs().maxCoeff() > reach) continue;
      if (uv[0] < p.uRange[0] || uv[0] > p.uRange[1] || uv[1] < p.vRange[0] || uv[1] > p.vRange[1])
        continue;
      if (std::abs(lengthsAt(m, c, p, lengths, uv).miss[2]) > 1e-6) continue;
      const bool known = std::any_of(found.begin(), found.end(), [&](const Vec2& other) {
        return (other - uv).cwiseAbs().maxCoeff() <= 1e-6;
      });
      if (!known) found.push_back(uv);
    }
  return found;
}

}  // namespace loci
