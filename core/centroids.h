#pragma once
// 2D observations as cameras deliver them: marker centroids (capture/<camera>.csv) and board
// corners (calibration/<camera>.corners.csv). Pixels in the distorted image, pixel-centre
// convention.

#include <vector>

#include <Eigen/Core>

namespace hamilton {

struct Centroid {
  Eigen::Vector2d pixel;
  double radius = -1.0;  // blob radius in pixels; negative when the file left it empty
};

// centroids[frame] lists the centroids of one camera in one frame (any order).
struct CameraCentroids {
  std::vector<std::vector<Centroid>> frames;
};

struct CornerObservation {
  int corner_id = 0;  // as BoardConfig numbers corners
  Eigen::Vector2d pixel;
};

// corners[frame] lists the board corners one camera detected in one frame of the calibration take.
struct CameraCorners {
  std::vector<std::vector<CornerObservation>> frames;
};

}  // namespace hamilton
