#include "calib/wand/lframe.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "calib/wand/ray_triangulation.h"
#include "core/error.h"
#include "core/rigid_fit.h"

namespace hamilton {

namespace {

struct SteadyBlob {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int frames = 0;
  Eigen::Vector2d Mean() const { return sum / frames; }
};

// The blobs of one camera that stay put over the take (their mean pixel and frame count).
std::vector<SteadyBlob> SteadyBlobs(const CameraCentroids& take, const ReflectionMask& mask,
                                    const LFrameOptions& options) {
  std::vector<SteadyBlob> blobs;
  for (const std::vector<Centroid>& frame : take.frames)
    for (const Centroid& c : mask.Apply(frame)) {
      SteadyBlob* match = nullptr;
      for (SteadyBlob& b : blobs)
        if ((b.Mean() - c.pixel).norm() < options.cluster_px) match = &b;
      if (!match) match = &blobs.emplace_back();
      match->sum += c.pixel;
      ++match->frames;
    }
  std::vector<SteadyBlob> steady;
  for (const SteadyBlob& b : blobs)
    if (b.frames >= options.min_share * static_cast<double>(take.frames.size()))
      steady.push_back(b);
  return steady;
}

struct Marker3d {
  Eigen::Vector3d point;
  std::vector<Ray> rays;
  std::vector<int> cameras;  // per ray: its camera
  std::vector<int> blobs;    // per ray: its steady blob in that camera
};

// Adds ray `r` of camera `camera` (its steady blob `blob`) to `marker` unless it holds it already.
void AddRay(int camera, int blob, const Ray& r, Marker3d* marker) {
  for (const Ray& known : marker->rays)
    if (known.direction == r.direction) return;
  marker->rays.push_back(r);
  marker->cameras.push_back(camera);
  marker->blobs.push_back(blob);
}

// Pairs of rays from two cameras that pass close to each other, merged into markers.
std::vector<Marker3d> TriangulateSteadyBlobs(const std::vector<std::vector<Ray>>& rays,
                                             const LFrameOptions& options) {
  std::vector<Marker3d> markers;
  for (size_t a = 0; a < rays.size(); ++a)
    for (size_t b = a + 1; b < rays.size(); ++b)
      for (size_t i = 0; i < rays[a].size(); ++i)
        for (size_t j = 0; j < rays[b].size(); ++j) {
          const Ray& ra = rays[a][i];
          const Ray& rb = rays[b][j];
          const std::optional<Eigen::Vector3d> p = NearestPointToRays({ra, rb});
          if (!p || DistanceToRay(ra, *p) > 0.5 * options.max_ray_distance_m) continue;
          Marker3d* match = nullptr;
          for (Marker3d& m : markers)
            if ((m.point - *p).norm() < options.merge_m) match = &m;
          if (!match) {
            markers.push_back({*p, {}, {}, {}});
            match = &markers.back();
          }
          AddRay(static_cast<int>(a), static_cast<int>(i), ra, match);
          AddRay(static_cast<int>(b), static_cast<int>(j), rb, match);
          match->point = NearestPointToRays(match->rays).value_or(match->point);
        }
  return markers;
}

// The least-squares scale that takes the distances of points[assignment] to the layout's, or 1
// when `fit_scale` is false.
double ScaleOf(const std::vector<Eigen::Vector3d>& layout, const std::vector<Marker3d>& points,
               const std::vector<int>& assignment, bool fit_scale) {
  if (!fit_scale) return 1.0;
  double cross = 0.0, squares = 0.0;
  for (size_t i = 0; i < assignment.size(); ++i)
    for (size_t j = i + 1; j < assignment.size(); ++j) {
      const double d = (points[assignment[i]].point - points[assignment[j]].point).norm();
      cross += d * (layout[i] - layout[j]).norm();
      squares += d * d;
    }
  return squares > 0.0 ? cross / squares : 1.0;
}

// The largest error between the layout's distances and those of points[assignment] (times
// ScaleOf).
double DistanceError(const std::vector<Eigen::Vector3d>& layout,
                     const std::vector<Marker3d>& points, const std::vector<int>& assignment,
                     bool fit_scale) {
  const double scale = ScaleOf(layout, points, assignment, fit_scale);
  double worst = 0.0;
  for (size_t i = 0; i < assignment.size(); ++i)
    for (size_t j = i + 1; j < assignment.size(); ++j)
      worst = std::max(
          worst,
          std::abs((layout[i] - layout[j]).norm() -
                   scale * (points[assignment[i]].point - points[assignment[j]].point).norm()));
  return worst;
}

// Every injective assignment of layout markers to points within the distance tolerance.
std::vector<std::pair<double, std::vector<int>>> MatchingAssignments(
    const std::vector<Eigen::Vector3d>& layout, const std::vector<Marker3d>& points,
    double tolerance, bool fit_scale) {
  std::vector<std::pair<double, std::vector<int>>> found;
  std::vector<int> assignment;
  std::vector<bool> used(points.size(), false);
  std::function<void()> extend = [&] {
    if (assignment.size() == layout.size()) {
      found.emplace_back(DistanceError(layout, points, assignment, fit_scale), assignment);
      return;
    }
    for (size_t p = 0; p < points.size(); ++p) {
      if (used[p]) continue;
      assignment.push_back(static_cast<int>(p));
      // Prune as soon as one distance is off.
      if (DistanceError(layout, points, assignment, fit_scale) <= tolerance) {
        used[p] = true;
        extend();
        used[p] = false;
      }
      assignment.pop_back();
    }
  };
  extend();
  return found;
}

// The markers triangulated from the placed cameras' steady blobs, each seen by enough cameras;
// `steady` gets every camera's steady blobs (what Marker3d::blobs index).
std::vector<Marker3d> TriangulateLFrame(const std::vector<Camera>& cameras,
                                        const std::vector<bool>& placed,
                                        const std::vector<CameraCentroids>& lframe,
                                        const std::vector<ReflectionMask>& masks,
                                        const LFrameOptions& options,
                                        std::vector<std::vector<SteadyBlob>>* steady) {
  CheckArgument(cameras.size() == lframe.size() && cameras.size() == masks.size() &&
                    cameras.size() == placed.size(),
                "RigFromWorldByLFrame: one take, mask and flag per camera");
  std::vector<std::vector<Ray>> rays(cameras.size());
  steady->assign(cameras.size(), {});
  for (size_t c = 0; c < cameras.size(); ++c) {
    if (!placed[c]) continue;
    const Rigid3d rig_from_cam = cameras[c].cam_from_world.Inverse();
    (*steady)[c] = SteadyBlobs(lframe[c], masks[c], options);
    for (const SteadyBlob& blob : (*steady)[c]) {
      const Eigen::Vector2d n = cameras[c].UndistortToNormalized(blob.Mean());
      rays[c].push_back(
          {rig_from_cam.translation,
           (rig_from_cam.rotation * Eigen::Vector3d(n.x(), n.y(), 1.0)).normalized()});
    }
  }
  int num_placed = 0;
  for (bool p : placed) num_placed += p ? 1 : 0;
  const int min_cameras = std::min(options.min_cameras, std::max(2, num_placed));
  std::vector<Marker3d> points;
  for (Marker3d& m : TriangulateSteadyBlobs(rays, options))
    if (static_cast<int>(m.cameras.size()) >= min_cameras) points.push_back(std::move(m));
  return points;
}

// The one assignment of the layout to `points`; throws InputError naming `file` when there is
// none or more than one.
std::pair<double, std::vector<int>> UniqueMatch(const std::vector<Eigen::Vector3d>& layout,
                                                const std::vector<Marker3d>& points,
                                                const std::string& file,
                                                const LFrameOptions& options, bool fit_scale) {
  const auto matches = MatchingAssignments(layout, points, options.max_distance_error_m, fit_scale);
  CheckInput(!matches.empty(), file, "",
             "L-frame not found: no " + std::to_string(layout.size()) + " of the " +
                 std::to_string(points.size()) +
                 " markers triangulated from the L-frame take match the distances of [lframe] "
                 "markers_m within " +
                 std::to_string(options.max_distance_error_m * 1000.0) + " mm");
  CheckInput(matches.size() == 1, file, "",
             "the L-frame is ambiguous: " + std::to_string(matches.size()) +
                 " assignments of the triangulated markers match the distances of [lframe] "
                 "markers_m (a symmetric layout, or stray markers near the frame)");
  return matches.front();
}

// The match's figures and the steady blobs behind it (one per camera and layout marker).
void Summarise(const std::vector<Eigen::Vector3d>& layout, const std::vector<Marker3d>& points,
               const std::vector<std::vector<SteadyBlob>>& steady,
               const std::pair<double, std::vector<int>>& match, const Rigid3d& rig_from_world,
               LFrameSummary* summary) {
  *summary = LFrameSummary();
  summary->num_points = static_cast<int>(points.size());
  summary->max_distance_error_m = match.first;
  double sum2 = 0.0;
  for (size_t i = 0; i < layout.size(); ++i) {
    const Marker3d& marker = points[match.second[i]];
    summary->cameras_per_marker.push_back(static_cast<int>(marker.cameras.size()));
    sum2 += (rig_from_world * layout[i] - marker.point).squaredNorm();
    std::vector<bool> seen(steady.size(), false);
    for (size_t r = 0; r < marker.cameras.size(); ++r) {
      const int c = marker.cameras[r];
      if (seen[c]) continue;  // two blobs of one camera: the first
      seen[c] = true;
      const SteadyBlob& blob = steady[c][marker.blobs[r]];
      summary->sightings.push_back({c, static_cast<int>(i), blob.Mean(), blob.frames});
    }
  }
  summary->rms_fit_m = std::sqrt(sum2 / layout.size());
}

}  // namespace

std::string LFrameOptions::Check() const {
  if (!(min_share > 0.0 && min_share <= 1.0)) return "LFrameOptions: min_share must be in (0, 1]";
  if (min_cameras < 2) return "LFrameOptions: min_cameras must be at least 2";
  if (!(cluster_px > 0.0 && max_ray_distance_m > 0.0 && merge_m > 0.0 &&
        max_distance_error_m > 0.0 && nominal_camera_distance_m > 0.0))
    return "LFrameOptions: distances must be positive";
  return "";
}

Rigid3d RigFromWorldByLFrame(const std::vector<Camera>& cameras, const std::vector<bool>& placed,
                             const std::vector<CameraCentroids>& lframe,
                             const std::vector<ReflectionMask>& masks,
                             const std::vector<Eigen::Vector3d>& layout, const std::string& file,
                             const LFrameOptions& options, LFrameSummary* summary) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  std::vector<std::vector<SteadyBlob>> steady;
  const std::vector<Marker3d> points =
      TriangulateLFrame(cameras, placed, lframe, masks, options, &steady);
  const auto match = UniqueMatch(layout, points, file, options, false);
  std::vector<Eigen::Vector3d> observed;
  for (int p : match.second) observed.push_back(points[p].point);
  const std::optional<Rigid3d> rig_from_world = FitRigid(layout, observed);
  CheckInput(rig_from_world.has_value(), file, "",
             "the L-frame's markers are collinear: its frame is undetermined");
  if (summary) Summarise(layout, points, steady, match, *rig_from_world, summary);
  return *rig_from_world;
}

