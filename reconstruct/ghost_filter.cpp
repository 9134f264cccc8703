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

}  // namespace

int DropGhostPoints(const Rig& rig, const GhostFilterOptions& options,
                    std::vector<FramePoint>* points) {
  if (!options.enabled || points->size() < 2) return 0;
  std::vector<int> order(points->size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return Better((*points)[a], (*points)[b]); });
  std::vector<Eigen::Vector3d> centers;
  for (const Camera& camera : rig.cameras) centers.push_back(camera.CenterInWorld());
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
  int removed = 0;
  std::vector<FramePoint> out;
  for (size_t i = 0; i < points->size(); ++i) {
    if (dropped[i]) {
      ++removed;
    } else {
      out.push_back(std::move((*points)[i]));
    }
  }
  *points = std::move(out);
  return removed;
}

}  // namespace hamilton
