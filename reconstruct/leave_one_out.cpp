#include "reconstruct/leave_one_out.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/error.h"
#include "reconstruct/undistort.h"

namespace hamilton {

std::string LeaveOneOutOptions::Check() const {
  if (!(search_radius_px > 0.0)) return "leave_one_out.search_radius_px must be positive";
  if (!(ambiguity_ratio >= 1.0)) return "leave_one_out.ambiguity_ratio must be at least 1";
  return triangulation.Check();
}

int UnambiguousNearest(const std::vector<Centroid>& pixels, const Eigen::Vector2d& projected,
                       double radius_px, double ambiguity_ratio) {
  // Squared distances in the scan (no square root per centroid), the bounds on the distances.
  double best2 = std::numeric_limits<double>::infinity(), second2 = best2;
  int best_index = -1;
  for (int k = 0; k < static_cast<int>(pixels.size()); ++k) {
    const double d2 = (pixels[k].pixel - projected).squaredNorm();
    if (d2 < best2) {
      second2 = best2;
      best2 = d2;
      best_index = k;
    } else if (d2 < second2) {
      second2 = d2;
    }
  }
  const double best = std::sqrt(best2);
  if (!(best <= radius_px) || std::sqrt(second2) < ambiguity_ratio * best) return -1;
  return best_index;
}

namespace {

// The point triangulated from its views without camera c: its own position when c has no view
// of it (or when not `retriangulate`), nullopt when fewer than two other views remain or the
// triangulation fails.
std::optional<Eigen::Vector3d> PointWithout(const Rig& rig, const FrameViews& views,
                                            const FramePoint& point, int c, bool retriangulate,
                                            const TriangulationOptions& options) {
  const bool has_c = std::any_of(point.views.begin(), point.views.end(),
                                 [c](const std::pair<int, int>& v) { return v.first == c; });
  if (point.num_views() - (has_c ? 1 : 0) < 2) return std::nullopt;
  if (!has_c || !retriangulate) return point.position;
  std::vector<PointView> others;
  for (const auto& [camera, k] : point.views)
    if (camera != c)
      others.push_back({camera, views.views[camera].pixels[k], views.views[camera].normalized[k]});
  const std::optional<TriangulatedPoint> again = Triangulate(rig, others, options);
  if (!again) return std::nullopt;
  return again->point_in_world;
}

// camera.Project(point, min_depth) with the rotation as a matrix (cam_from_world's, computed
// once a call): the same pixel to rounding (~1e-12 px), without a quaternion product per point.
std::optional<Eigen::Vector2d> ProjectThrough(const Camera& camera, const Eigen::Matrix3d& rotation,
                                              const Eigen::Vector3d& point, double min_depth) {
  const Eigen::Vector3d in_cam = rotation * point + camera.cam_from_world.translation;
  if (!(in_cam.z() > min_depth)) return std::nullopt;
  Eigen::Vector2d pixel;
  ProjectPointInCamera(camera.intrinsics.data(), in_cam.data(), pixel.data());
  return pixel;
}

// Camera c's centroid of the point: its own view, else an unambiguous one near the projection.
// UnambiguousNearest answers -1 unless a centroid lies within the search radius: where the
// camera's index finds none within a hair more (1e-9 relative, far above the rounding of the
// distances), the scan is skipped with the same answer.
int CentroidOf(const FramePoint& point, int c, const std::vector<Centroid>& centroids,
               const Eigen::Vector2d& projected, const LeaveOneOutOptions& options,
               LeaveOneOutBuffers* buffers) {
  for (const auto& [camera, k] : point.views)
    if (camera == c) return k;
  if (!buffers->indexed[c]) {
    std::vector<Eigen::Vector2d>& pixels = buffers->pixels[c];
    pixels.resize(centroids.size());
    for (size_t k = 0; k < centroids.size(); ++k) pixels[k] = centroids[k].pixel;
    buffers->indexes[c].Build(pixels);
    buffers->indexed[c] = 1;
  }
  if (buffers->indexes[c].Nearest(projected, options.search_radius_px * (1.0 + 1e-9)) < 0)
    return -1;
  return UnambiguousNearest(centroids, projected, options.search_radius_px,
                            options.ambiguity_ratio);
}

}  // namespace

std::vector<std::vector<LeaveOneOutSample>> LeaveOneOutResiduals(
    const Rig& rig, int frame, const std::vector<const std::vector<Centroid>*>& centroids,
    const std::vector<FramePoint>& points, const LeaveOneOutOptions& options, int only_camera) {
  LeaveOneOutBuffers buffers;
  std::vector<std::vector<LeaveOneOutSample>> samples;
  LeaveOneOutResiduals(rig, frame, centroids, points, options, only_camera, &buffers, &samples);
  return samples;
}

void LeaveOneOutResiduals(const Rig& rig, int frame,
                          const std::vector<const std::vector<Centroid>*>& centroids,
                          const std::vector<FramePoint>& points, const LeaveOneOutOptions& options,
                          int only_camera, LeaveOneOutBuffers* buffers,
                          std::vector<std::vector<LeaveOneOutSample>>* samples) {
  CheckArgument(centroids.size() == rig.cameras.size(),
                "LeaveOneOutResiduals: one centroid list per rig camera is needed");
  // Undistorted views only for the triangulations again.
  const FrameViews views = options.retriangulate ? UndistortFrame(rig, centroids) : FrameViews{};
  const int n = static_cast<int>(rig.cameras.size());
  samples->resize(n);
  for (int c = 0; c < n; ++c) {
    (*samples)[c].clear();
    if (only_camera < 0 || c == only_camera) (*samples)[c].reserve(points.size());
  }
  buffers->pixels.resize(n);
  buffers->indexes.resize(n);
  buffers->indexed.assign(n, 0);
  buffers->rotations.resize(n);
  for (int c = 0; c < n; ++c)
    buffers->rotations[c] = rig.cameras[c].cam_from_world.RotationMatrix();
  const std::vector<Centroid> none;
  for (const FramePoint& point : points) {
    for (int c = 0; c < n; ++c) {
      if (only_camera >= 0 && c != only_camera) continue;
      const std::vector<Centroid>& own = centroids[c] ? *centroids[c] : none;
      if (own.empty()) continue;
      const std::optional<Eigen::Vector3d> position =
          PointWithout(rig, views, point, c, options.retriangulate, options.triangulation);
      if (!position) continue;
      const Camera& camera = rig.cameras[c];
      const std::optional<Eigen::Vector2d> projected = ProjectThrough(
          camera, buffers->rotations[c], *position, options.triangulation.min_depth_m);
      if (!projected || !camera.InImage(*projected)) continue;
      const int k = CentroidOf(point, c, own, *projected, options, buffers);
      if (k < 0) continue;
      (*samples)[c].push_back({frame, *position, own[k].pixel, own[k].pixel - *projected});
    }
  }
}

}  // namespace hamilton
