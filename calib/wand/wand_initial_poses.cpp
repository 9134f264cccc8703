#include "calib/wand/wand_initial_poses.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "calib/camera_graph.h"
#include "calib/pose_averaging.h"
#include "calib/wand/ray_triangulation.h"
#include "calib/wand/short_wand.h"
#include "core/error.h"

namespace hamilton {

namespace {

// Normalised undistorted points of the frames both cameras saw, marker by marker, and the frame
// of each point.
struct PairPoints {
  std::vector<cv::Point2d> a, b;
  std::vector<int> frame;
};

// The PairPoints of the two sightings, marker by marker; with both_orders (a two-marker wand,
// whose ends are not told apart) each frame as the four correspondences a0-b0, a1-b1, a0-b1,
// a1-b0 instead (one of the two orderings is right).
PairPoints SharedPoints(const Camera& a, const Camera& b,
                        const std::map<int, std::vector<Eigen::Vector2d>>& sightings_a,
                        const std::map<int, std::vector<Eigen::Vector2d>>& sightings_b,
                        bool both_orders = false) {
  PairPoints points;
  for (const auto& [frame, pixels_a] : sightings_a) {
    const auto it = sightings_b.find(frame);
    if (it == sightings_b.end()) continue;
    std::vector<std::pair<size_t, size_t>> pairs;
    if (both_orders) {
      pairs = {{0, 0}, {1, 1}, {0, 1}, {1, 0}};
    } else {
      for (size_t m = 0; m < pixels_a.size(); ++m) pairs.emplace_back(m, m);
    }
    for (const auto& [i, j] : pairs) {
      const Eigen::Vector2d na = a.UndistortToNormalized(pixels_a[i]);
      const Eigen::Vector2d nb = b.UndistortToNormalized(it->second[j]);
      points.a.emplace_back(na.x(), na.y());
      points.b.emplace_back(nb.x(), nb.y());
      points.frame.push_back(frame);
    }
  }
  return points;
}

Ray RayThrough(const Rigid3d& cam_from_a, const cv::Point2d& normalized) {
  const Rigid3d a_from_cam = cam_from_a.Inverse();
  return {a_from_cam.translation,
          (a_from_cam.rotation * Eigen::Vector3d(normalized.x, normalized.y, 1.0)).normalized()};
}

// The triangulated wand length (first to last marker) of every frame whose points are all
// inliers, in units of the pair's baseline.
std::vector<double> WandLengths(const PairPoints& points, const cv::Mat& mask,
                                const Rigid3d& b_from_a, size_t num_markers) {
  std::vector<double> lengths;
  for (size_t start = 0; start + num_markers <= points.a.size(); start += num_markers) {
    bool inliers = true;
    for (size_t m = 0; m < num_markers; ++m)
      inliers = inliers && mask.at<uchar>(static_cast<int>(start + m)) != 0;
    if (!inliers) continue;
    std::optional<Eigen::Vector3d> ends[2];
    for (int e = 0; e < 2; ++e) {
      const size_t i = start + (e == 0 ? 0 : num_markers - 1);
      ends[e] = NearestPointToRays(
          {RayThrough(Rigid3d(), points.a[i]), RayThrough(b_from_a, points.b[i])});
    }
    if (ends[0] && ends[1]) lengths.push_back((*ends[1] - *ends[0]).norm());
  }
  return lengths;
}

double MeanFocal(const Camera& a, const Camera& b) {
  return 0.25 * (a.fx() + a.fy() + b.fx() + b.fy());
}

// Thins `points` (groups of `group` consecutive points, one frame each) evenly to at most
// options.max_points, then OpenCV's five-point RANSAC; `mask` gets the inliers.
cv::Mat FindEssential(const Camera& a, const Camera& b, const WandPairOptions& options,
                      size_t group, PairPoints* points, cv::Mat* mask) {
  const size_t frames = points->a.size() / group;
  const size_t max_frames = std::max<size_t>(5, options.max_points / group);
  if (frames > max_frames) {
    PairPoints thinned;
    for (size_t k = 0; k < max_frames; ++k) {
      const size_t f = k * frames / max_frames;
      for (size_t m = 0; m < group; ++m) {
        thinned.a.push_back(points->a[f * group + m]);
        thinned.b.push_back(points->b[f * group + m]);
        thinned.frame.push_back(points->frame[f * group + m]);
      }
    }
    *points = std::move(thinned);
  }
  return cv::findEssentialMat(points->a, points->b, cv::Mat::eye(3, 3, CV_64F), cv::RANSAC,
                              options.ransac_confidence,
                              options.ransac_threshold_px / MeanFocal(a, b), 1000, *mask);
}

// A one-marker wand has no length: the pair pose (camera_from_parent, unit baseline) is scaled
// into the units of the cameras placed so far by the median ratio of the depths, in the parent's
// frame, of the points those cameras triangulate and the pair triangulates. 1 while only the
// root is placed (or no frame is shared with two placed cameras).
double ChainScale(const std::vector<Camera>& cameras, const std::vector<Rigid3d>& cam_from_root,
                  const std::vector<bool>& placed, const WandSightings& sightings, int parent,
                  int camera, const Rigid3d& camera_from_parent) {
  std::vector<double> ratios;
  for (const auto& [frame, pixels] : sightings[camera]) {
    const auto seen = sightings[parent].find(frame);
    if (seen == sightings[parent].end()) continue;
    std::vector<Ray> rays;
    for (size_t c = 0; c < cameras.size(); ++c) {
      const auto it = sightings[c].find(frame);
      if (!placed[c] || it == sightings[c].end()) continue;
      const Rigid3d root_from_cam = cam_from_root[c].Inverse();
      const Eigen::Vector2d n = cameras[c].UndistortToNormalized(it->second[0]);
      rays.push_back(
          {root_from_cam.translation, (root_from_cam.rotation * n.homogeneous()).normalized()});
    }
    if (rays.size() < 2) continue;
    const std::optional<Eigen::Vector3d> in_root = NearestPointToRays(rays);
    const Eigen::Vector2d na = cameras[parent].UndistortToNormalized(seen->second[0]);
    const Eigen::Vector2d nb = cameras[camera].UndistortToNormalized(pixels[0]);
    const std::optional<Eigen::Vector3d> in_pair =
        NearestPointToRays({RayThrough(Rigid3d(), {na.x(), na.y()}),
                            RayThrough(camera_from_parent, {nb.x(), nb.y()})});
    if (!in_root || !in_pair || !(in_pair->z() > 0.0)) continue;
    const double depth = (cam_from_root[parent] * *in_root).z();
    if (depth > 0.0) ratios.push_back(depth / in_pair->z());
  }
  return ratios.empty() ? 1.0 : Median(ratios);
}

}  // namespace

std::string WandPairOptions::Check() const {
  if (min_shared_frames < 5) return "WandPairOptions: min_shared_frames must be at least 5";
  if (!(ransac_threshold_px > 0.0)) return "WandPairOptions: ransac_threshold_px must be positive";
  if (!(ransac_confidence > 0.0 && ransac_confidence < 1.0))
    return "WandPairOptions: ransac_confidence must be in (0, 1)";
  if (max_points < 15) return "WandPairOptions: max_points must be at least 15";
  if (!(end_margin_px > 0.0)) return "WandPairOptions: end_margin_px must be positive";
  return "";
}

WandPairPose EstimateWandPairPose(const Camera& a, const Camera& b,
                                  const std::map<int, std::vector<Eigen::Vector2d>>& sightings_a,
                                  const std::map<int, std::vector<Eigen::Vector2d>>& sightings_b,
                                  const std::vector<double>& markers_m,
                                  const WandPairOptions& options) {
  WandPairPose result;
  const size_t num_markers = markers_m.size();
  std::map<int, std::vector<Eigen::Vector2d>> ordered_b;
  if (num_markers == 2) {
    // The ends of a two-marker wand are not told apart: both orderings go into one RANSAC, whose
    // essential matrix then orders camera b's ends like camera a's.
    PairPoints both = SharedPoints(a, b, sightings_a, sightings_b, true);
    if (static_cast<int>(both.a.size() / 4) < options.min_shared_frames) return result;
    cv::Mat both_mask;
    const cv::Mat E0 = FindEssential(a, b, options, 4, &both, &both_mask);
    if (E0.rows < 3 || E0.cols != 3) return result;
    Eigen::Matrix3d E;
    cv::cv2eigen(cv::Mat(E0.rowRange(0, 3)), E);
    ordered_b = OrderEndsLike(a, b, E, sightings_a, sightings_b, options.end_margin_px);
  }
  PairPoints points = SharedPoints(a, b, sightings_a, num_markers == 2 ? ordered_b : sightings_b);
  const size_t frames = points.a.size() / num_markers;
  if (static_cast<int>(frames) < options.min_shared_frames) return result;
  cv::Mat mask;
  const cv::Mat E = FindEssential(a, b, options, num_markers, &points, &mask);
  if (E.rows < 3 || E.cols != 3) return result;
  cv::Mat R, t;
  const int inliers =
      cv::recoverPose(E.rowRange(0, 3), points.a, points.b, cv::Mat::eye(3, 3, CV_64F), R, t, mask);
  if (inliers < options.min_shared_frames) return result;
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  cv::cv2eigen(R, rotation);
  cv::cv2eigen(t, translation);
  Rigid3d b_from_a(Eigen::Quaterniond(rotation).normalized(), translation.normalized());
  result.inliers = inliers;
  if (num_markers == 1) {  // no length: the baseline is the unit (EstimateWandInitialPoses)
    result.b_from_a = b_from_a;
    return result;
  }
  const std::vector<double> lengths = WandLengths(points, mask, b_from_a, num_markers);
  if (static_cast<int>(lengths.size()) < options.min_shared_frames / 2) return WandPairPose();
  const double median = Median(lengths);
  if (!(median > 0.0)) return WandPairPose();
  double sum2 = 0.0;
  for (double l : lengths) sum2 += (l - median) * (l - median);
  result.wand_length_sd_ratio = std::sqrt(sum2 / lengths.size()) / median;
  b_from_a.translation *= (markers_m.back() - markers_m.front()) / median;
  result.b_from_a = b_from_a;
  return result;
}

WandInitialPoses EstimateWandInitialPoses(const std::vector<Camera>& cameras,
                                          const WandSightings& sightings,
                                          const std::vector<double>& markers_m,
                                          const WandPairOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckArgument(cameras.size() == sightings.size(),
                "EstimateWandInitialPoses: one sighting list per camera");
  const int n = static_cast<int>(cameras.size());
  std::vector<std::vector<WandPairPose>> pairs(n, std::vector<WandPairPose>(n));
  CameraGraph graph;
  graph.shared_views.assign(n, std::vector<int>(n, 0));
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      pairs[a][b] = EstimateWandPairPose(cameras[a], cameras[b], sightings[a], sightings[b],
                                         markers_m, options);
      graph.shared_views[a][b] = graph.shared_views[b][a] = pairs[a][b].inliers;
    }
  WandInitialPoses poses;
  poses.pair_inliers = graph.shared_views;
  poses.root = ChooseRootCamera(graph);
  const SpanningTree tree = MaxSpanningTree(graph, poses.root);
  poses.cam_from_root.assign(n, Rigid3d());
  poses.placed.assign(n, false);
  for (int camera : tree.order) {
    poses.placed[camera] = true;
    const int parent = tree.parent[camera];
    if (parent < 0) continue;
    Rigid3d camera_from_parent =
        camera > parent ? pairs[parent][camera].b_from_a : pairs[camera][parent].b_from_a.Inverse();
    if (markers_m.size() == 1) {
      poses.placed[camera] = false;
      camera_from_parent.translation *= ChainScale(cameras, poses.cam_from_root, poses.placed,
                                                   sightings, parent, camera, camera_from_parent);
      poses.placed[camera] = true;
    }
    poses.cam_from_root[camera] = camera_from_parent * poses.cam_from_root[parent];
  }
  return poses;
}

}  // namespace hamilton
