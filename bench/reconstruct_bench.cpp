// Reconstruct speed on one core (issue 12): frames per second of `small` (8 cameras, 45 markers,
// 240 Hz) through Hamilton's reconstruction, stage by stage, next to the peer: OpenCV's
// cv::undistortPoints + cv::triangulatePoints with the true correspondence given (the peer's
// input, read from the generator's truth by the bench alone; Hamilton never sees it). The peer
// triangulates each marker from the first two cameras that hold its centroid, one
// triangulatePoints call per camera pair and frame. All on the calling thread, CPU time of that
// thread; each figure is the median of --repeats passes over the take. Stages: reading the
// centroid files, undistortion (UndistortFrame), correspondence and triangulation
// (FindCorrespondences), the whole Reconstruct call (undistortion, correspondence, tracking,
// labelling, smoothing, gap filling; "rest" is the whole minus the two before) and writing the
// C3D and TRC files. Run:
//   taskset -c 1 env HAMILTON_THREADS=1 build/bench/reconstruct_bench --repeats 5
// The session is generated (seed --seed) and calibrated once into --dir, reused when its rig.toml
// exists. Figures: docs/reconstruct_speed.md.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "bench/thread_cpu_time.h"
#include "calib/calibrate_rig.h"
#include "core/io/c3d.h"
#include "core/io/text_io.h"
#include "core/io/trc.h"
#include "core/session.h"
#include "reconstruct/correspondence.h"
#include "reconstruct/reconstruct_session.h"
#include "reconstruct/undistort.h"
#include "synthetic/capture.h"
#include "synthetic/synthetic_session.h"

