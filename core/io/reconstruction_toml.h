#pragma once
// results/reconstruction.toml: what the last `hamilton reconstruct` found in the capture, the
// figures its summary prints (points, reprojection error, reflections masked, ghosts dropped,
// tracks, labels, swaps, coverage, fills, cameras that moved), per camera (centroids read,
// reflection spots masked, centroids masked) and the ghost points dropped in each second of the
// take, so that the report and scripts read them instead of parsing the terminal. Format:
// docs/formats.md.

#include <filesystem>
#include <string>
#include <vector>

namespace hamilton {

struct CameraReconstructionFigures {
  std::string name;
  long centroids = 0;         // centroids read from the capture
  int reflections = 0;        // static reflection spots masked
  long masked_centroids = 0;  // centroids removed by the masks
};

struct ReconstructionFigures {
  int frames = 0;
  double rate_hz = 0.0;
  long centroids = 0;
  double points_per_frame = 0.0;
  double mean_views_per_point = 0.0;
  double mean_residual_px = 0.0;
  int reflections = 0;           // spots masked over all cameras
  int still_markers = 0;         // static spots kept as a marker standing still
  long masked_centroids = 0;     // centroids removed by the reflection masks
  long ghost_points = 0;         // points dropped as ghosts
  long points_before_start = 0;  // points dropped before a track met the rays-to-start rule
  int tracks = 0;
  bool labelled = false;  // a marker set labelled the output
  int labelled_tracks = 0;
  double labelled_share = 0.0;  // share of the triangulated points in an output marker
  int labelled_stretches = 0;   // rows of labels.csv
  int swaps_repaired = 0;
  int markers = 0;        // output trajectories
  double coverage = 0.0;  // share of output samples holding a position
  int gaps_filled = 0;
  long samples_filled = 0;
  int cameras_moved = 0;  // [[change]] tables of rig_changes.toml
  double seconds = 0.0;   // wall time of the reconstruction
  std::vector<CameraReconstructionFigures> cameras;
  std::vector<long> ghosts_per_second;  // ghost points dropped in second 0, 1, ... of the take
};

// Written atomically (core/io/atomic_file.h). Throws std::invalid_argument for negative counts,
// a share outside [0, 1] or a non-positive rate.
void WriteReconstructionToml(const std::filesystem::path& path,
                             const ReconstructionFigures& figures);

// Throws InputError naming the file and key for a malformed file.
ReconstructionFigures ReadReconstructionToml(const std::filesystem::path& path);

}  // namespace hamilton
