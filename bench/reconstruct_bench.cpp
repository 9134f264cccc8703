// Reconstruct speed on one core (issue 12): frames per second of `small` (8 cameras, 45 markers,
// 240 Hz) and `hard` (the same rig, 6 s of a fast gait with reflections, spurious blobs, merges
// and long occlusions) through Hamilton's reconstruction, stage by stage, next to the peer:
// OpenCV's cv::undistortPoints + cv::triangulatePoints with the true correspondence given (the
// peer's input, read from the generator's truth by the bench alone; Hamilton never sees it). The
// peer triangulates each marker from the first two cameras that hold its centroid, one
// triangulatePoints call per camera pair and frame. Hamilton's correspondence is measured both
// ways: predicted (reconstruct/predicted_matching.h, the default) and full (the combinatorial
// epipolar matcher on every frame), each with the ghost filter, and the whole Reconstruct call
// both ways; the predicted points are compared with the full matcher's. Then the solve (the dense
// IK, solve/solve_take.h, of the reconstructed take) and reconstruct + solve together as frames/s
// and as a real-time factor at the take's rate. All on the calling thread, CPU time of that
// thread; each figure is the median of --repeats passes over the take. Run:
//   taskset -c 1 env HAMILTON_THREADS=1 build/bench/reconstruct_bench --repeats 5
// Sessions are generated (seed --seed) into --dir/<preset> once and reused when their rig.toml
// exists: `small` calibrated from its board take, `hard` on its true rig (its calibration is not
// what is measured); both labelled with the true skeleton. Figures: docs/reconstruct_speed.md.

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
#include "reconstruct/bump_check.h"
#include "reconstruct/capture_reflections.h"
#include "reconstruct/correspondence.h"
#include "reconstruct/label_confidence.h"
#include "reconstruct/labelling.h"
#include "reconstruct/predicted_matching.h"
#include "reconstruct/reconstruct_session.h"
#include "reconstruct/track_rays.h"
#include "reconstruct/tracking.h"
#include "reconstruct/undistort.h"
#include "solve/solve_session.h"
#include "solve/solve_take.h"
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
  std::printf("%-40s %10.2f %10.2f %12.0f\n", stage, 1e3 * seconds, 1e6 * seconds / frames,
              frames / seconds);
}

