// IK speed on one core (issues 8 and 12): frames per second of Hamilton's IK (solve/solve_take.h
// with the options `hamilton solve` uses: IK mode's for the Plug-in Gait walk, with the model's
// joint limits; the session defaults for `small`) next to the peer, a plain Ceres IK of the same
// skeleton: one problem per frame, autodiff marker residuals, every frame started from the rest
// pose (no warm start), default Levenberg-Marquardt options. Hamilton's IK is measured twice: with
// its dense solver (IkSolver::kDense, the default: solve/dense_ik_solver.h) and with the Ceres
// problem it used before (IkSolver::kCeres, the reference). Cases: `cgm1` and `cgm1-lower`
// calibrated from PiG_Calibration-FlatFoot-Full.c3d (MarkerDiameter 16) and solving
// PiG_Motion-FlatFoot-Full.c3d; the `small` synthetic session (humanoid, 22 segments, 45 markers)
// as `hamilton run` reconstructs it. All in the same run, on the calling thread, CPU time of that
// thread; each figure is the median of --repeats passes over the take, with the marker residual
// (the peer has no priors and a plain least-squares loss, so its residual is slightly lower) and,
// for `small`, the joint-angle RMSE against truth/joints.csv (read by the bench only, as
// `hamilton evaluate` computes it). Run:
//   taskset -c 1 build/bench/ik_bench --data ../shared/data --repeats 5
// (--small DIR reuses a session made by `hamilton synth --preset small --out DIR` and
// `hamilton run DIR`; without it the bench makes one in a temporary folder.) Figures:
// docs/ik_solver.md.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <ceres/ceres.h>
#include <CLI/CLI.hpp>

#include "bench/thread_cpu_time.h"
#include "calib/calibrate_rig.h"
#include "core/io/c3d.h"
#include "core/io/markers_io.h"
#include "core/io/subject_io.h"
#include "core/io/text_io.h"
#include "core/session.h"
#include "reconstruct/reconstruct_session.h"
#include "solve/cgm1_calibration.h"
#include "solve/cgm1_ik.h"
#include "solve/marker_frame.h"
#include "solve/model_reader.h"
#include "solve/solve_session.h"
#include "solve/solve_take.h"
#include "synthetic/evaluation/evaluation.h"
#include "synthetic/synthetic_session.h"

