#pragma once
// Static reflections of one camera: a bright spot that stays at the same pixel in most frames of a
// take (a shiny fixture, another camera's strobe) is not a marker. The blobs of the take are binned
// in a grid; a 3 x 3 block of cells that holds a blob in at least min_share of the frames is a
// reflection, masked at its mean position.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "core/centroids.h"

namespace hamilton {

struct ReflectionMaskOptions {
  double cell_px = 4.0;         // grid cell side, pixels
  double min_share = 0.3;       // of the take's frames
  double mask_radius_px = 4.0;  // blobs closer than this to a reflection are masked
  std::string Check() const;    // empty when valid
};

struct ReflectionMask {
  std::vector<Eigen::Vector2d> centers;  // pixels
  double radius_px = 0.0;
  bool Masks(const Eigen::Vector2d& pixel) const;
  // The centroids of `frame` that the mask leaves.
  std::vector<Centroid> Apply(const std::vector<Centroid>& frame) const;
};

// Throws std::invalid_argument on invalid options.
ReflectionMask FindStaticReflections(const CameraCentroids& take,
                                     const ReflectionMaskOptions& options);

// The same a piece of the take at a time, for takes too long to hold (docs/streaming.md): the grid
// is bounded by the image, not by the take. Adding every frame in order and calling Mask() gives
// FindStaticReflections' mask exactly.
class StaticSpotGrid {
 public:
  explicit StaticSpotGrid(const ReflectionMaskOptions& options);
  // Adds frames first_frame, first_frame + 1, ... (frames must come in increasing order).
  void Add(int first_frame, const CameraCentroids& frames);
  // The mask of the frames added, for a take of num_frames frames.
  ReflectionMask Mask(int num_frames) const;

 private:
  struct Cell {
    int frames = 0;  // frames with a blob in the cell
    int last_frame = -1;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int blobs = 0;
  };
  ReflectionMaskOptions options_;
  std::unordered_map<int64_t, Cell> cells_;
};

}  // namespace hamilton
