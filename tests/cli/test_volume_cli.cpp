/// @file test_volume_cli.cpp
/// @brief `loci render --data` of the four volume scenes, as a user runs it: the .vti holds the
/// volume's fields over its grid in degrees, the .vtp the surface's triangles with the
/// quaternion, lengths and det D_ω of every vertex, all consistent with the kinematics.
#include <gtest/gtest.h>
#include <unistd.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <string>

#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/singularity.hpp"
#include "run_loci.hpp"

namespace loci {
namespace {

namespace fs = std::filesystem;

struct VolumeScene {
  const char* name;
  const char* convention;
  std::array<std::array<double, 2>, 3> ranges;
  double step;
  bool lengths;  ///< the surface drawn at the actuator lengths
};

void PrintTo(const VolumeScene& scene, std::ostream* out) {
  *out << scene.name;
}

class VolumeData : public ::testing::TestWithParam<VolumeScene> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("loci-volume-test-" + std::to_string(getpid()) + "-" + GetParam().name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_P(VolumeData, HoldTheFieldsAndTheSurface) {
  const VolumeScene& scene = GetParam();
  const test::RunResult r =
      test::runLoci({"render", std::string(LOCI_SCENES) + "/" + scene.name + ".toml", "-o",
                     dir_.string(), "--data", dir_.string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const Parametrisation& c = *findParametrisation(scene.convention);
  const Manipulator m = paperManipulator();

  // The .vti: det D_ω and L1–L3 over the grid, origin and spacing in degrees.
  vtkNew<vtkXMLImageDataReader> vti;
  vti->SetFileName((dir_ / (std::string(scene.name) + ".vti")).c_str());
  vti->Update();
  vtkImageData* image = vti->GetOutput();
  int dims[3];
  double origin[3], spacing[3];
  image->GetDimensions(dims);
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(origin[a], scene.ranges[a][0]);
    EXPECT_NEAR(spacing[a], scene.step, 1e-12);
    EXPECT_EQ(dims[a], 1 + std::lround((scene.ranges[a][1] - scene.ranges[a][0]) / scene.step));
  }
  vtkDataArray* det = image->GetPointData()->GetArray("det_D_omega");
  ASSERT_NE(det, nullptr);
  std::array<vtkDataArray*, 3> l{image->GetPointData()->GetArray("L1"),
                                 image->GetPointData()->GetArray("L2"),
                                 image->GetPointData()->GetArray("L3")};
  ASSERT_TRUE(l[0] && l[1] && l[2]);
  for (vtkIdType k = 0; k < image->GetNumberOfPoints(); k += 9973) {
    double q[3];
    image->GetPoint(k, q);
    const Mat3 rotation = orientation(c, radians(Vec3(q[0], q[1], q[2]))).rotation;
    EXPECT_NEAR(det->GetComponent(k, 0), jacobianDOmega(m, rotation).determinant(),
                1e-12 * detDOmegaBound(m));
    const Vec3 lengths = actuatorLengths(m, rotation);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(l[i]->GetComponent(k, 0), lengths[i], 1e-9);
  }
  // The rotation vector's ball: the samples outside it are hidden points.
  vtkDataArray* ghosts = image->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  EXPECT_EQ(ghosts != nullptr, c.ballRadiusDeg() > 0);
  if (ghosts) {
    vtkIdType hidden = 0;
    for (vtkIdType k = 0; k < image->GetNumberOfPoints(); ++k) {
      double q[3];
      image->GetPoint(k, q);
      const bool outside = Vec3(q[0], q[1], q[2]).norm() > 180;
      EXPECT_EQ(ghosts->GetComponent(k, 0), outside ? vtkDataSetAttributes::HIDDENPOINT : 0);
      hidden += outside;
    }
    EXPECT_GT(hidden, image->GetNumberOfPoints() / 3);  // the cube less the ball: 48 %
  }

  // The .vtp: triangles, double points in degrees (or mm), and every vertex's quaternion,
  // lengths and det D_ω — singular, to the refinement's tolerance.
  vtkNew<vtkXMLPolyDataReader> vtp;
  vtp->SetFileName((dir_ / (std::string(scene.name) + ".vtp")).c_str());
  vtp->Update();
  vtkPolyData* surface = vtp->GetOutput();
  ASSERT_GT(surface->GetNumberOfPolys(), 10000);
  EXPECT_EQ(surface->GetPoints()->GetDataType(), VTK_DOUBLE);
  vtkDataArray* quaternion = surface->GetPointData()->GetArray("quaternion");
  vtkDataArray* lengths = surface->GetPointData()->GetArray("lengths");
  vtkDataArray* value = surface->GetPointData()->GetArray("det_D_omega");
  ASSERT_TRUE(quaternion && lengths && value);
  EXPECT_EQ(quaternion->GetNumberOfComponents(), 4);
  EXPECT_EQ(lengths->GetNumberOfComponents(), 3);
  double maxAbs = 0;
  for (vtkIdType k = 0; k < det->GetNumberOfTuples(); ++k)
    if (!ghosts || ghosts->GetComponent(k, 0) == 0)
      maxAbs = std::max(maxAbs, std::abs(det->GetComponent(k, 0)));
  double worst = 0;
  for (vtkIdType k = 0; k < surface->GetNumberOfPoints(); ++k) {
    double p[3];
    surface->GetPoint(k, p);
    const Eigen::Quaterniond w(quaternion->GetComponent(k, 0), quaternion->GetComponent(k, 1),
                               quaternion->GetComponent(k, 2), quaternion->GetComponent(k, 3));
    ASSERT_NEAR(w.norm(), 1, 1e-12);
    EXPECT_GE(w.w(), 0);
    const Mat3 rotation = w.toRotationMatrix();
    const double detDOmega = jacobianDOmega(m, rotation).determinant();
    worst = std::max(worst, std::abs(detDOmega) / maxAbs);
    EXPECT_NEAR(value->GetComponent(k, 0), detDOmega, 1e-11 * maxAbs);
    const Vec3 l3 = actuatorLengths(m, rotation);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(lengths->GetComponent(k, i), l3[i], 1e-9);
    if (scene.lengths) {  // the points are the lengths, mm
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], l3[i], 1e-9);
    } else {  // the points are the coordinates of the quaternion's rotation, degrees
      EXPECT_LT((orientation(c, radians(Vec3(p[0], p[1], p[2]))).rotation - rotation).norm(),
                1e-12);
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(p[a], scene.ranges[a][0]);
        EXPECT_LE(p[a], scene.ranges[a][1]);
      }
      if (c.ballRadiusDeg() > 0) {
        EXPECT_LE(Vec3(p[0], p[1], p[2]).norm(), 180 + 1e-9);
      }
    }
  }
  EXPECT_LE(worst, 1e-9) << scene.name;

