/// @file bench_pipeline.cpp
/// @brief Google Benchmark programs for each stage of a figure: sampling (a plane and a
/// volume), contouring with refinement, rendering one figure, and PNG encoding.
/// Run: build/bench/bench_pipeline (BENCHMARKS.md has the numbers and how to reproduce them).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "batch/figure_order.hpp"
#include "fields/sampling.hpp"
#include "fields/touch_curves.hpp"
#include "fields/touch_zeros.hpp"
#include "io/manipulator_file.hpp"
#include "io/scene_file.hpp"
#include "kinematics/clearance.hpp"
#include "kinematics/families/spherical_3rrr.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/forward_position.hpp"
#include "kinematics/mechanism.hpp"
#include "kinematics/path.hpp"
#include "render/contours.hpp"
#include "render/encode.hpp"
#include "render/figure.hpp"
#include "render/level_surface.hpp"
#include "render/offscreen_window.hpp"
#include "render/panel_kinds.hpp"

namespace loci {
namespace {

Scene paperScene(const char* name) {
  return loadSceneFile(std::string(LOCI_SCENES) + "/" + name + ".toml", panelKinds()).scene;
}

// All fields (det D, det D_ω, det E, L1–L3) on fig02's plane, 361 × 361 at 1°.
void BM_SamplePlane(benchmark::State& state) {
  const Scene scene = paperScene("fig02");
  for (auto _ : state)
    benchmark::DoNotOptimize(samplePlane(scene.manipulator, *scene.parametrisation, scene.plane()));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(scene.plane().size()));
}
BENCHMARK(BM_SamplePlane)->Unit(benchmark::kMillisecond)->UseRealTime();

// det D over the cube [0, 360]³ (the road ahead's whole singularity surface), all cores.
void BM_SampleDetDCube(benchmark::State& state) {
  const double step = 360.0 / static_cast<double>(state.range(0) - 1);
  const Manipulator m = paperManipulator();
  std::vector<double> out(static_cast<std::size_t>(state.range(0)) * state.range(0) *
                          state.range(0));  // allocated once: the sampling is measured
  Volume cube;
  cube.step.fill(step);
  for (auto _ : state) {
    sampleVolume(m, defaultParametrisation(), cube, Field::DetD, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(0) * state.range(0));
}
BENCHMARK(BM_SampleDetDCube)->Arg(181)->Arg(361)->Unit(benchmark::kMillisecond)->UseRealTime();

// det D_ω alone over the cube (the isosurface's field), 181³ at 2°, all cores.
void BM_SampleDetDOmegaCube(benchmark::State& state) {
  const double step = 360.0 / static_cast<double>(state.range(0) - 1);
  std::vector<double> out(static_cast<std::size_t>(state.range(0)) * state.range(0) *
                          state.range(0));
  Volume cube;
  cube.step.fill(step);
  for (auto _ : state) {
    sampleVolume(paperManipulator(), defaultParametrisation(), cube, Field::DetDOmega, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(0) * state.range(0));
}
BENCHMARK(BM_SampleDetDOmegaCube)->Arg(181)->Unit(benchmark::kMillisecond)->UseRealTime();

// The surface det D_ω = 0 of the cube at 2° (181³): marching cubes, then every vertex refined
// onto the exact surface, with its quaternion and lengths.
void BM_LevelSurfaceCube(benchmark::State& state) {
  Volume cube;
  cube.step.fill(360.0 / static_cast<double>(state.range(0) - 1));
  const std::array fields{Field::DetDOmega};
  const SampledVolume sampled =
      sampleVolume(paperManipulator(), defaultParametrisation(), cube, fields);
  const std::unique_ptr<Mechanism> paper = makeSpherical3Ups(paperManipulator());
  vtkIdType vertices = 0;
  for (auto _ : state) {
    vtkSmartPointer<vtkPolyData> surface =
        levelSurface(sampled, *paper, defaultParametrisation(), 0.0);
    vertices = surface->GetNumberOfPoints();
  }
  state.counters["vertices"] = static_cast<double>(vertices);
}
BENCHMARK(BM_LevelSurfaceCube)->Arg(91)->Arg(181)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same through the per-pose functions on one core, for comparison.
void BM_PerPoseDetD(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Manipulator m = paperManipulator();
  for (auto _ : state) {
    double sum = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          sum += evaluateField(Field::DetD, m, defaultParametrisation(),
                               Vec3(360.0 * i / (n - 1), 360.0 * j / (n - 1), 360.0 * k / (n - 1)));
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * n * n * n);
}
BENCHMARK(BM_PerPoseDetD)->Arg(61)->Unit(benchmark::kMillisecond);

// det D_ω of the other mechanism families through the per-pose interface (Mechanism::
// kinematics: the legs, C, D_ω and both determinants, one virtual call a pose), one core, over
// a 101 × 101 plane of positions: what a sampler built on it would start from (issue 22's
// targets are for the sampler on 2 cores: 1e7 per second for gough-stewart, 1e8 for
// planar-3rpr).
void BM_PerPoseMechanismDetDOmega(benchmark::State& state, const char* family) {
  DesignInput in;
  PoseVector q;
  if (std::string(family) == "planar-3rpr") {
    in.points["base"] = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(3, 10, 0)};
    in.points["platform"] = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(2, 2, 0)};
    q = PoseVector::Zero(3);
    q[2] = 20;
  } else {
    in.points["base"] = {Vec3(300, 40, 10),   Vec3(120, 280, -15), Vec3(-170, 240, 20),
                         Vec3(-290, -60, -5), Vec3(-90, -300, 12), Vec3(190, -220, -18)};
    in.points["platform"] = {Vec3(140, 60, 8),    Vec3(20, 150, -12),  Vec3(-110, 100, 5),
                             Vec3(-150, -30, -9), Vec3(-30, -160, 14), Vec3(120, -90, -6)};
    q = PoseVector::Zero(6);
    q << 0, 0, 420, 12, -7, 25;
  }
  const auto m = findMechanismFamily(family)->make(in);
  const Parametrisation& xyz = defaultParametrisation();
  const Pose at = m->poseOf(xyz, q).pose;
  constexpr int n = 101;
  for (auto _ : state) {
    double sum = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        Pose pose = at;
        pose.position[0] += 0.1 * (i - 50);
        pose.position[1] += 0.1 * (j - 50);
        sum += m->kinematics(pose).detDOmega;
      }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * n * n);
}
BENCHMARK_CAPTURE(BM_PerPoseMechanismDetDOmega, planar_3rpr, "planar-3rpr")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PerPoseMechanismDetDOmega, gough_stewart, "gough-stewart")
    ->Unit(benchmark::kMillisecond);

