#include "reconstruct/undistort.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace hamilton {

ViewCentroids UndistortCentroids(const Camera& camera, const std::vector<Centroid>& centroids) {
  ViewCentroids view;
  view.pixels.reserve(centroids.size());
  view.normalized.reserve(centroids.size());
  view.rays_in_world.reserve(centroids.size());
  const Eigen::Quaterniond world_from_cam = camera.cam_from_world.rotation.conjugate();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Centroid& centroid : centroids) {
    Eigen::Vector2d n = camera.UndistortToNormalized(centroid.pixel);
    // The inversion may diverge far outside the lens' valid field: check by distorting back.
    Eigen::Vector2d back;
    DistortNormalized(camera.intrinsics.data(), n.x(), n.y(), &back.x(), &back.y());
    const Eigen::Vector2d again(camera.fx() * back.x() + camera.cx(),
                                camera.fy() * back.y() + camera.cy());
    if (!n.allFinite() || !((again - centroid.pixel).norm() < 1e-3)) n.setConstant(nan);
    view.pixels.push_back(centroid.pixel);
    view.normalized.push_back(n);
    view.rays_in_world.push_back(
        (world_from_cam * Eigen::Vector3d(n.x(), n.y(), 1.0)).normalized());
  }
  return view;
}

FrameViews UndistortFrame(const Rig& rig,
                          const std::vector<const std::vector<Centroid>*>& centroids) {
  CheckArgument(centroids.size() == rig.cameras.size(),
                "UndistortFrame: one centroid list per rig camera is needed");
  FrameViews frame;
  frame.views.resize(rig.cameras.size());
  for (size_t c = 0; c < rig.cameras.size(); ++c)
    if (centroids[c]) frame.views[c] = UndistortCentroids(rig.cameras[c], *centroids[c]);
  return frame;
}

RigUndistorter::RigUndistorter(const Rig& rig, const UndistortTableOptions& options) {
  for (const Camera& camera : rig.cameras) {
    tables_.emplace_back(camera, options);
    world_from_cam_.push_back(camera.cam_from_world.RotationMatrix().transpose());
  }
}

void RigUndistorter::Undistort(const std::vector<const std::vector<Centroid>*>& centroids,
                               FrameViews* frame) const {
  CheckArgument(centroids.size() == tables_.size(),
                "RigUndistorter: one centroid list per rig camera is needed");
  frame->views.resize(tables_.size());
  for (size_t c = 0; c < tables_.size(); ++c) {
    ViewCentroids& view = frame->views[c];
    const size_t n = centroids[c] ? centroids[c]->size() : 0;
    view.pixels.resize(n);
    view.normalized.resize(n);
    view.rays_in_world.resize(n);
    if (n == 0) continue;
    const Centroid* in = centroids[c]->data();
    for (size_t k = 0; k < n; ++k) view.pixels[k] = in[k].pixel;
    tables_[c].UndistortBatch(in, static_cast<int>(n), view.normalized.data());
    // (A norm from x and y alone, which the rotation keeps, was no faster and changed the rays in
    // the last bits.)
    for (size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d& x = view.normalized[k];
      view.rays_in_world[k] =
          (world_from_cam_[c] * Eigen::Vector3d(x.x(), x.y(), 1.0)).normalized();
    }
  }
}

}  // namespace hamilton
