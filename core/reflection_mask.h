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
    int64_t x = 0, y = 0;  // cell coordinates
    int frames = 0;        // frames with a blob in the cell
    int last_frame = -1;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int blobs = 0;
  };
  // Index into cells_ of cell (x, y), or -1 when it holds no blob.
  int Find(int64_t x, int64_t y) const;
  // The cell (x, y), made when new.
  Cell& At(int64_t x, int64_t y);
  // Widens the dense index to cover cells [x_min, x_max] x [y_min, y_max] as far as
  // kMaxDenseCells allows (cells outside it go to overflow_).
  void Cover(int64_t x_min, int64_t x_max, int64_t y_min, int64_t y_max);

  ReflectionMaskOptions options_;
  std::vector<Cell> cells_;  // in the order first seen
  // A dense index over a box of cells (the blobs' extent: the image), -1 where no cell; cells
  // outside the box (stray pixels far off the image) in the overflow map.
  int64_t x0_ = 0, y0_ = 0;
  int64_t cols_ = 0, rows_ = 0;
  std::vector<int32_t> index_;
  std::unordered_map<int64_t, int32_t> overflow_;
};

}  // namespace hamilton
