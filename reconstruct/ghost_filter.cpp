#include "reconstruct/ghost_filter.h"

#include <algorithm>
#include <numeric>

namespace hamilton {

std::string GhostFilterOptions::Check() const {
  if (!(explained_radius_px > 0.0)) return "ghosts.explained_radius_px must be positive";
  if (max_judged_rays < 2) return "ghosts.max_judged_rays must be at least 2";
  return "";
}

namespace {

bool Better(const FramePoint& q, const FramePoint& p) {
  if (q.num_views() != p.num_views()) return q.num_views() > p.num_views();
  return q.rms_px < p.rms_px;
}

// True when q lies within radius_px of the ray from camera `camera` through p (pixels at q's
// depth): q's image falls on p's centroid there. p lies on its rays to within its residual.
bool Explains(const Camera& camera, const Eigen::Vector3d& center, const FramePoint& q,
              const FramePoint& p, double radius_px) {
  const Eigen::Vector3d ray = (p.position - center).normalized();
  const Eigen::Vector3d to_q = q.position - center;
  const double depth = to_q.dot(ray);
  if (!(depth > 0.0)) return false;
  const double off_ray_m = (to_q - depth * ray).norm();
  return off_ray_m * camera.fx() / depth <= radius_px;
}

// The ghosts of `points` dropped, the camera centres given.
int DropGhosts(const Rig& rig, const std::vector<Eigen::Vector3d>& centers,
               const GhostFilterOptions& options, std::vector<FramePoint>* points) {
  if (!options.enabled || points->size() < 2) return 0;
  std::vector<int> order(points->size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return Better((*points)[a], (*points)[b]); });
  std::vector<char> dropped(points->size(), 0);
  std::vector<int> kept;  // indices of kept points, best first
  for (int i : order) {
    const FramePoint& p = (*points)[i];
    if (p.num_views() <= options.max_judged_rays) {
      int unexplained = 0;
      for (const auto& [camera, centroid] : p.views) {
        const bool explained = std::any_of(kept.begin(), kept.end(), [&](int k) {
          return Better((*points)[k], p) && Explains(rig.cameras[camera], centers[camera],
                                                     (*points)[k], p, options.explained_radius_px);
        });
        if (!explained) ++unexplained;
      }
      if (unexplained < 2) {
        dropped[i] = 1;
        continue;
      }
    }
    kept.push_back(i);
  }
  // The kept points moved forward in place, in their order.
  size_t out = 0;
  for (size_t i = 0; i < points->size(); ++i) {
    if (dropped[i]) continue;
    if (out != i) (*points)[out] = std::move((*points)[i]);
    ++out;
  }
  const int removed = static_cast<int>(points->size() - out);
  points->resize(out);
  return removed;
}

}  // namespace

int DropGhostPoints(const Rig& rig, const GhostFilterOptions& options,
                    std::vector<FramePoint>* points) {
  std::vector<Eigen::Vector3d> centers;
  for (const Camera& camera : rig.cameras) centers.push_back(camera.CenterInWorld());
  return DropGhosts(rig, centers, options, points);
}

int DropGhostPoints(const Rig& rig, const RigGeometry& geometry, const GhostFilterOptions& options,
                    std::vector<FramePoint>* points) {
  return DropGhosts(rig, geometry.centers_in_world, options, points);
}

}  // namespace hamilton
