#include "reconstruct/ghost_filter.h"

#include <algorithm>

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

// Fewer than two of p's rays left unexplained by the kept points better than p. Every point better
// than p has been judged before it (its judged points sorted, best first; a point of more rays
// than judged is never dropped), so *dropped already holds their verdicts.
bool AllButOneRayExplained(const Rig& rig, const std::vector<Eigen::Vector3d>& centers,
                           const GhostFilterOptions& options, const std::vector<FramePoint>& points,
                           const std::vector<char>& dropped, const FramePoint& p) {
  int unexplained = 0;
  for (const auto& [camera, centroid] : p.views) {
    bool explained = false;
    for (size_t k = 0; k < points.size() && !explained; ++k)
      explained =
          !dropped[k] && Better(points[k], p) &&
          Explains(rig.cameras[camera], centers[camera], points[k], p, options.explained_radius_px);
    if (!explained && ++unexplained >= 2) return false;
  }
  return true;
}

// The ghosts of `points` dropped, the camera centres given. Only the points of few rays are
// judged; a frame without one (most frames: every marker seen by many cameras) costs a scan.
int DropGhosts(const Rig& rig, const std::vector<Eigen::Vector3d>& centers,
               const GhostFilterOptions& options, std::vector<FramePoint>* points) {
  if (!options.enabled || points->size() < 2) return 0;
  std::vector<int> judged;
  for (size_t i = 0; i < points->size(); ++i)
    if ((*points)[i].num_views() <= options.max_judged_rays) judged.push_back(static_cast<int>(i));
  if (judged.empty()) return 0;
  std::sort(judged.begin(), judged.end(),
            [&](int a, int b) { return Better((*points)[a], (*points)[b]); });
  std::vector<char> dropped(points->size(), 0);
  for (int i : judged)
    dropped[i] = AllButOneRayExplained(rig, centers, options, *points, dropped, (*points)[i]);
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
