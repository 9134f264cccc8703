#pragma once
// A knock beyond the leave-one-out search radius (reconstruct/leave_one_out.h, 8 px): the
// camera's centroids no longer lie near the projections of the markers the other cameras
// triangulate, so the re-solve of the bumped-camera check (reconstruct/bump_check.h) has no pairs
// to start from. A knock turns the camera about its mount, which moves its whole image by nearly
// one 2D shift; that shift is the mode of the displacements from every projection to every
// centroid near it, over many frames (wrong pairs spread, right pairs pile up). The camera turned
// by that shift is the start from which the pairs are matched again within a few pixels and the
// pose re-solved (reconstruct/camera_resection.h), twice, the radius narrowing.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/camera.h"
#include "core/centroids.h"
#include "reconstruct/camera_resection.h"

namespace hamilton {

struct WideSearchOptions {
  bool enabled = true;
  double max_shift_px = 100.0;  // the largest image movement searched (about 5 deg at 1150 px)
  double bin_px = 2.0;          // cell of the vote over displacements, pixels
  // The peak cell (with its 8 neighbours) must hold this share of the projections voting.
  double min_peak_share = 0.2;
  // The pairs are matched within these radii of the projections through the start pose and
  // through the first re-solve.
  double first_radius_px = 6.0;
  double second_radius_px = 1.5;
  double ambiguity_ratio = 2.0;  // the runner-up centroid at least this many times farther
  std::string Check() const;     // empty when valid
};

// One frame of the stretch after a step: the markers the other cameras triangulated (world,
// metres) and the camera's centroids.
struct SearchFrame {
  std::vector<Eigen::Vector3d> points;
  const std::vector<Centroid>* centroids = nullptr;
};

// The pairs of the frames' points and the camera's centroids: each projection through `camera`
// with its nearest centroid within radius_px whose runner-up is ambiguity_ratio times farther.
// Returns how many were matched.
int MatchPairs(const Camera& camera, const std::vector<SearchFrame>& frames, double radius_px,
               double ambiguity_ratio, std::vector<Eigen::Vector3d>* points,
               std::vector<Eigen::Vector2d>* pixels);

// The mode of the displacements (centroid - projection through `camera`) within max_shift_px,
// refined to the mean of the displacements near it; nullopt when the peak holds less than
// min_peak_share of the projections.
std::optional<Eigen::Vector2d> DominantImageShift(const Camera& camera,
                                                  const std::vector<SearchFrame>& frames,
                                                  const WideSearchOptions& options);

// cam_from_world of `camera` turned about its centre so that its principal point's image moves
// by `shift_px`.
Rigid3d TurnByImageShift(const Camera& camera, const Eigen::Vector2d& shift_px);

struct WideSearchSummary {
  bool found = false;  // a shift was found and the pose re-solved
  Eigen::Vector2d shift_px = Eigen::Vector2d::Zero();
  ResectionSummary resection;
  int centroids = 0;  // the camera's centroids in the frames
  int matched = 0;    // ... matched within second_radius_px through the final pose
};

// The pose of `camera` (its cam_from_world the pose before the knock) after a knock of any size
// up to max_shift_px, or the starting pose when no shift is found.
Rigid3d WideSearchResection(const Camera& camera, const std::vector<SearchFrame>& frames,
                            const WideSearchOptions& options, const ResectionOptions& resection,
                            WideSearchSummary* summary);

}  // namespace hamilton
