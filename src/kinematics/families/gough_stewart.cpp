/// @file gough_stewart.cpp
#include "kinematics/families/gough_stewart.hpp"

#include <algorithm>
#include <cmath>

#include "kinematics/families/prismatic_legs.hpp"

namespace loci {
namespace {

class GoughStewart final : public Mechanism {
 public:
  explicit GoughStewart(const GoughStewartDesign& d) : d_(d) {}

  std::string_view family() const override { return "gough-stewart"; }
  int dof() const override { return 6; }
  std::vector<Quantity> coordinates(const Parametrisation& c) const override {
    std::vector<Quantity> q{
        {"x", "x", Unit::Millimetre}, {"y", "y", Unit::Millimetre}, {"z", "z", Unit::Millimetre}};
    for (const Coordinate& k : c.coordinates)
      q.push_back({std::string(k.key), std::string(k.label), Unit::Degree});
    return q;
  }
  std::vector<Quantity> actuators() const override {
    std::vector<Quantity> a;
    for (int i = 1; i <= 6; ++i)
      a.push_back({"L" + std::to_string(i), "L_{" + std::to_string(i) + "}", Unit::Millimetre});
    return a;
  }
  Capabilities capabilities() const override { return {false, true, true}; }

  // t = (ṗ, ω) = E ċ with E = diag(I, E_angles): the position's rates are ṗ itself.
  PoseAndRates poseOf(const Parametrisation& c, const PoseVector& q) const override {
    const Orientation o = c.orientation(radians(Vec3(q[3], q[4], q[5])));
    PoseAndRates out{{Vec3(q[0], q[1], q[2]), o.rotation}, SquareMatrix::Identity(6, 6)};
    out.e.bottomRightCorner(3, 3) = angularVelocityMap(o);
    return out;
  }
  PoseKinematics kinematics(const Pose& pose) const override {
    return prismaticKinematics(pose, d_.base, d_.platform, false);
  }
  double normalisedDetDOmega(const Pose& pose) const override {
    return hadamardRatio(kinematics(pose).dOmega, 3, d_.characteristicLength);
  }
  double characteristicLength() const override { return d_.characteristicLength; }
  int positionColumns() const override { return 3; }
  SquareMatrix dOmegaRate(const Pose& pose, const PoseVector& twist) const override {
    return prismaticDOmegaRate(pose, d_.base, d_.platform, false, twist);
  }
  RowBounds dOmegaRowBounds(const MotionBound& motion, const SquareMatrix& p) const override {
    return prismaticRowBounds(d_.base, d_.platform, 3, motion, p);
  }
  // The rows are affine in p; written with the moments about the base points, [s_i; a_i × s_i], the
  // p-terms of the last three columns are rows a_i × p, of rank 2, and of the first three rank one:
  // degree 3, a cubic surface (docs/MATHEMATICS.md).
  int positionDegree() const override { return 3; }
  // Rows (s_i, c_i × s_i), s_i = p + c_i − a_i and c_i = R b_i: each affine in R.
  int rotationDegree() const override { return 6; }
  // Rows in mm (2 s_i) and mm² (2 c_i × s_i); C = diag(2 L_i).
  std::string_view detDOmegaUnit() const override { return "mm⁹"; }
  std::string_view detCUnit() const override { return "mm⁶"; }
  DesignInput design() const override {
    return prismaticDesignInput(d_.base, d_.platform, d_.characteristicLength);
  }
  void evaluateRow(const Parametrisation& c, const PoseVector& first, int axis,
                   std::span<const double> values, const PoseBatchOutputs& out) const override {
    const std::optional<RowRotation> turning =
        axis >= 3 ? rowRotation(c, radians(Vec3(first[3], first[4], first[5])), axis - 3)
                  : std::nullopt;
    prismaticRow(
        d_.base, d_.platform, 3, d_.characteristicLength, first, axis, values, out,
        [&](const PoseVector& q) { return GoughStewart::poseOf(c, q); }, turning);
  }
  std::optional<std::string> architecturalSingularity() const override {
    // det D_ω at a spread of poses about the platform's place over the base: its centroid
    // over the base's, a characteristic length up, turned every way.
    Vec3 centre = Vec3::Zero();
    for (int i = 0; i < 6; ++i) centre += (d_.base[i] - d_.platform[i]) / 6;
    const double l = d_.characteristicLength;
    double largest = 0;
    for (int k = 0; k < 64; ++k) {
      const Vec3 p = centre + l * Vec3(0.3 * std::sin(1.3 * k), 0.3 * std::cos(0.7 * k + 1),
                                       1 + 0.3 * std::sin(0.37 * k + 2));
      const Vec3 angles(0.4 * std::sin(0.9 * k), 0.4 * std::cos(1.1 * k), 1.7 * k);
      const Mat3 r = defaultParametrisation().orientation(angles).rotation;
      largest = std::max(largest, std::abs(normalisedDetDOmega({p, r})));
    }
    if (largest > 1e-12) return std::nullopt;
    return "det D_omega is zero at every pose tried: the design is architecturally singular";
  }

 private:
  GoughStewartDesign d_;
};

GoughStewartDesign designOf(const DesignInput& input) {
  GoughStewartDesign d{};
  legPointsOf(input, d.base, d.platform, 3);
  d.characteristicLength = characteristicLengthOf(input, d.platform);
  return d;
}

}  // namespace

std::unique_ptr<Mechanism> makeGoughStewart(const GoughStewartDesign& design) {
  return std::make_unique<GoughStewart>(design);
}

MechanismFamily goughStewartFamily() {
  return {"gough-stewart",
          "the Gough-Stewart platform (6-UPS): six legs of variable length from a_i (base) to "
          "b_i (platform); its pose (x, y, z) and three angles",
          {{"base", 6, 3, true, "a_1 … a_6 in the base frame (mm)", "mm", {}},
           {"platform", 6, 3, true, "b_1 … b_6 in the platform frame (mm)", "mm", {}},
           characteristicLengthKey()},
          {false, true, true},
          nullptr,
          [](const DesignInput& input) { return makeGoughStewart(designOf(input)); }};
}

}  // namespace loci
