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

}  // namespace hamilton
