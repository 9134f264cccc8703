#pragma once
// What every board detector returns (calib/detect/*_detector.h; calib/detect/board_detector.h picks
// the detector a BoardConfig asks for).
//
// Conventions: corner ids as BoardConfig numbers them (core/board.h: CornersInBoard()[id] is the
// corner's position on the board); pixels in the distorted image with the pixel-centre convention
// of
// ../shared/DESIGN.md (pixel (u, v)'s centre is at (u, v); the top-left pixel covers
// [-0.5, 0.5] x [-0.5, 0.5]). Detectors never print; they return an empty detection when the board
// is not in the image.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/board.h"
#include "core/centroids.h"

namespace hamilton {

struct BoardDetection {
  // Board corners found, ids ascending and unique, with their pixels (same length).
  std::vector<int> corner_ids;
  std::vector<Eigen::Vector2d> pixels;
  // For reporting: the ArUco markers (charuco) or AprilTags (apriltag_grid) decoded, with their
  // four corners in the detector's order (ArUco: clockwise from the marker's top-left; AprilTag:
  // the library's order, see calib/detect/apriltag_detector.h). Empty for chessboards. Tags of
  // other ids than the board's are listed too (their corners do not enter corner_ids).
  std::vector<int> tag_ids;
  std::vector<std::array<Eigen::Vector2d, 4>> tag_corners;
  // The board was found in the inverted image (printed white on black).
  bool inverted = false;

  int size() const { return static_cast<int>(corner_ids.size()); }
  bool empty() const { return corner_ids.empty(); }
  // The corners as one frame of calibration/<camera>.corners.csv holds them.
  std::vector<CornerObservation> ToCornerObservations() const;
};

// Sorts a detection's corners by id (tags keep their order). Helper for the detectors.
void SortCornersById(BoardDetection* detection);

}  // namespace hamilton
