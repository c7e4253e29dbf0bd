/// @file test_statements.cpp
/// @brief What a panel says in words: a field zero everywhere and why, a level not reached.
#include <gtest/gtest.h>

#include "figure/statements.hpp"
#include "figure/titles.hpp"
#include "kinematics/families/spherical_3ups.hpp"

#include <algorithm>
#include <array>

namespace loci {
namespace {

/// The paper's design, as a mechanism.
const Mechanism& paper() {
  static const std::unique_ptr<Mechanism> m = makeSpherical3Ups(paperManipulator());
  return *m;
}

SampledPlane plane(const Manipulator& m, int fixedAxis, double fixedDeg) {
  Plane p;
  p.fix(fixedAxis, fixedDeg);
  p.step = 10;
  return samplePlane(m, defaultParametrisation(), p);
}

TEST(Statements, NothingToSayForAnOrdinaryPlane) {
  const SampledPlane s = plane(paperManipulator(), 0, 60);
  for (Field f : kAllFields)
    EXPECT_FALSE(zeroEverywhereStatement(f, s, *makeSpherical3Ups(paperManipulator())))
        << fieldName(f);
  EXPECT_FALSE(unreachedLevelStatement(Field::L1, 400.1622, s, paper()));
  EXPECT_FALSE(unreachedLevelStatement(Field::DetD, 0, s, paper()));
}

// θ2 = 90° for xyz: det E = cos θ2 vanishes on the whole plane, and det D with it; the
// manipulator is not to blame.
TEST(Statements, APlaneWhereOnlyTheParametrisationIsSingular) {
  const SampledPlane s = plane(paperManipulator(), 1, 90);
  EXPECT_EQ(zeroEverywhereStatement(Field::DetE, s, *makeSpherical3Ups(paperManipulator())),
            "det E = 0 everywhere on this plane: the parametrisation is singular at every pose "
            "shown");
  EXPECT_EQ(zeroEverywhereStatement(Field::DetD, s, *makeSpherical3Ups(paperManipulator())),
            "det D = 0 everywhere on this plane, as det E = 0: the parametrisation is singular "
            "at every pose shown");
  EXPECT_FALSE(
      zeroEverywhereStatement(Field::DetDOmega, s, *makeSpherical3Ups(paperManipulator())));
}

// Base points on one line through O: det D_ω ≡ 0 at every orientation.
TEST(Statements, AnArchitecturallySingularDesign) {
  Manipulator m = paperManipulator();
  m.base = {Vec3(100, 0, 0), Vec3(-200, 0, 0), Vec3(300, 0, 0)};
  const SampledPlane s = plane(m, 0, 20);
  const std::string expected = "det D_{ω} = 0 everywhere: the design is architecturally singular";
  EXPECT_EQ(zeroEverywhereStatement(Field::DetDOmega, s, *makeSpherical3Ups(m)), expected);
  EXPECT_EQ(zeroEverywhereStatement(Field::DetD, s, *makeSpherical3Ups(m)), expected);
  EXPECT_EQ(zeroEverywhereStatement(Field::DetDOmegaNormalised, s, *makeSpherical3Ups(m)),
            "det D_{ω} / Π 2|A_{i}||B_{i}| = 0 everywhere: the design is architecturally singular");
  EXPECT_FALSE(zeroEverywhereStatement(Field::L1, s, *makeSpherical3Ups(m)));
}

TEST(Statements, ALevelNotReachedSaysTheRange) {
  const SampledPlane s = plane(paperManipulator(), 0, 30);
  const auto said = unreachedLevelStatement(Field::L1, 10000, s, paper());
  ASSERT_TRUE(said);
  EXPECT_EQ(said->rfind("L_{1} = 10000 mm is not reached: L_{1} spans ", 0), 0u) << *said;
  const auto big = unreachedLevelStatement(Field::DetDOmega, 1e18, s, paper());
  ASSERT_TRUE(big);
  EXPECT_NE(big->find("×10^{"), std::string::npos) << *big;
}

// Over volumes: a design singular everywhere, and a volume det D_ω does not cross (about the
// paper's check pose, where det D_ω ≈ 7e14 mm⁶), with the range it spans, found here by a loop of
// the per-pose function; a volume across the surface says nothing.
TEST(Statements, OverVolumes) {
  const std::array fields{Field::DetDOmega};
  Manipulator singular = paperManipulator();
  singular.base = {Vec3(100, 0, 0), Vec3(-200, 0, 0), Vec3(300, 0, 0)};
  Volume cube;
  cube.step.fill(30);
  EXPECT_EQ(zeroEverywhereStatement(Field::DetDOmega,
                                    sampleVolume(singular, defaultParametrisation(), cube, fields),
                                    *makeSpherical3Ups(singular)),
            "det D_{ω} = 0 everywhere: the design is architecturally singular");
  const SampledVolume across =
      sampleVolume(paperManipulator(), defaultParametrisation(), cube, fields);
  EXPECT_FALSE(
      zeroEverywhereStatement(Field::DetDOmega, across, *makeSpherical3Ups(paperManipulator())));
  EXPECT_FALSE(noCrossingStatement(Field::DetDOmega, 0, across, paper()));

  Volume near;
  near.ranges = {{{28, 32}, {128, 132}, {228, 232}}};
  near.step.fill(1);
  const SampledVolume s = sampleVolume(paperManipulator(), defaultParametrisation(), near, fields);
  double lo = 1e300, hi = -1e300;
  for (double a = 28; a <= 32; ++a)
    for (double b = 128; b <= 132; ++b)
      for (double c = 228; c <= 232; ++c) {
        const double x = evaluateField(Field::DetDOmega, paperManipulator(),
                                       defaultParametrisation(), Vec3(a, b, c));
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
  ASSERT_GT(lo, 0);
  const ValuesText range = valuesText(paper(), Field::DetDOmega, {lo, hi}, 4);
  EXPECT_EQ(noCrossingStatement(Field::DetDOmega, 0, s, paper()),
            "det D_{ω} > 0 at every sample of this volume (" + range.values[0] + " to " +
                range.values[1] + range.suffix + "): no det D_{ω} = 0 at this sampling");
}

}  // namespace
}  // namespace loci