namespace hamilton {
namespace {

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

struct PeerResult {
  std::vector<SkeletonPose> poses;
  double residual_m = 0.0;  // RMS over the visible samples of the solved frames
};

// Solves every frame from the rest pose.
PeerResult PlainAutodiffIk(const Skeleton& skeleton, const MarkerTrajectories& take) {
  const std::vector<int> match = MatchMarkers(skeleton, take);
  PeerResult out;
  double sq = 0.0;
  long samples = 0;
  for (int f = 0; f < take.num_frames; ++f) {
    SkeletonPose& pose = out.poses.emplace_back(SkeletonPose::Rest(skeleton));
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
      pose.rotations[s] =
          Eigen::Quaterniond(q[4 * s + 3], q[4 * s], q[4 * s + 1], q[4 * s + 2]).normalized();
    const std::vector<Eigen::Vector3d> markers = MarkerPositions(skeleton, pose);
    for (const auto& [m, observed] : visible) sq += (markers[m] - observed).squaredNorm();
    samples += static_cast<long>(visible.size());
  }
  out.residual_m = samples > 0 ? std::sqrt(sq / samples) : 0.0;
  return out;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// One solver's figures over a take: the median CPU time of the passes, and the accuracy of the
// last pass.
struct Pass {
  double seconds = 0.0;
  double residual_mm = 0.0;
  double mean_iterations = 0.0;  // NaN for the peer (not counted)
  std::vector<SkeletonPose> poses;
};

// `solve` runs one pass and returns {poses, residual m, mean iterations}.
template <typename F>
Pass Measure(int repeats, F&& solve) {
  std::vector<double> seconds;
  Pass pass;
  for (int r = 0; r < repeats; ++r) {
    const double start = ThreadCpuSeconds();
    pass = solve();
    seconds.push_back(ThreadCpuSeconds() - start);
  }
  pass.seconds = Median(seconds);
  return pass;
}

Pass OurPass(const Skeleton& skeleton, const MarkerTrajectories& take,
             const SolveOptions& options) {
  TakeSolution solution = SolveTake(skeleton, take, options);
  return {0.0, solution.summary.marker_rmse_mm, solution.summary.mean_iterations,
          std::move(solution.poses)};
}

// A take to solve, with the options `hamilton solve` gives it and, for a synthetic session, the
// truth that only the bench reads (for the joint-angle RMSE).
struct BenchCase {
  std::string name;
  Skeleton skeleton;
  MarkerTrajectories take;
  SolveOptions options;
  std::optional<Skeleton> truth_skeleton;
  std::optional<JointsTake> truth;
};

void PrintLine(const char* label, const BenchCase& c, const Pass& pass) {
  std::printf("  %-34s %8.1f frames/s  residual %.3f mm RMS", label,
              c.take.num_frames / pass.seconds, pass.residual_mm);
  if (std::isfinite(pass.mean_iterations)) std::printf("  %5.2f iterations", pass.mean_iterations);
  if (c.truth) {
    JointsTake solved{{}, pass.poses};
    for (const Segment& s : c.skeleton.segments) solved.segments.push_back(s.name);
    const SolveEvaluation e =
        EvaluateSolve(c.truth_skeleton.value_or(c.skeleton), solved, *c.truth, c.take);
    std::printf("  joint angles %.3f deg RMSE (max %.2f)", e.joint_angle_rmse_deg,
                e.joint_angle_max_deg);
  }
  std::printf("\n");
}

void Bench(const BenchCase& c, int repeats) {
  SolveOptions ceres_options = c.options;
  ceres_options.ik.solver = IkSolver::kCeres;
  const Pass dense = Measure(repeats, [&] { return OurPass(c.skeleton, c.take, c.options); });
  const Pass ceres = Measure(repeats, [&] { return OurPass(c.skeleton, c.take, ceres_options); });
  const Pass plain = Measure(repeats, [&] {
    PeerResult peer = PlainAutodiffIk(c.skeleton, c.take);
    return Pass{0.0, 1e3 * peer.residual_m, NAN, std::move(peer.poses)};
  });
  std::printf("%-10s %d frames, %zu segments, %zu markers\n", c.name.c_str(), c.take.num_frames,
              c.skeleton.segments.size(), c.skeleton.markers.size());
  PrintLine("hamilton IK, dense analytic", c, dense);
  PrintLine("hamilton IK, Ceres (IkSolver::kCeres)", c, ceres);
  PrintLine("peer: plain Ceres autodiff, from rest", c, plain);
}

BenchCase PigCase(const std::string& name, const std::string& data) {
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
  BenchCase c{name,
              calibration.rigid.skeleton,
              C3dToTrajectories(ReadC3d(motion_path)),
              Cgm1IkSolveOptions(),
              std::nullopt,
              std::nullopt};
  for (std::string& label : c.take.labels) label = std::string(BareMarkerLabel(label));
  // The joint limits SolveCgm1Ik adds (the bench times SolveTake alone).
  c.options.ik.joint_limits = Cgm1JointLimits(model, calibration.rigid);
  return c;
}

// The `small` session reconstructed: `dir` when given (made by `hamilton synth --preset small
// --out DIR && hamilton run DIR`), else generated, calibrated and reconstructed here (seed 1,
// `hamilton synth`'s default) in a temporary folder, labelled with the true skeleton.
std::filesystem::path SmallSession(const std::string& dir) {
  if (!dir.empty()) return dir;
  const std::filesystem::path d = std::filesystem::temp_directory_path() / "hamilton_ik_bench";
  std::filesystem::remove_all(d);
  std::fprintf(stderr, "generating, calibrating and reconstructing `small` in %s\n", d.c_str());
  WriteSyntheticSession(GenerateSyntheticSession(SyntheticPreset("small")), d);
  // The speed is measured on the true skeleton, so that labelling needs no subject calibration
  // here (`hamilton run` calibrates it from the static take; tests/e2e measures that accuracy).
  std::filesystem::copy_file(SessionPaths(d).truth() / "skeleton.toml",
                             SessionPaths(d).skeleton_toml());
  RigCalibrationSummary calibration;
  WriteRigToml(SessionPaths(d).rig_toml(), CalibrateSession(d, {}, &calibration));
  ReconstructSession(d);
  return d;
}

BenchCase SmallCase(const std::string& dir) {
  const SessionPaths paths(SmallSession(dir));
  BenchCase c{"small",
              ReadSkeletonToml(paths.skeleton_toml()),
              ReadMarkerTrajectories(paths.markers()),
              SolveSessionOptions{}.solve,
              ReadSkeletonToml(paths.truth() / "skeleton.toml"),
              ReadJointsCsv(paths.truth() / "joints.csv")};
  return c;
}

}  // namespace
}  // namespace hamilton

int main(int argc, char** argv) {
  CLI::App app("IK frames per second on one core: Hamilton's IK next to a plain Ceres IK");
  std::string data = "../shared/data", small;
  int repeats = 5;
  app.add_option("--data", data, "the shared data folder")->capture_default_str();
  app.add_option("--small", small,
                 "a reconstructed `small` session (default: made here in a temporary folder)");
  app.add_option("--repeats", repeats, "passes over each take; the median is printed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  for (const char* model : {"cgm1", "cgm1-lower"})
    hamilton::Bench(hamilton::PigCase(model, data), repeats);
  hamilton::Bench(hamilton::SmallCase(small), repeats);
  return 0;
}