// det D_ω alone sampled by the other families' samplers (Mechanism::evaluateRow, one virtual
// call a grid row) over a 101³ volume on every core, wall time: issue 22's targets are 1e7 a
// second for gough-stewart and 1e8 for planar-3rpr. `positions` samples the position
// coordinates (the orientation fixed, as the cubic-surface figure does); otherwise the three
// angles (x, y, φ for the planar family: its rows turn).
void BM_SampleFamilyDetDOmega(benchmark::State& state, const char* family, bool positions) {
  DesignInput in;
  Volume v;
  v.axes = {0, 1, 2};
  v.coordinateCount = 3;
  if (std::string(family) == "planar-3rpr") {
    in.points["base"] = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(3, 10, 0)};
    in.points["platform"] = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(2, 2, 0)};
    v.ranges = {{{-5, 15}, {-5, 15}, {-180, 180}}};
    if (!positions) v.axes = {2, 0, 1}, v.ranges = {{{-180, 180}, {-5, 15}, {-5, 15}}};
  } else {
    in.points["base"] = {Vec3(300, 40, 10),   Vec3(120, 280, -15), Vec3(-170, 240, 20),
                         Vec3(-290, -60, -5), Vec3(-90, -300, 12), Vec3(190, -220, -18)};
    in.points["platform"] = {Vec3(140, 60, 8),    Vec3(20, 150, -12),  Vec3(-110, 100, 5),
                             Vec3(-150, -30, -9), Vec3(-30, -160, 14), Vec3(120, -90, -6)};
    v.coordinateCount = 6;
    v.at = {0, 0, 350, 10, -8, 15};
    v.ranges = {{{-300, 300}, {-300, 300}, {50, 650}}};
    if (!positions) v.axes = {3, 4, 5}, v.ranges = {{{-60, 60}, {-60, 60}, {-60, 60}}};
  }
  for (int a = 0; a < 3; ++a) v.step[a] = (v.ranges[a][1] - v.ranges[a][0]) / 100;
  const auto m = findMechanismFamily(family)->make(in);
  const Parametrisation& zyx = *findParametrisation("zyx");
  std::vector<double> out(v.size());
  for (auto _ : state) sampleVolume(*m, zyx, v, Field::DetDOmega, out);
  state.SetItemsProcessed(state.iterations() * static_cast<long>(v.size()));
}
BENCHMARK_CAPTURE(BM_SampleFamilyDetDOmega, planar_3rpr_positions, "planar-3rpr", true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_SampleFamilyDetDOmega, planar_3rpr_turning, "planar-3rpr", false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_SampleFamilyDetDOmega, gough_stewart_positions, "gough-stewart", true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_SampleFamilyDetDOmega, gough_stewart_angles, "gough-stewart", false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The spherical 3-RRR's det D_ω (one working mode, its inverse kinematics included: w_i from the
// Gram determinant's square root, no atan2 or acos) over a 101³ volume of zyx angles on every
// core, wall time: issue 23's target is 1e7 a second. `agileEye`: the Agile Eye, else the general
// design of scenes/manipulators/spherical-3rrr-general.toml (a quarter of its orientations out of
// reach, NaN).
void BM_SampleSpherical3RrrDetDOmega(benchmark::State& state, bool agileEye) {
  const auto m =
      agileEye
          ? makeSpherical3Rrr(agileEyeDesign())
          : loadDesignFile(std::string(LOCI_SCENES) + "/manipulators/spherical-3rrr-general.toml")
                .mechanism;
  Volume v;
  v.axes = {0, 1, 2};
  v.ranges = {{{-180, 180}, {-90, 90}, {-180, 180}}};
  for (int a = 0; a < 3; ++a) v.step[a] = (v.ranges[a][1] - v.ranges[a][0]) / 100;
  const Parametrisation& zyx = *findParametrisation("zyx");
  std::vector<double> out(v.size());
  for (auto _ : state) sampleVolume(*m, zyx, v, Field::DetDOmega, out);
  state.SetItemsProcessed(state.iterations() * static_cast<long>(v.size()));
}
BENCHMARK_CAPTURE(BM_SampleSpherical3RrrDetDOmega, agile_eye, true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_SampleSpherical3RrrDetDOmega, general, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The search for zeros without a sign change over the Agile Eye's plane of agile-eye-plane.toml
// (361², θ2 = 30°): det D_ω's and det C's (its margin of reach), the sampled plane given; issue
// 23's target is 0.5 s.
void BM_TouchZerosAgileEyePlane(benchmark::State& state) {
  const Scene scene = paperScene("agile-eye-plane");
  const SampledPlane sampled = samplePlane(*scene.mechanism, *scene.parametrisation, scene.plane());
  std::size_t found = 0;
  for (auto _ : state) {
    found = touchZeros(sampled, Field::DetDOmega, *scene.mechanism, *scene.parametrisation).size();
    found += touchZeros(sampled, Field::Reach, *scene.mechanism, *scene.parametrisation).size();
  }
  state.counters["points"] = static_cast<double>(found);
}
BENCHMARK(BM_TouchZerosAgileEyePlane)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same searches with their certificates (fields/touch_certificate.hpp: every box of the
// plane proved free of zeros without a sign change, or about one found), both cores: the Agile
// Eye's plane, and the general 3-RRR's of spherical-3rrr-plane (det D_ω by its legs' square
// roots).
void BM_CertifiedTouchZerosPlane(benchmark::State& state) {
  const char* name = state.range(0) == 0 ? "agile-eye-plane" : "spherical-3rrr-plane";
  const Scene scene = paperScene(name);
  const SampledPlane sampled = samplePlane(*scene.mechanism, *scene.parametrisation, scene.plane());
  std::size_t found = 0;
  long boxes = 0;
  for (auto _ : state) {
    found = 0;
    boxes = 0;
    for (const Field field : {Field::DetDOmega, Field::Reach}) {
      TouchZeroReport report;
      std::vector<Vec2> points =
          touchZeros(sampled, field, *scene.mechanism, *scene.parametrisation, &report);
      boxes += certifyTouchZeros(sampled, field, *scene.mechanism, *scene.parametrisation, points,
                                 report.tolerance)
                   .boxes;
      found += points.size();
    }
  }
  state.counters["points"] = static_cast<double>(found);
  state.counters["boxes"] = static_cast<double>(boxes);
  state.SetLabel(name);
}
BENCHMARK(BM_CertifiedTouchZerosPlane)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The Agile Eye's six singular curves over a 91³ volume, sampling not counted: in the rotation
// vector's ball (|r| ≤ 180°, step 4°: the curves bend there) and over ZYX angles (−180° to 180°,
// where they are straight lines), both cores.
void BM_TouchCurvesAgileEyeVolume(benchmark::State& state) {
  const bool ball = state.range(0) == 1;
  const Parametrisation& c = *findParametrisation(ball ? "rotvec" : "zyx");
  const auto m = makeSpherical3Rrr(agileEyeDesign());
  Volume v;
  v.ranges = {{{-180, 180}, {-180, 180}, {-180, 180}}};
  v.step = {4, 4, 4};
  if (ball) v.ballRadiusDeg = 180;
  const std::vector<Field> fields{Field::DetDOmega, Field::DetC};
  const SampledVolume sampled = sampleVolume(*m, c, v, fields);
  TouchCurves found;
  for (auto _ : state) found = touchCurves(sampled, Field::DetDOmega, *m, c);
  std::size_t vertices = 0;
  for (const auto& curve : found.curves) vertices += curve.size();
  state.counters["curves"] = static_cast<double>(found.curves.size());
  state.counters["vertices"] = static_cast<double>(vertices);
  state.SetLabel(ball ? "rotvec ball" : "zyx cube");
}
BENCHMARK(BM_TouchCurvesAgileEyeVolume)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The certificate over a volume (fields/touch_curves.hpp, certifyTouchCurves: det D_ω's series
// bounds over boxes down to 1e-3 of the ranges, then the sets left accounted for), the curves'
// search and the sampling not counted, both cores: the paper's design over volume-xyz's 91³ XYZ
// angles, the hexapod of hexapod-orientations over its 61³ tilt and torsion, and the reach (det
// C's zeros, by each leg's Δ_i) of the general 3-RRR of spherical-3rrr-volume.
void BM_CertifiedVolume(benchmark::State& state) {
  const char* const names[] = {"volume-xyz", "hexapod-orientations", "spherical-3rrr-volume"};
  const char* name = names[state.range(0)];
  const Scene scene = paperScene(name);
  const Volume& v = std::get<Volume>(scene.domain);
  const Field field = state.range(0) == 2 ? Field::Reach : Field::DetDOmega;
  std::vector<Field> fields{Field::DetDOmega};
  if (field == Field::Reach) fields = {Field::DetDOmega, Field::Reach, Field::DetC};
  const SampledVolume sampled = sampleVolume(*scene.mechanism, *scene.parametrisation, v, fields);
  const TouchCurves found = touchCurves(sampled, field, *scene.mechanism, *scene.parametrisation);
  TouchCurveCertificate certificate;
  for (auto _ : state) {
    TouchCurves copy = found;
    certificate =
        certifyTouchCurves(sampled, field, *scene.mechanism, *scene.parametrisation, copy);
  }
  state.counters["boxes"] = static_cast<double>(certificate.boxes);
  state.counters["sets"] = static_cast<double>(certificate.sets);
  state.counters["certified"] = certificate.certified();
  state.SetLabel(name);
}
BENCHMARK(BM_CertifiedVolume)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Forward kinematics of the general 3-RRR at the actuators of the zyx pose (10°, 20°, 30°) in
// working mode +++, one core.
void BM_ForwardSpherical3Rrr(benchmark::State& state) {
  const auto m =
      loadDesignFile(std::string(LOCI_SCENES) + "/manipulators/spherical-3rrr-general.toml")
          .mechanism;
  const Parametrisation& zyx = *findParametrisation("zyx");
  PoseVector q(3);
  q << 10, 20, 30;
  const PoseVector angles = m->kinematics(m->poseOf(zyx, q).pose).actuators;
  std::size_t modes = 0;
  for (auto _ : state) modes = m->assemblyModes(zyx, angles).size();
  state.counters["modes"] = static_cast<double>(modes);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ForwardSpherical3Rrr)->Unit(benchmark::kMicrosecond);

// Forward position of the paper's check lengths (six modes), one core.
void BM_ForwardPosition(benchmark::State& state) {
  const Manipulator m = paperManipulator();
  const Vec3 lengths(400.1622, 233.9549, 667.0713);
  std::size_t modes = 0;
  for (auto _ : state) modes = forwardPosition(m, lengths).size();
  state.counters["modes"] = static_cast<double>(modes);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ForwardPosition)->Unit(benchmark::kMicrosecond);

// The clearance of 64 fixed random orientations of the paper's design (certified to 1e-9 rad),
// one core; items are clearances.
void BM_Clearance(benchmark::State& state) {
  const Manipulator m = paperManipulator();
  std::vector<Mat3> poses;
  std::mt19937 random(2004);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 64; ++k)
    poses.push_back(
        Eigen::Quaterniond(normal(random), normal(random), normal(random), normal(random))
            .normalized()
            .toRotationMatrix());
  long cells = 0;
  for (auto _ : state)
    for (const Mat3& r : poses) cells += singularityClearance(m, r).cellsVisited;
  state.counters["cells"] =
      benchmark::Counter(static_cast<double>(cells) / 64, benchmark::Counter::kAvgIterations);
  state.SetItemsProcessed(state.iterations() * 64);
}
BENCHMARK(BM_Clearance)->Unit(benchmark::kMillisecond);

// A path of 10,000 rows over t in [0, 10]: θ1 = 30 + 20 sin t, θ2 = 130 + 40 t, θ3 = 230 − 10 t
// (xyz), which turns about 400° and crosses det D_ω = 0 four times: crossings, least clearance
// and near misses (margin 1°), one core.
void BM_AnglePath(benchmark::State& state) {
  std::vector<PathRow> rows;
  for (int k = 0; k < 10000; ++k) {
    const double t = k / 9999.0 * 10;
    rows.push_back({t, Vec3(30 + 20 * std::sin(t), 130 + 40 * t, 230 - 10 * t)});
  }
  const Parametrisation& xyz = *findParametrisation("xyz");
  AnglePathReport report;
  for (auto _ : state) report = analyseAnglePath(paperManipulator(), xyz, rows, radians(1.0));
  state.counters["crossings"] = static_cast<double>(report.crossings.size());
  state.counters["clearances"] = static_cast<double>(report.clearancesComputed);
}
BENCHMARK(BM_AnglePath)->Unit(benchmark::kMillisecond);

// Sampling, marching squares and refinement of every curve of one figure.
void BM_ComputeFigure(benchmark::State& state, const char* name) {
  const Scene scene = paperScene(name);
  for (auto _ : state) benchmark::DoNotOptimize(computeFigure(scene));
}
BENCHMARK_CAPTURE(BM_ComputeFigure, fig02, "fig02")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ComputeFigure, fig08, "fig08")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ComputeFigure, volume_xyz, "volume-xyz")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ComputeFigure, volume_rotvec, "volume-rotvec")->Unit(benchmark::kMillisecond);

