#pragma once
// One- and two-marker wands, as home-built stages wave them. Neither has a shape to find among
// the blobs: the wand is the frame's blobs once the static reflections are masked, when there are
// exactly as many as it has markers (frames with spurious blobs or a lost marker are dropped).
// A two-marker wand's ends look alike, so which blob is which end is decided by epipolar
// geometry: between a pair of cameras by the essential matrix of both orderings (the RANSAC keeps
// the consistent half), across the rig by the first poses (calib/wand/calibrate_wand.h). A
// one-marker wand's frames with a spurious blob come back once the cameras are calibrated: the
// blob at the projection of the point the other cameras place (ReidentifyPoints).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/wand/wand_bundle_adjustment.h"
#include "calib/wand/wand_identification.h"
#include "calib/wand/wand_initial_poses.h"
#include "core/camera.h"
#include "core/centroids.h"
#include "core/reflection_mask.h"

namespace hamilton {

// The wand of `num_markers` (1 or 2) markers in `blobs` (reflections masked): the blobs when there
// are exactly that many (two: at least options.min_length_px apart), in the order given, else
// nullopt. Throws std::invalid_argument for another num_markers.
std::optional<std::vector<Eigen::Vector2d>> IdentifyShortWand(
    const std::vector<Centroid>& blobs, int num_markers, const WandIdentificationOptions& options);

// Whether camera b's two ends must be swapped to match camera a's (end i of a is end i of b):
// the ordering whose epipolar distances under `E` (pixels, summed over both ends and both images)
// are smaller, when they are smaller by at least `margin_px`; nullopt when the two orderings are
// not that distinct (the wand along an epipolar line).
std::optional<bool> EndsSwapped(const Camera& a, const Camera& b, const Eigen::Matrix3d& E,
                                const std::vector<Eigen::Vector2d>& ends_a,
                                const std::vector<Eigen::Vector2d>& ends_b, double margin_px);

// Camera b's two-marker sightings with their ends in camera a's order under `E`; frames that
// camera a did not see are kept as they are, frames whose order is undecided are dropped.
std::map<int, std::vector<Eigen::Vector2d>> OrderEndsLike(
    const Camera& a, const Camera& b, const Eigen::Matrix3d& E,
    const std::map<int, std::vector<Eigen::Vector2d>>& sightings_a,
    const std::map<int, std::vector<Eigen::Vector2d>>& sightings_b, double margin_px);

// Every camera's two-marker sightings in one order of the wand's ends, frame by frame, under the
// cameras' poses (cam_from_world): the first active camera that saw a frame gives its order, the
// others follow it (their sightings of the frame dropped when undecided).
WandSightings OrderTwoMarkerSightings(const std::vector<Camera>& cameras,
                                      const std::vector<bool>& active,
                                      const WandSightings& sightings, double margin_px);

// A one-marker wand's observations under calibrated cameras: for each point (points[i], seen in
// frame frames[i]) and each active camera, the blob of takes[c] (masks[c] applied) nearest to its
// projection, when it lies within radius_px and no other blob within twice that (a spurious blob
// far from the marker no longer costs the frame); points that only one camera then sees are left
// out. Observations carry the point's index as wand.
std::vector<WandObservation> ReidentifyPoints(const std::vector<Camera>& cameras,
                                              const std::vector<bool>& active,
                                              const std::vector<const CameraCentroids*>& takes,
                                              const std::vector<ReflectionMask>& masks,
                                              const std::vector<WandPose>& points,
                                              const std::vector<int>& frames, double radius_px);

}  // namespace hamilton
