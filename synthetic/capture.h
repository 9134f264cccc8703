#pragma once
// The synthetic capture take: the humanoid's markers projected through the true rig into 2D
// centroids per camera and frame, as a mocap camera would send them: markers behind a camera or
// outside its image dropped, markers hidden by the body (capsules) or by random occluders (runs of
// frames per marker and camera), blobs that nearly coincide merged into one, Gaussian centroid
// noise, optional ghosts, rows shuffled within a frame.

#include <cstdint>
#include <string>
#include <vector>

#include "core/centroids.h"
#include "core/rig.h"
#include "core/skeleton.h"
#include "synthetic/camera_bumps.h"
#include "synthetic/capture_artifacts.h"
#include "synthetic/humanoid.h"

namespace hamilton {

struct CaptureOptions {
  double noise_px = 0.2;           // standard deviation of the centroid noise per axis, pixels
  double marker_radius_m = 0.007;  // blob radius in pixels = fx * marker_radius_m / depth
  double margin_px = 1.0;          // centroids closer than this to the image border are dropped
  bool self_occlusion = true;      // the body's capsules hide markers behind them
  // Random occlusion by things the capsules do not model (other limbs, props): a two-state Markov
  // chain per marker and camera, hidden for this share of frames on average, in runs of
  // dropout_mean_run_frames frames on average.
  double dropout_share = 0.05;
  double dropout_mean_run_frames = 20.0;
  // Blobs of one camera closer than this (pixels) merge into one centroid at their mean: both
  // markers count as unseen by that camera.
  double merge_distance_px = 2.0;
  double ghosts_per_frame =
      0.0;  // mean number of spurious centroids per camera and frame (Poisson)
  // Merging as a detector sees it: blobs closer than the sum of their radii become one centroid at
  // their blob-area-weighted centre (synthetic/marker_blobs.h), instead of merge_distance_px.
  bool merge_overlapping = false;
  // Static reflections: fixed bright spots per camera, uniform in the image, shown in
  // reflection_presence of the frames (synthetic/capture_artifacts.h).
  int reflections_per_camera = 0;
  double reflection_presence = 0.9;
  double reflection_radius_px = 2.5;
  // Long occlusions per take: a random marker hidden from all cameras but one for
  // long_occlusion_min_frames..long_occlusion_max_frames frames, after the take's first quarter.
  int long_occlusions = 0;
  int long_occlusion_min_frames = 60;
  int long_occlusion_max_frames = 240;
  // Markers hidden from every camera over given frames (camera -1; whole-segment occlusions,
  // synthetic/segment_occlusion.h), besides the random long occlusions. None by default.
  std::vector<LongOcclusion> blackouts;
  // Cameras knocked during the take (synthetic/camera_bumps.h): their centroids from a bump's frame
  // on are projected through the bumped pose. None by default.
  std::vector<CameraBump> bumps;

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// Where a centroid came from (truth, for tests and evaluation).
constexpr int kGhostCentroid = -1;
constexpr int kMergedCentroid = -2;
constexpr int kReflectionCentroid = -3;

struct CaptureTake {
  int num_frames = 0;
  int num_markers = 0;
  std::vector<CameraCentroids> centroids;  // per camera of the rig; rows shuffled within a frame
  // source[camera][frame][row]: the marker index of that centroid, kGhostCentroid,
  // kMergedCentroid or kReflectionCentroid.
  std::vector<std::vector<std::vector<int>>> source;
  // cameras_seeing[frame * num_markers + marker]: how many cameras hold a centroid of that marker
  // alone (not merged).
  std::vector<int> cameras_seeing;

  // Share of the (frame, marker) samples seen by at least n cameras.
  double ShareSeenBy(int n) const;
  size_t NumCentroids() const;
};

// Marker positions per frame: positions[frame][marker], world, metres (MarkerPositions of each
// pose).
std::vector<std::vector<Eigen::Vector3d>> MarkerPositionsOverTake(
    const Skeleton& skeleton, const std::vector<SkeletonPose>& poses);

// Throws std::invalid_argument for invalid options or poses that do not fit the skeleton.
// Deterministic in `seed`.
CaptureTake GenerateCaptureTake(const Rig& rig, const Humanoid& humanoid,
                                const std::vector<SkeletonPose>& poses,
                                const CaptureOptions& options, uint64_t seed);

// A subject in the volume and its motion, for a take with several subjects.
struct Performer {
  const Humanoid* humanoid = nullptr;
  const std::vector<SkeletonPose>* poses = nullptr;  // one per frame, as many as every performer's
};

// The take of several subjects at once: each one's body hides markers of all (the capsules of
// every performer), blobs of different subjects merge as any blobs do. Marker index m counts the
// performers' markers one performer after the other (performer 0's first). One performer gives
// exactly the take of the overload above. Throws std::invalid_argument as it does, and for no
// performer or performers with different numbers of frames.
CaptureTake GenerateCaptureTake(const Rig& rig, const std::vector<Performer>& performers,
                                const CaptureOptions& options, uint64_t seed);

}  // namespace hamilton