// Contouring with refinement alone, on sampled fields.
void BM_ContourAndRefine(benchmark::State& state, const char* name) {
  const Scene scene = paperScene(name);
  const Figure figure = computeFigure(scene);
  const Field field = scene.panels.back().fields[0];
  const std::vector<double> levels = scene.panels.back().numbers("levels", {0.0});
  for (auto _ : state)
    benchmark::DoNotOptimize(levelCurves(figure.plane(), figure.fields, *scene.mechanism,
                                         *scene.parametrisation, field, levels));
}
BENCHMARK_CAPTURE(BM_ContourAndRefine, fig02, "fig02")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ContourAndRefine, fig08_L3, "fig08")->Unit(benchmark::kMillisecond);

// Drawing and reading back one figure in a window that is reused (as `loci render` does).
void BM_RenderFigure(benchmark::State& state, const char* name) {
  const Scene scene = paperScene(name);
  Figure figure = computeFigure(scene);
  OffscreenWindow window;
  renderFigure(scene, figure, window);  // compile the shaders once
  for (auto _ : state) renderFigure(scene, figure, window);
}
BENCHMARK_CAPTURE(BM_RenderFigure, fig02, "fig02")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFigure, fig05, "fig05")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFigure, fig08, "fig08")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFigure, volume_xyz, "volume-xyz")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFigure, volume_rotvec, "volume-rotvec")->Unit(benchmark::kMillisecond);

