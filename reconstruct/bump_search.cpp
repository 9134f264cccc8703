#include "reconstruct/bump_search.h"

#include <cmath>
#include <map>
#include <utility>

#include <Eigen/Geometry>

#include "reconstruct/leave_one_out.h"

namespace hamilton {

int MatchPairs(const Camera& camera, const std::vector<SearchFrame>& frames, double radius_px,
               double ambiguity_ratio, std::vector<Eigen::Vector3d>* points,
               std::vector<Eigen::Vector2d>* pixels) {
  points->clear();
  pixels->clear();
  for (const SearchFrame& frame : frames)
    for (const Eigen::Vector3d& point : frame.points) {
      const std::optional<Eigen::Vector2d> projected = camera.Project(point);
      if (!projected) continue;
      const int k = UnambiguousNearest(*frame.centroids, *projected, radius_px, ambiguity_ratio);
      if (k < 0) continue;
      points->push_back(point);
      pixels->push_back((*frame.centroids)[k].pixel);
    }
  return static_cast<int>(points->size());
}

std::string WideSearchOptions::Check() const {
  if (!(max_shift_px > 0.0 && bin_px > 0.0 && bin_px < max_shift_px))
    return "wide_search: need 0 < bin_px < max_shift_px";
  if (!(min_peak_share > 0.0 && min_peak_share <= 1.0))
    return "wide_search.min_peak_share must be in (0, 1]";
  if (!(first_radius_px > 0.0 && second_radius_px > 0.0 && ambiguity_ratio >= 1.0))
    return "wide_search: radii must be positive, ambiguity_ratio at least 1";
  return "";
}

std::optional<Eigen::Vector2d> DominantImageShift(const Camera& camera,
                                                  const std::vector<SearchFrame>& frames,
                                                  const WideSearchOptions& options) {
  std::map<std::pair<int, int>, int> votes;
  std::vector<Eigen::Vector2d> displacements;
  int projections = 0;
  for (const SearchFrame& frame : frames)
    for (const Eigen::Vector3d& point : frame.points) {
      const std::optional<Eigen::Vector2d> projected = camera.Project(point);
      if (!projected) continue;
      ++projections;
      for (const Centroid& centroid : *frame.centroids) {
        const Eigen::Vector2d d = centroid.pixel - *projected;
        if (d.norm() > options.max_shift_px) continue;
        displacements.push_back(d);
        ++votes[{static_cast<int>(std::floor(d.x() / options.bin_px)),
                 static_cast<int>(std::floor(d.y() / options.bin_px))}];
      }
    }
  // The cell whose 3 x 3 block holds the most votes.
  int best = 0;
  std::pair<int, int> peak;
  for (const auto& [cell, count] : votes) {
    int block = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const auto it = votes.find({cell.first + dx, cell.second + dy});
        if (it != votes.end()) block += it->second;
      }
    if (block > best) best = block, peak = cell;
  }
  if (projections == 0 || best < options.min_peak_share * projections) return std::nullopt;
  const Eigen::Vector2d centre((peak.first + 0.5) * options.bin_px,
                               (peak.second + 0.5) * options.bin_px);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (const Eigen::Vector2d& d : displacements)
    if ((d - centre).norm() <= 1.5 * options.bin_px) sum += d, ++count;
  return count > 0 ? Eigen::Vector2d(sum / count) : centre;
}

Rigid3d TurnByImageShift(const Camera& camera, const Eigen::Vector2d& shift_px) {
  // The ray that the principal point's image moves to, in the camera's frame before the turn.
  const Eigen::Vector3d to(shift_px.x() / camera.fx(), shift_px.y() / camera.fy(), 1.0);
  const Eigen::Quaterniond turn =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), to.normalized());
  // A point on the axis before the turn lands on `to` after it: x_cam' = turn * x_cam.
  const Eigen::Vector3d center = camera.CenterInWorld();
  Rigid3d pose;
  pose.rotation = (turn * camera.cam_from_world.rotation).normalized();
  pose.translation = -(pose.rotation * center);
  return pose;
}

Rigid3d WideSearchResection(const Camera& camera, const std::vector<SearchFrame>& frames,
                            const WideSearchOptions& options, const ResectionOptions& resection,
                            WideSearchSummary* summary) {
  WideSearchSummary local;
  WideSearchSummary& s = summary ? *summary : local;
  s = WideSearchSummary();
  for (const SearchFrame& frame : frames) s.centroids += static_cast<int>(frame.centroids->size());
  const std::optional<Eigen::Vector2d> shift = DominantImageShift(camera, frames, options);
  if (!shift) return camera.cam_from_world;
  s.shift_px = *shift;
  Camera moved = camera;
  moved.cam_from_world = TurnByImageShift(camera, *shift);
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  for (const double radius : {options.first_radius_px, options.second_radius_px}) {
    MatchPairs(moved, frames, radius, options.ambiguity_ratio, &points, &pixels);
    moved.cam_from_world = ResectCamera(moved, points, pixels, resection, &s.resection);
    if (!s.resection.solved) return camera.cam_from_world;
  }
  s.matched = MatchPairs(moved, frames, options.second_radius_px, options.ambiguity_ratio, &points,
                         &pixels);
  s.found = true;
  return moved.cam_from_world;
}

}  // namespace hamilton