namespace hamilton {
namespace {

// Median CPU seconds of `repeats` runs of `run`.
double MedianSeconds(int repeats, const std::function<void()>& run) {
  std::vector<double> seconds;
  for (int r = 0; r < repeats; ++r) {
    const double start = ThreadCpuSeconds();
    run();
    seconds.push_back(ThreadCpuSeconds() - start);
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

void PrintRow(const char* stage, double seconds, int frames) {
  std::printf("%-34s %10.2f %10.2f %12.0f\n", stage, 1e3 * seconds, 1e6 * seconds / frames,
              frames / seconds);
}

// The session folder: written and calibrated unless its rig.toml exists.
void PrepareSession(const SyntheticSession& session, const std::filesystem::path& dir) {
  const SessionPaths paths(dir);
  if (std::filesystem::exists(paths.rig_toml())) return;
  std::fprintf(stderr, "writing and calibrating `small` in %s\n", dir.c_str());
  WriteSyntheticSession(session, dir);
  RigCalibrationSummary calibration;
  WriteRigToml(paths.rig_toml(), CalibrateSession(dir, {}, &calibration));
}

// The peer's per-camera inputs: [R | t] and the lens for cv::undistortPoints.
struct PeerCamera {
  cv::Matx34d projection;
  cv::Matx33d k;
  std::vector<double> distortion;
};

std::vector<PeerCamera> PeerCameras(const Rig& rig) {
  std::vector<PeerCamera> cameras;
  for (const Camera& camera : rig.cameras) {
    PeerCamera peer;
    const Eigen::Matrix3d r = camera.cam_from_world.RotationMatrix();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) peer.projection(i, j) = r(i, j);
      peer.projection(i, 3) = camera.cam_from_world.translation[i];
    }
    const Eigen::Matrix3d k = camera.K();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) peer.k(i, j) = k(i, j);
    peer.distortion.assign(camera.intrinsics.begin() + kK1, camera.intrinsics.end());
    cameras.push_back(peer);
  }
  return cameras;
}

// One frame through the peer: undistortion of every camera's centroids, then one
// triangulatePoints call per camera pair holding markers. Adds each point's squared error
// against truth to *sum_m2 and counts the points.
void PeerFrame(const std::vector<PeerCamera>& cameras, const CaptureTake& capture,
               const MarkerTrajectories& truth, int f, double* sum_m2, long* points) {
  const int n = static_cast<int>(cameras.size());
  std::vector<std::vector<cv::Point2d>> normalized(n);
  // views[marker]: (camera, row) of its centroids.
  std::vector<std::vector<std::pair<int, int>>> views(capture.num_markers);
  for (int c = 0; c < n; ++c) {
    const std::vector<Centroid>& centroids = capture.centroids[c].frames[f];
    if (centroids.empty()) continue;
    std::vector<cv::Point2d> pixels;
    pixels.reserve(centroids.size());
    for (const Centroid& centroid : centroids)
      pixels.emplace_back(centroid.pixel.x(), centroid.pixel.y());
    cv::undistortPoints(pixels, normalized[c], cameras[c].k, cameras[c].distortion);
    const std::vector<int>& source = capture.source[c][f];
    for (int row = 0; row < static_cast<int>(source.size()); ++row)
      if (source[row] >= 0) views[source[row]].emplace_back(c, row);
  }
  std::map<std::pair<int, int>, std::vector<int>> by_pair;  // (a, b) -> markers
  for (int m = 0; m < capture.num_markers; ++m)
    if (views[m].size() >= 2) by_pair[{views[m][0].first, views[m][1].first}].push_back(m);
  for (const auto& [pair, markers] : by_pair) {
    std::vector<cv::Point2d> xa, xb;
    for (int m : markers) {
      xa.push_back(normalized[pair.first][views[m][0].second]);
      xb.push_back(normalized[pair.second][views[m][1].second]);
    }
    cv::Mat homogeneous;
    cv::triangulatePoints(cameras[pair.first].projection, cameras[pair.second].projection, xa, xb,
                          homogeneous);
    for (int k = 0; k < static_cast<int>(markers.size()); ++k) {
      const double w = homogeneous.at<double>(3, k);
      const Eigen::Vector3d p(homogeneous.at<double>(0, k) / w, homogeneous.at<double>(1, k) / w,
                              homogeneous.at<double>(2, k) / w);
      *sum_m2 += (p - truth.At(f, markers[k])).squaredNorm();
      ++*points;
    }
  }
}

void Bench(const std::filesystem::path& dir, uint64_t seed, int repeats) {
  SyntheticSessionOptions synthetic = SyntheticPreset("small");
  synthetic.seed = seed;
  const SyntheticSession truth_session = GenerateSyntheticSession(synthetic);
  PrepareSession(truth_session, dir);
  const SessionPaths paths(dir);
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  const Rig rig = ReadRigToml(paths.rig_toml(), session.cameras);
  const Skeleton skeleton = ReadSkeletonToml(paths.skeleton_toml());
  const int frames = session.frames;

  std::vector<CameraCentroids> centroids;
  const double read = MedianSeconds(repeats, [&] {
    centroids.clear();
    for (const std::string& name : session.cameras)
      centroids.push_back(ReadCentroidCsv(paths.capture_csv(name), frames));
  });
  std::vector<FrameViews> undistorted(frames);
  const double undistort = MedianSeconds(repeats, [&] {
    std::vector<const std::vector<Centroid>*> views(rig.cameras.size());
    for (int f = 0; f < frames; ++f) {
      for (size_t c = 0; c < rig.cameras.size(); ++c) views[c] = &centroids[c].frames[f];
      undistorted[f] = UndistortFrame(rig, views);
    }
  });
  long points = 0;
  const double correspondence = MedianSeconds(repeats, [&] {
    points = 0;
    const RigGeometry geometry = ComputeRigGeometry(rig);  // once a take, as Reconstruct does
    for (int f = 0; f < frames; ++f)
      points += FindCorrespondences(rig, geometry, undistorted[f]).size();
  });
  ReconstructOptions options;
  options.num_threads = 1;
  MarkerTrajectories trajectories;
  ReconstructSummary summary;
  const double whole = MedianSeconds(repeats, [&] {
    trajectories = Reconstruct(rig, centroids, session.rate_hz, &skeleton, options, &summary);
  });
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "hamilton_recbench";
  std::filesystem::create_directories(out);
  const double write = MedianSeconds(repeats, [&] {
    WriteC3dTrajectories(out / "markers.c3d", trajectories);
    WriteTrc(out / "markers.trc", trajectories);
  });
  const std::vector<PeerCamera> peer_cameras = PeerCameras(rig);
  double sum_m2 = 0.0;
  long peer_points = 0;
  const double peer = MedianSeconds(repeats, [&] {
    sum_m2 = 0.0;
    peer_points = 0;
    for (int f = 0; f < frames; ++f)
      PeerFrame(peer_cameras, truth_session.capture, truth_session.markers, f, &sum_m2,
                &peer_points);
  });

  std::printf("small: %d frames, %d cameras, %ld centroids; median of %d passes, one thread\n",
              frames, summary.cameras, summary.centroids, repeats);
  std::printf("%-34s %10s %10s %12s\n", "stage", "ms", "us/frame", "frames/s");
  PrintRow("read capture/*.csv", read, frames);
  PrintRow("undistort", undistort, frames);
  PrintRow("correspondence + triangulation", correspondence, frames);
  PrintRow("rest (tracking, labelling, ...)", whole - undistort - correspondence, frames);
  PrintRow("Reconstruct (all of the above - read)", whole, frames);
  PrintRow("write markers.c3d + .trc", write, frames);
  PrintRow("peer: undistortPoints+triangulate", peer, frames);
  std::printf("Hamilton: %.2f points/frame, %.3f px mean residual, coverage %.4f\n",
              static_cast<double>(points) / frames, summary.mean_residual_px, summary.coverage);
  std::printf("peer: %.2f points/frame (true correspondence), RMSE %.3f mm against truth\n",
              static_cast<double>(peer_points) / frames,
              1e3 * std::sqrt(sum_m2 / std::max(1L, peer_points)));
}

}  // namespace
}  // namespace hamilton

int main(int argc, char** argv) {
  CLI::App app("Reconstruct frames per second on one core, stage by stage, beside OpenCV");
  std::string dir =
      (std::filesystem::temp_directory_path() / "hamilton_reconstruct_bench").string();
  uint64_t seed = 1;
  int repeats = 5;
  app.add_option("--dir", dir, "session folder (made and calibrated here unless it has rig.toml)")
      ->capture_default_str();
  app.add_option("--seed", seed, "seed of the `small` session")->capture_default_str();
  app.add_option("--repeats", repeats, "passes over the take; the median is printed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  hamilton::Bench(dir, seed, repeats);
  return 0;
}
