#pragma once
// The synthetic wand take: a straight wand with markers at known distances along it, waved through
// the capture volume and seen by the rig as centroids (synthetic/marker_blobs.h: noise, lost and
// merged markers, static reflections, spurious blobs), as calibration/wand/<camera>.csv holds them.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/centroids.h"
#include "core/rig.h"
#include "synthetic/marker_blobs.h"

namespace hamilton {

struct WandTakeOptions {
  // Along the wand, metres (session.toml); one marker alone, or two or more on a straight wand.
  std::vector<double> markers_m = {0.0, 0.12, 0.50};
  int num_frames = 2400;    // frames of the take
  int frames_per_key = 30;  // the wand moves smoothly between random key poses this far apart
  // Key positions of the wand's middle: uniform in a disc of this radius (metres) about the volume
  // centre's vertical axis, at heights uniform in [height_min_m, height_max_m]; key directions
  // uniform on the sphere.
  Eigen::Vector3d volume_center = Eigen::Vector3d(0.0, 0.0, 1.0);
  double volume_radius_m = 1.5;
  double height_min_m = 0.3;
  double height_max_m = 2.0;
  MarkerBlobOptions blobs;

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

struct WandTake {
  std::vector<std::vector<Eigen::Vector3d>> markers_in_world;  // [frame][marker], truth
  std::vector<std::vector<Centroid>> reflections;              // per camera, truth
  std::vector<CameraCentroids> centroids;                      // per camera, num_frames frames
  // source[camera][frame][row]: marker index of the centroid, or kReflectionBlob, ...
  std::vector<std::vector<std::vector<int>>> source;
};

// The wands `hamilton synth --wand-markers N` waves: 1 a single marker {0}, 2 a 0.5 m
// two-marker wand {0, 0.5}, 3 the default {0, 0.12, 0.50}. Throws std::invalid_argument otherwise.
std::vector<double> StandardWandMarkers(int num_markers);

// Throws std::invalid_argument for invalid options or an empty rig. Deterministic in `seed`.
WandTake GenerateWandTake(const Rig& rig, const WandTakeOptions& options, uint64_t seed);

// The L-frame lying still on the floor: `markers_in_world` (metres, the layout of
// session.toml's [lframe] markers_m, which defines the world), seen for `num_frames` frames by
// every camera with the blobs of `options` and each camera's `reflections` (those of the wand
// take: the same cameras in the same room). Deterministic in `seed`.
std::vector<CameraCentroids> GenerateLFrameTake(
    const Rig& rig, const std::vector<Eigen::Vector3d>& markers_in_world, int num_frames,
    const std::vector<std::vector<Centroid>>& reflections, const MarkerBlobOptions& options,
    uint64_t seed);

}  // namespace hamilton
