// IK speed on one core (issue 8): frames per second of Hamilton's IK (solve/solve_take.h with IK
// mode's options, warm-started, analytic Jacobians) on the Plug-in Gait walk, next to a plain Ceres
// IK of the same calibrated rigid skeleton: one problem per frame, autodiff marker residuals,
// every frame started from the rest pose (no warm start), default Levenberg-Marquardt options.
// Both are measured in the same run, on the calling thread, CPU time of that thread; each figure is
// the median of --repeats passes over the take, with the marker residual so that the two can be
// seen to solve the same problem (the plain IK has no priors and a plain least-squares loss, so
// its residual is slightly lower). Measured on 2 shared cores, frames/s (residual mm RMS):
// cgm1 1490 (8.58) vs plain 523 (8.54); cgm1-lower 5841 (4.18) vs plain 2584 (4.17).
//   build/bench/ik_bench --data ../shared/data --repeats 5

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include <ceres/ceres.h>
#include <CLI/CLI.hpp>

#include "core/io/c3d.h"
#include "core/io/subject_io.h"
#include "solve/cgm1_calibration.h"
#include "solve/cgm1_ik.h"
#include "solve/marker_frame.h"
#include "solve/model_reader.h"
#include "solve/solve_take.h"

namespace hamilton {
namespace {

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// One marker's residual, world position minus observation, through its chain of segments:
// parameters are the root translation then the chain's quaternions (x y z w), root first.
struct ChainMarkerResidual {
  std::vector<Eigen::Vector3d> offsets;  // offset_in_parent of each chain segment but the root
  Eigen::Vector3d in_segment;
  Eigen::Vector3d observed;

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    using V = Eigen::Matrix<T, 3, 1>;
    V x = in_segment.cast<T>();
    for (int k = static_cast<int>(offsets.size()); k >= 0; --k) {
      const Eigen::Map<const Eigen::Quaternion<T>> q(p[1 + k]);
      x = q.normalized() * x;
      if (k > 0) x += offsets[k - 1].cast<T>();
    }
    x += Eigen::Map<const V>(p[0]);
    Eigen::Map<V> r(residual);
    r = x - observed.cast<T>();
    return true;
  }
};

// Root first, `segment` last.
std::vector<int> Chain(const Skeleton& skeleton, int segment) {
  std::vector<int> chain;
  for (int s = segment; s >= 0; s = skeleton.segments[s].parent) chain.push_back(s);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// Solves every frame from the rest pose; returns the RMS marker residual, metres.
double PlainAutodiffIk(const Skeleton& skeleton, const MarkerTrajectories& take) {
  const std::vector<int> match = MatchMarkers(skeleton, take);
  double sq = 0.0;
  long samples = 0;
  for (int f = 0; f < take.num_frames; ++f) {
    SkeletonPose pose = SkeletonPose::Rest(skeleton);
    std::vector<double> q(4 * skeleton.segments.size());
    for (size_t s = 0; s < skeleton.segments.size(); ++s)
      Eigen::Map<Eigen::Vector4d>{&q[4 * s]} = pose.rotations[s].coeffs();
    ceres::Problem problem;
    std::vector<std::pair<int, Eigen::Vector3d>> visible;
    for (int i = 0; i < take.num_markers(); ++i) {
      if (match[i] < 0 || !take.Valid(f, i)) continue;
      const MarkerAttachment& m = skeleton.markers[match[i]];
      const std::vector<int> chain = Chain(skeleton, m.segment);
      auto* functor = new ChainMarkerResidual{{}, m.offset_in_segment, take.At(f, i)};
      for (size_t k = 1; k < chain.size(); ++k)
        functor->offsets.push_back(skeleton.segments[chain[k]].offset_in_parent);
      auto* cost = new ceres::DynamicAutoDiffCostFunction<ChainMarkerResidual, 8>(functor);
      std::vector<double*> blocks{pose.root_translation.data()};
      cost->AddParameterBlock(3);
      for (int s : chain) {
        cost->AddParameterBlock(4);
        blocks.push_back(&q[4 * s]);
      }
      cost->SetNumResiduals(3);
      problem.AddResidualBlock(cost, nullptr, blocks);
      visible.emplace_back(match[i], take.At(f, i));
    }
    if (visible.size() < 3) continue;
    for (size_t s = 0; s < skeleton.segments.size(); ++s)
      if (problem.HasParameterBlock(&q[4 * s]))
        problem.SetManifold(&q[4 * s], new ceres::EigenQuaternionManifold);
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    for (size_t s = 0; s < skeleton.segments.size(); ++s)
      pose.rotations[s] = Eigen::Quaterniond(q[4 * s + 3], q[4 * s], q[4 * s + 1], q[4 * s + 2]);
    const std::vector<Eigen::Vector3d> markers = MarkerPositions(skeleton, pose);
    for (const auto& [m, observed] : visible) sq += (markers[m] - observed).squaredNorm();
    samples += static_cast<long>(visible.size());
  }
  return samples > 0 ? std::sqrt(sq / samples) : 0.0;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Pass {
  double seconds = 0.0;
  double residual_mm = 0.0;
};

template <typename F>
Pass Measure(int repeats, F&& solve) {
  std::vector<double> seconds;
  double residual = 0.0;
  for (int r = 0; r < repeats; ++r) {
    const double start = ThreadCpuSeconds();
    residual = solve();
    seconds.push_back(ThreadCpuSeconds() - start);
  }
  return {Median(seconds), 1e3 * residual};
}

void BenchModel(const std::string& name, const std::string& data, int repeats) {
  const std::string static_path = data + "/c3d/btk-pig/PiG_Calibration-FlatFoot-Full.c3d";
  const std::string motion_path = data + "/c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d";
  const Model model = LoadModel(name);
  const C3dFile static_c3d = ReadC3d(static_path);
  SubjectMeasurements subject;  // the lab's markers, as in tests/solve/pig_testing.h
  subject.Set("MarkerDiameter", 16.0, "ik_bench");
  subject.Set("FlatFoot", 1.0, "ik_bench");
  subject.Set("HeadFlat", 1.0, "ik_bench");
  subject.MergeFallback(SubjectFromC3dProcessing(static_c3d, "static"));
  const Cgm1Calibration calibration =
      CalibrateCgm1(model, C3dToTrajectories(static_c3d), static_path, subject);
  const Skeleton& skeleton = calibration.rigid.skeleton;
  MarkerTrajectories take = C3dToTrajectories(ReadC3d(motion_path));
  for (std::string& label : take.labels) label = std::string(BareMarkerLabel(label));
  const SolveOptions options = Cgm1IkSolveOptions();
  const Pass ours = Measure(
      repeats, [&] { return 1e-3 * SolveTake(skeleton, take, options).summary.marker_rmse_mm; });
  const Pass plain = Measure(repeats, [&] { return PlainAutodiffIk(skeleton, take); });
  const double frames = take.num_frames;
  std::printf("%-10s %d frames, %zu segments, %zu markers\n", name.c_str(), take.num_frames,
              skeleton.segments.size(), skeleton.markers.size());
  std::printf("  hamilton IK (warm start)        %8.1f frames/s  residual %.3f mm RMS\n",
              frames / ours.seconds, ours.residual_mm);
  std::printf("  plain Ceres autodiff, from rest %8.1f frames/s  residual %.3f mm RMS\n",
              frames / plain.seconds, plain.residual_mm);
}

}  // namespace
}  // namespace hamilton

int main(int argc, char** argv) {
  CLI::App app("IK frames per second on one core, Hamilton's IK next to a plain Ceres IK");
  std::string data = "../shared/data";
  int repeats = 5;
  app.add_option("--data", data, "the shared data folder")->capture_default_str();
  app.add_option("--repeats", repeats, "passes over the take; the median is printed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  for (const char* model : {"cgm1", "cgm1-lower"}) hamilton::BenchModel(model, data, repeats);
  return 0;
}