// The session folder: written unless its rig.toml exists, then calibrated (`small`) or given its
// true rig (`hard`), and the true skeleton as skeleton.toml (subject calibration is not timed).
void PrepareSession(const SyntheticSession& session, bool calibrate,
                    const std::filesystem::path& dir) {
  const SessionPaths paths(dir);
  if (std::filesystem::exists(paths.rig_toml())) return;
  std::fprintf(stderr, "writing %s\n", dir.c_str());
  WriteSyntheticSession(session, dir);
  std::filesystem::copy_file(paths.truth() / "skeleton.toml", paths.skeleton_toml(),
                             std::filesystem::copy_options::overwrite_existing);
  if (!calibrate) {
    std::filesystem::copy_file(paths.truth() / "rig.toml", paths.rig_toml());
    return;
  }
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

// The points of every frame, in stretches as Reconstruct makes them, from undistorted frames.
std::vector<std::vector<FramePoint>> MatchTake(const Rig& rig, const std::vector<FrameViews>& views,
                                               const ReconstructOptions& options,
                                               PredictedMatchingSummary* summary) {
  const RigGeometry geometry = ComputeRigGeometry(rig);  // once a take, as Reconstruct does
  std::vector<std::vector<FramePoint>> frames(views.size());
  const int stretch = options.predicted_matching.stretch_frames;
  *summary = {};
  for (size_t first = 0; first < views.size(); first += stretch) {
    PredictedMatcher matcher(options.correspondence, options.ghosts, options.predicted_matching);
    for (size_t f = first; f < std::min(views.size(), first + stretch); ++f) {
      int ghosts = 0;
      if (options.predicted_matching.enabled) {
        frames[f] = matcher.Next(rig, geometry, views[f], &ghosts);
      } else {
        frames[f] = FindCorrespondences(rig, geometry, views[f], options.correspondence);
        DropGhostPoints(rig, geometry, options.ghosts, &frames[f]);
      }
    }
    summary->Add(matcher.summary());
  }
  return frames;
}

// How the predicted points compare with the full matcher's, frame by frame: frames with the same
// views (as sets of points), and the largest distance between points of the same views.
void ComparePoints(const std::vector<std::vector<FramePoint>>& predicted,
                   const std::vector<std::vector<FramePoint>>& full) {
  int same = 0;
  long points = 0, missing = 0, extra = 0;
  double max_m = 0.0;
  for (size_t f = 0; f < full.size(); ++f) {
    std::map<std::vector<std::pair<int, int>>, Eigen::Vector3d> by_views;
    for (const FramePoint& p : full[f]) by_views[p.views] = p.position;
    int found = 0;
    for (const FramePoint& p : predicted[f]) {
      const auto it = by_views.find(p.views);
      if (it == by_views.end()) {
        ++extra;
        continue;
      }
      ++found;
      max_m = std::max(max_m, (it->second - p.position).norm());
    }
    missing += static_cast<long>(full[f].size()) - found;
    points += static_cast<long>(full[f].size());
    same +=
        found == static_cast<int>(full[f].size()) && found == static_cast<int>(predicted[f].size());
  }
  std::printf(
      "predicted vs full: %d of %zu frames with the same points; of %ld full points %ld "
      "missing, %ld predicted points not among them; max distance %.2g m\n",
      same, full.size(), points, missing, extra, max_m);
}

// The stages of "rest" timed one by one, each as Reconstruct calls it on this take, on the points
// of MatchTake (the predicted matcher without the reflection masks); the label confidences over
// one stretch per label, the take's whole extent (Reconstruct's stretches are its tracks, about as
// many).
struct RestTimes {
  double reflections = 0.0, bump_check = 0.0, tracking = 0.0, labelling = 0.0, confidences = 0.0;
};

RestTimes TimeRest(const Rig& rig, const std::vector<CameraCentroids>& centroids,
                   const std::vector<std::vector<FramePoint>>& points, const Skeleton& skeleton,
                   const MarkerTrajectories& labelled, double rate_hz,
                   const ReconstructOptions& options, int repeats) {
  RestTimes times;
  std::vector<CameraCentroids> masked;  // as Reconstruct masks: a copy only where a spot is
  times.reflections = MedianSeconds(repeats, [&] {
    MaskedCentroids(centroids, FindCaptureReflections(rig, centroids, options.reflections), &masked,
                    nullptr);
  });
  BumpCheckOptions bump_check = options.bump_check;
  bump_check.num_threads = 1;
  // On the centroids the bench's points index (matched without the reflection masks).
  times.bump_check = MedianSeconds(
      repeats, [&] { CheckBumpedCameras(rig, {}, {}, centroids, points, bump_check); });
  std::vector<Track> tracks;
  times.tracking = MedianSeconds(repeats, [&] {
    tracks = ApplyTrackRayRules(TrackPoints(points, rate_hz, options.tracking), points,
                                options.track_rays);
  });
  times.labelling = MedianSeconds(
      repeats, [&] { LabelTracks(skeleton, points, tracks, rate_hz, options.labelling); });
  std::vector<LabelStretch> stretches;
  for (int m = 0; m < labelled.num_markers(); ++m)
    if (m < static_cast<int>(skeleton.markers.size()))
      stretches.push_back({m, 0, labelled.num_frames - 1, false});
  times.confidences =
      MedianSeconds(repeats, [&] { LabelConfidences(skeleton, labelled, stretches); });
  return times;
}

void Bench(const std::string& preset, const std::filesystem::path& dir, uint64_t seed,
           int repeats) {
  SyntheticSessionOptions synthetic = SyntheticPreset(preset);
  synthetic.seed = seed;
  const SyntheticSession truth_session = GenerateSyntheticSession(synthetic);
  PrepareSession(truth_session, preset == "small", dir);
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
  std::vector<const std::vector<Centroid>*> lists(rig.cameras.size());
  const double undistort_before = MedianSeconds(repeats, [&] {
    for (int f = 0; f < frames; ++f) {
      for (size_t c = 0; c < rig.cameras.size(); ++c) lists[c] = &centroids[c].frames[f];
      undistorted[f] = UndistortFrame(rig, lists);
    }
  });
  const double undistort = MedianSeconds(repeats, [&] {
    const RigUndistorter undistorter(rig);  // once a take, as Reconstruct does
    for (int f = 0; f < frames; ++f) {
      for (size_t c = 0; c < rig.cameras.size(); ++c) lists[c] = &centroids[c].frames[f];
      undistorter.Undistort(lists, &undistorted[f]);
    }
  });
  ReconstructOptions predicted_options, full_options;
  predicted_options.num_threads = full_options.num_threads = 1;
  full_options.predicted_matching.enabled = false;
  PredictedMatchingSummary predicted_summary, unused;
  std::vector<std::vector<FramePoint>> predicted_points, full_points;
  const double full = MedianSeconds(
      repeats, [&] { full_points = MatchTake(rig, undistorted, full_options, &unused); });
  const double predicted = MedianSeconds(repeats, [&] {
    predicted_points = MatchTake(rig, undistorted, predicted_options, &predicted_summary);
  });
  MarkerTrajectories trajectories;
  ReconstructSummary summary;
  const double whole_full = MedianSeconds(repeats, [&] {
    trajectories = Reconstruct(rig, centroids, session.rate_hz, &skeleton, full_options, &summary);
  });
  const double whole = MedianSeconds(repeats, [&] {
    trajectories =
        Reconstruct(rig, centroids, session.rate_hz, &skeleton, predicted_options, &summary);
  });
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "hamilton_recbench";
  std::filesystem::create_directories(out);
  const double write = MedianSeconds(repeats, [&] {
    WriteC3dTrajectories(out / "markers.c3d", trajectories);
    WriteTrc(out / "markers.trc", trajectories);
  });
  const SolveOptions solve_options = SolveSessionOptions{}.solve;
  const double solve =
      MedianSeconds(repeats, [&] { SolveTake(skeleton, trajectories, solve_options); });
  const RestTimes rest = TimeRest(rig, centroids, predicted_points, skeleton, trajectories,
                                  session.rate_hz, predicted_options, repeats);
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

  std::printf("%s: %d frames, %d cameras, %ld centroids; median of %d passes, one thread\n",
              preset.c_str(), frames, summary.cameras, summary.centroids, repeats);
  std::printf("%-40s %10s %10s %12s\n", "stage", "ms", "us/frame", "frames/s");
  PrintRow("read capture/*.csv", read, frames);
  PrintRow("undistort, per frame (before)", undistort_before, frames);
  PrintRow("undistort, tables once a take", undistort, frames);
  PrintRow("correspondence full + ghost filter", full, frames);
  PrintRow("correspondence predicted + ghost filter", predicted, frames);
  PrintRow("rest (reflections, tracking, labelling...)", whole - undistort - predicted, frames);
  PrintRow("  of which reflection masks", rest.reflections, frames);
  PrintRow("  of which bump check (one round)", rest.bump_check, frames);
  PrintRow("  of which tracking", rest.tracking, frames);
  PrintRow("  of which labelling", rest.labelling, frames);
  PrintRow("  of which label confidences", rest.confidences, frames);
  PrintRow("Reconstruct, full matcher", whole_full, frames);
  PrintRow("Reconstruct, predicted (default)", whole, frames);
  PrintRow("write markers.c3d + .trc", write, frames);
  PrintRow("peer: undistortPoints+triangulate", peer, frames);
  PrintRow("solve (dense IK)", solve, frames);
  PrintRow("Reconstruct predicted + solve", whole + solve, frames);
  std::printf("real-time factor at %.0f Hz: reconstruct + solve %.1f x (full matcher: %.1f x)\n",
              session.rate_hz, frames / session.rate_hz / (whole + solve),
              frames / session.rate_hz / (whole_full + solve));
  const long all = predicted_summary.predicted_points + predicted_summary.full_points;
  std::printf(
      "predicted matching: %.1f %% of %ld points from predictions, %ld ambiguous and %ld "
      "unverified predictions left to the full matcher\n",
      100.0 * predicted_summary.predicted_points / std::max(1L, all), all,
      predicted_summary.ambiguous, predicted_summary.unverified);
  ComparePoints(predicted_points, full_points);
  std::printf("Hamilton: %.2f points/frame, %.3f px mean residual, coverage %.4f\n",
              summary.points_per_frame, summary.mean_residual_px, summary.coverage);
  std::printf("peer: %.2f points/frame (true correspondence), RMSE %.3f mm against truth\n\n",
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
  std::vector<std::string> presets = {"small", "hard"};
  app.add_option("--dir", dir,
                 "sessions' folder (<dir>/<preset>, made here unless it has rig.toml)")
      ->capture_default_str();
  app.add_option("--presets", presets, "synthetic presets to measure")->capture_default_str();
  app.add_option("--seed", seed, "seed of the `small` session")->capture_default_str();
  app.add_option("--repeats", repeats, "passes over the take; the median is printed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  for (const std::string& preset : presets)
    hamilton::Bench(preset, std::filesystem::path(dir) / preset, seed, repeats);
  return 0;
}