  // In joint space: each vertex's unit normal, and each triangle's front towards it.
  if (scene.lengths) {
    vtkDataArray* normal = surface->GetPointData()->GetArray("normal");
    ASSERT_NE(normal, nullptr);
    vtkCellArray* polys = surface->GetPolys();
    vtkIdType n = 0, against = 0;
    const vtkIdType* ids = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);) {
      Vec3 p[3], sum = Vec3::Zero();
      for (int v = 0; v < 3; ++v) {
        surface->GetPoint(ids[v], p[v].data());
        Vec3 nv;
        normal->GetTuple(ids[v], nv.data());
        EXPECT_NEAR(nv.norm(), 1, 1e-12);
        sum += nv;
      }
      against += (p[1] - p[0]).cross(p[2] - p[0]).dot(sum) < 0;
    }
    EXPECT_EQ(against, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, VolumeData,
    ::testing::Values(
        VolumeScene{"volume-xyz", "xyz", {{{0, 360}, {0, 360}, {0, 360}}}, 4, false},
        VolumeScene{"volume-rotvec", "rotvec", {{{-180, 180}, {-180, 180}, {-180, 180}}}, 5, false},
        VolumeScene{"volume-tilt-torsion",
                    "tilt-torsion",
                    {{{-180, 180}, {0, 180}, {-180, 180}}},
                    3,
                    false},
        VolumeScene{"volume-lengths", "xyz", {{{-180, 180}, {-90, 90}, {-180, 180}}}, 3, true}),
    [](const auto& info) {
      std::string name = info.param.name;
      std::replace(name.begin(), name.end(), '-', '_');
      return name;
    });

}  // namespace
}  // namespace loci
