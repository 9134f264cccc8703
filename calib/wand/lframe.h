#pragma once
// The world frame from an L-frame lying on the floor: each camera's steady blobs (present in most
// frames of the L-frame take, static reflections masked), triangulated across the calibrated
// cameras, matched to the layout of [lframe] markers_m by their distances, and the rigid fit of the
// layout onto them; for a rig of unknown scale, the scale from the ratios of those distances.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/camera.h"
#include "core/centroids.h"
#include "core/reflection_mask.h"
#include "core/rigid3.h"

namespace hamilton {

struct LFrameOptions {
  double min_share = 0.5;               // a steady blob shows in at least this share of frames
  double cluster_px = 2.0;              // blobs of one camera this close over frames are one blob
  double max_ray_distance_m = 0.01;     // two cameras' rays through one marker pass this close
  double merge_m = 0.01;                // triangulations this close are one marker
  double max_distance_error_m = 0.006;  // layout distances must match within this
  // Markers seen by fewer cameras are not matched (two rays of different markers may pass close
  // by chance; a third camera rarely agrees), unless fewer cameras are calibrated.
  int min_cameras = 3;
  // LFrameScale: a rig of unknown scale is first scaled so that its cameras' mean distance from
  // their centroid is this (metres), for the thresholds above only; a factor of 3 off is harmless.
  double nominal_camera_distance_m = 4.0;
  std::string Check() const;  // empty when valid
};

// One camera's view of one L-frame marker: the mean of its steady centroids over the take.
struct LFrameSighting {
  int camera = 0;                                   // index into the cameras
  int marker = 0;                                   // index into the layout ([lframe] markers_m)
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // distorted, pixel-centre convention
  int frames = 0;                                   // centroids averaged
};

struct LFrameSummary {
  int num_points = 0;                   // markers triangulated (before matching)
  std::vector<int> cameras_per_marker;  // how many cameras saw each layout marker
  double max_distance_error_m = 0.0;    // of the matched layout
  double rms_fit_m = 0.0;               // of the rigid fit
  // The steady blobs behind the match, every camera's view of every layout marker it saw (the
  // control points of a one-marker wand's adjustment, calib/wand/wand_bundle_adjustment.h).
  std::vector<LFrameSighting> sightings;
};

// rig_from_world: the L-frame's frame (the world) in the frame the `cameras` are given in
// (cam_from_rig). lframe[c] is camera c's take, masks[c] its reflections; `placed[c]` whether
// camera c is calibrated. Throws InputError naming `file` when the L-frame is not found or its
// layout is ambiguous among the triangulated markers.
Rigid3d RigFromWorldByLFrame(const std::vector<Camera>& cameras, const std::vector<bool>& placed,
                             const std::vector<CameraCentroids>& lframe,
                             const std::vector<ReflectionMask>& masks,
                             const std::vector<Eigen::Vector3d>& layout, const std::string& file,
                             const LFrameOptions& options, LFrameSummary* summary = nullptr);

// The scale of a rig calibrated without a length (a one-marker wand): metres per unit of the
// `cameras`' frame, from the L-frame's markers triangulated and matched to the layout by the
// ratios of their distances (the least-squares scale of the one assignment within
// options.max_distance_error_m). Throws InputError naming `file` as RigFromWorldByLFrame does.
double LFrameScale(const std::vector<Camera>& cameras, const std::vector<bool>& placed,
                   const std::vector<CameraCentroids>& lframe,
                   const std::vector<ReflectionMask>& masks,
                   const std::vector<Eigen::Vector3d>& layout, const std::string& file,
                   const LFrameOptions& options);

}  // namespace hamilton
