#pragma once
// The cameras' first extrinsics from a wand take: for every pair of cameras, the essential matrix
// of their wand points (OpenCV's five-point RANSAC on undistorted normalised points) and the
// relative pose it holds, scaled so that the triangulated wand has its known length; then the
// maximum spanning tree of the camera graph (calib/camera_graph.h, edges weighted by RANSAC
// inliers) chains the pair poses from a root camera. Two-marker wands (ends not told apart) and
// one-marker wands (no length: the scale of the first pair is the unit, later pairs follow the
// cameras placed before them) as calib/wand/short_wand.h says.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/camera.h"
#include "core/rigid3.h"

namespace hamilton {

// sightings[camera][frame]: the wand's marker pixels in that frame (distorted, in the order of
// [wand] markers_m), for the frames where the camera identified the wand.
using WandSightings = std::vector<std::map<int, std::vector<Eigen::Vector2d>>>;

struct WandPairOptions {
  int min_shared_frames = 20;        // pairs sharing fewer frames are not used
  double ransac_threshold_px = 4.0;  // epipolar distance, pixels (first intrinsics: generous)
  double ransac_confidence = 0.999;
  // Two-marker wands: an ordering of the ends is taken when its epipolar distances (summed over
  // both ends and images) beat the other ordering's by this much, pixels.
  double end_margin_px = 4.0;
  int max_points = 3000;      // evenly thinned beyond this (RANSAC cost)
  std::string Check() const;  // empty when valid
};

struct WandPairPose {
  Rigid3d b_from_a;                   // metres
  int inliers = 0;                    // RANSAC inlier points (0: the pair gives no pose)
  double wand_length_sd_ratio = 0.0;  // sd of the triangulated wand length over its mean
};

// The pose of camera b relative to camera a from the frames both identified. inliers = 0 when they
// share too few frames or the estimate fails. `markers_m` gives the wand's length (last - first);
// a one-marker wand gives a unit baseline. Two-marker sightings need not agree on the ends' order.
WandPairPose EstimateWandPairPose(const Camera& a, const Camera& b,
                                  const std::map<int, std::vector<Eigen::Vector2d>>& sightings_a,
                                  const std::map<int, std::vector<Eigen::Vector2d>>& sightings_b,
                                  const std::vector<double>& markers_m,
                                  const WandPairOptions& options);

struct WandInitialPoses {
  std::vector<Rigid3d> cam_from_root;  // identity for cameras not placed
  std::vector<bool> placed;
  int root = 0;
  std::vector<std::vector<int>> pair_inliers;  // [a][b], symmetric
};

// Pair poses for every pair, then the spanning tree from the best-connected camera. `cameras`
// hold the first intrinsics (their poses are ignored). Throws std::invalid_argument on bad options
// or sizes.
WandInitialPoses EstimateWandInitialPoses(const std::vector<Camera>& cameras,
                                          const WandSightings& sightings,
                                          const std::vector<double>& markers_m,
                                          const WandPairOptions& options);

}  // namespace hamilton