// One figure drawn with its surfaces from N × N vertices (the surface panels' `mesh` key), warm:
// the drawing side of bench/mesh_tradeoff.sh's table; N = 0 leaves the default (the panel's
// footprint).
void BM_RenderSurfaceMesh(benchmark::State& state, const char* name) {
  Scene scene = paperScene(name);
  if (state.range(0) > 0)
    for (Panel& panel : scene.panels)
      if (panel.kind->name() == "surface")
        panel.options["mesh"] = PanelValue{static_cast<double>(state.range(0)), {}};
  Figure figure = computeFigure(scene);
  OffscreenWindow window;
  renderFigure(scene, figure, window);  // compile the shaders once
  for (auto _ : state) renderFigure(scene, figure, window);
}
// The meshes of bench/mesh_tradeoff.sh, and 0: the default.
void meshSizes(benchmark::internal::Benchmark* b) {
  for (int n : {0, 61, 91, 121, 151, 181, 241, 301, 361}) b->Arg(n);
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}
BENCHMARK_CAPTURE(BM_RenderSurfaceMesh, fig02, "fig02")->Apply(meshSizes);
BENCHMARK_CAPTURE(BM_RenderSurfaceMesh, fig05, "fig05")->Apply(meshSizes);

// The twelve paper figures drawn one after another in one window, in `loci render`'s order (largest
// first), with their fields computed and their shaders compiled beforehand: the drawing alone,
// the floor under the whole batch.
void BM_RenderTwelveWarm(benchmark::State& state) {
  std::vector<Scene> scenes;
  for (int n = 2; n <= 13; ++n) {
    char name[8];
    std::snprintf(name, sizeof name, "fig%02d", n);
    scenes.push_back(paperScene(name));
  }
  std::vector<Scene> ordered;
  for (std::size_t k : figureOrder(scenes)) ordered.push_back(scenes[k]);
  scenes = ordered;
  std::vector<Figure> figures;
  for (const Scene& scene : scenes) figures.push_back(computeFigure(scene));
  OffscreenWindow window;
  for (std::size_t k = 0; k < scenes.size(); ++k) renderFigure(scenes[k], figures[k], window);
  for (auto _ : state)
    for (std::size_t k = 0; k < scenes.size(); ++k) renderFigure(scenes[k], figures[k], window);
}
BENCHMARK(BM_RenderTwelveWarm)->Unit(benchmark::kMillisecond)->UseRealTime();

// A window with one white renderer and nothing in it: what every figure pays per pixel before
// anything is drawn (clearing, resolving the multisamples, reading the image back).
void BM_RenderBlank(benchmark::State& state) {
  OffscreenWindow window;
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window.window()->AddRenderer(renderer);
  window.resize(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  window.render();
  for (auto _ : state) benchmark::DoNotOptimize(window.render());
}
BENCHMARK(BM_RenderBlank)
    ->Args({1000, 900})
    ->Args({1000, 1500})
    ->Args({1000, 2200})
    ->Unit(benchmark::kMillisecond);

void BM_EncodePng(benchmark::State& state) {
  const Scene scene = paperScene("fig02");
  Figure figure = computeFigure(scene);
  OffscreenWindow window;
  renderFigure(scene, figure, window);
  for (auto _ : state) benchmark::DoNotOptimize(encodePng(figure.image));
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace loci

BENCHMARK_MAIN();