double LFrameScale(const std::vector<Camera>& cameras, const std::vector<bool>& placed,
                   const std::vector<CameraCentroids>& lframe,
                   const std::vector<ReflectionMask>& masks,
                   const std::vector<Eigen::Vector3d>& layout, const std::string& file,
                   const LFrameOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  int count = 0;
  for (size_t c = 0; c < cameras.size(); ++c)
    if (placed[c]) centroid += cameras[c].CenterInWorld(), ++count;
  CheckArgument(count >= 2, "LFrameScale: at least two placed cameras");
  centroid /= count;
  double spread = 0.0;
  for (size_t c = 0; c < cameras.size(); ++c)
    if (placed[c]) spread += (cameras[c].CenterInWorld() - centroid).norm() / count;
  CheckArgument(spread > 0.0, "LFrameScale: the cameras share one centre");
  // The triangulation's thresholds are metres: scale the rig roughly first.
  const double rough = options.nominal_camera_distance_m / spread;
  std::vector<Camera> scaled = cameras;
  for (Camera& camera : scaled) camera.cam_from_world.translation *= rough;
  std::vector<std::vector<SteadyBlob>> steady;
  const std::vector<Marker3d> points =
      TriangulateLFrame(scaled, placed, lframe, masks, options, &steady);
  const auto match = UniqueMatch(layout, points, file, options, true);
  return rough * ScaleOf(layout, points, match.second, true);
}

}  // namespace hamilton
