#include "calib/wand/short_wand.h"

#include <cmath>

#include "core/error.h"

namespace hamilton {

namespace {

Eigen::Vector3d Homogeneous(const Camera& camera, const Eigen::Vector2d& pixel) {
  return camera.UndistortToNormalized(pixel).homogeneous();
}

// The symmetric epipolar distance of one correspondence, pixels (normalised distances times each
// camera's mean focal length).
double EpipolarPx(const Camera& a, const Camera& b, const Eigen::Matrix3d& E,
                  const Eigen::Vector2d& pixel_a, const Eigen::Vector2d& pixel_b) {
  const Eigen::Vector3d xa = Homogeneous(a, pixel_a), xb = Homogeneous(b, pixel_b);
  const double r = std::abs(xb.dot(E * xa));
  const Eigen::Vector3d line_b = E * xa, line_a = E.transpose() * xb;
  const double fa = 0.5 * (a.fx() + a.fy()), fb = 0.5 * (b.fx() + b.fy());
  return fb * r / line_b.head<2>().norm() + fa * r / line_a.head<2>().norm();
}

}  // namespace

std::optional<std::vector<Eigen::Vector2d>> IdentifyShortWand(
    const std::vector<Centroid>& blobs, int num_markers, const WandIdentificationOptions& options) {
  CheckArgument(num_markers == 1 || num_markers == 2,
                "IdentifyShortWand: a short wand has one or two markers");
  if (static_cast<int>(blobs.size()) != num_markers) return std::nullopt;
  std::vector<Eigen::Vector2d> markers;
  for (const Centroid& blob : blobs) markers.push_back(blob.pixel);
  if (num_markers == 2 && (markers[1] - markers[0]).norm() < options.min_length_px)
    return std::nullopt;
  return markers;
}

std::optional<bool> EndsSwapped(const Camera& a, const Camera& b, const Eigen::Matrix3d& E,
                                const std::vector<Eigen::Vector2d>& ends_a,
                                const std::vector<Eigen::Vector2d>& ends_b, double margin_px) {
  CheckArgument(ends_a.size() == 2 && ends_b.size() == 2, "EndsSwapped: two ends per camera");
  const double same =
      EpipolarPx(a, b, E, ends_a[0], ends_b[0]) + EpipolarPx(a, b, E, ends_a[1], ends_b[1]);
  const double swapped =
      EpipolarPx(a, b, E, ends_a[0], ends_b[1]) + EpipolarPx(a, b, E, ends_a[1], ends_b[0]);
  if (!(std::abs(same - swapped) >= margin_px)) return std::nullopt;
  return swapped < same;
}

std::map<int, std::vector<Eigen::Vector2d>> OrderEndsLike(
    const Camera& a, const Camera& b, const Eigen::Matrix3d& E,
    const std::map<int, std::vector<Eigen::Vector2d>>& sightings_a,
    const std::map<int, std::vector<Eigen::Vector2d>>& sightings_b, double margin_px) {
  std::map<int, std::vector<Eigen::Vector2d>> ordered;
  for (const auto& [frame, ends_b] : sightings_b) {
    const auto it = sightings_a.find(frame);
    if (it == sightings_a.end()) {
      ordered.emplace(frame, ends_b);
      continue;
    }
    const std::optional<bool> swap = EndsSwapped(a, b, E, it->second, ends_b, margin_px);
    if (!swap) continue;
    ordered.emplace(frame, *swap ? std::vector<Eigen::Vector2d>{ends_b[1], ends_b[0]} : ends_b);
  }
  return ordered;
}

WandSightings OrderTwoMarkerSightings(const std::vector<Camera>& cameras,
                                      const std::vector<bool>& active,
                                      const WandSightings& sightings, double margin_px) {
  CheckArgument(cameras.size() == sightings.size() && cameras.size() == active.size(),
                "OrderTwoMarkerSightings: one sighting list and flag per camera");
  const size_t n = cameras.size();
  WandSightings ordered(n);
  std::map<int, int> reference;  // frame -> the first active camera that saw it
  for (size_t c = 0; c < n; ++c) {
    if (!active[c]) continue;
    for (const auto& [frame, ends] : sightings[c]) {
      if (reference.emplace(frame, static_cast<int>(c)).second) ordered[c].emplace(frame, ends);
    }
  }
  for (size_t c = 0; c < n; ++c) {
    if (!active[c]) continue;
    for (const auto& [frame, ends] : sightings[c]) {
      const int r = reference.at(frame);
      if (r == static_cast<int>(c)) continue;
      const Rigid3d c_from_r = cameras[c].cam_from_world * cameras[r].cam_from_world.Inverse();
      const std::optional<bool> swap =
          EndsSwapped(cameras[r], cameras[c], EssentialMatrix(c_from_r), sightings[r].at(frame),
                      ends, margin_px);
      if (swap)
        ordered[c].emplace(frame, *swap ? std::vector<Eigen::Vector2d>{ends[1], ends[0]} : ends);
    }
  }
  return ordered;
}

namespace {

// The index of the blob of `blobs` nearest to `pixel` within radius_px with no other within twice
// that, or -1.
int LoneBlobNear(const std::vector<Centroid>& blobs, const Eigen::Vector2d& pixel,
                 double radius_px) {
  int found = -1;
  for (size_t i = 0; i < blobs.size(); ++i) {
    const double d = (blobs[i].pixel - pixel).norm();
    if (d >= 2.0 * radius_px) continue;
    if (found >= 0) return -1;  // a second blob close by: ambiguous
    found = static_cast<int>(i);
  }
  if (found >= 0 && (blobs[found].pixel - pixel).norm() > radius_px) return -1;
  return found;
}

}  // namespace

std::vector<WandObservation> ReidentifyPoints(const std::vector<Camera>& cameras,
                                              const std::vector<bool>& active,
                                              const std::vector<const CameraCentroids*>& takes,
                                              const std::vector<ReflectionMask>& masks,
                                              const std::vector<WandPose>& points,
                                              const std::vector<int>& frames, double radius_px) {
  CheckArgument(active.size() == cameras.size() && takes.size() == cameras.size() &&
                    masks.size() == cameras.size() && frames.size() == points.size(),
                "ReidentifyPoints: one take, mask and flag per camera, one frame per point");
  std::vector<WandObservation> observations;
  for (size_t c = 0; c < cameras.size(); ++c) {
    if (!active[c]) continue;
    for (size_t i = 0; i < points.size(); ++i) {
      if (frames[i] < 0 || frames[i] >= static_cast<int>(takes[c]->frames.size())) continue;
      const std::optional<Eigen::Vector2d> pixel = cameras[c].Project(points[i].origin);
      if (!pixel) continue;
      const std::vector<Centroid> blobs = masks[c].Apply(takes[c]->frames[frames[i]]);
      const int k = LoneBlobNear(blobs, *pixel, radius_px);
      if (k >= 0)
        observations.push_back({static_cast<int>(c), static_cast<int>(i), 0, blobs[k].pixel});
    }
  }
  // A point seen by one camera alone has no depth: left out.
  std::vector<int> views(points.size(), 0);
  for (const WandObservation& o : observations) ++views[o.wand];
  std::vector<WandObservation> kept;
  for (const WandObservation& o : observations)
    if (views[o.wand] >= 2) kept.push_back(o);
  return kept;
}

}  // namespace hamilton
