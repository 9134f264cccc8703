#pragma once
// Static reflections of one camera: a bright spot that stays at the same pixel in most frames of a
// take (a shiny fixture, another camera's strobe) is not a marker. The blobs of the take are binned
// in a grid; a 3 x 3 block of cells that holds a blob in at least min_share of the frames is a
// reflection, masked at its mean position.

#include <string>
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

}  // namespace hamilton
