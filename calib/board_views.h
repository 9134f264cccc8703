#pragma once
// Board views: the corners one camera saw in one frame of the calibration take (or in the whole
// floor take), paired with their positions on the board, and the test that a view is worth using.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/board.h"
#include "core/centroids.h"

namespace hamilton {

// The frame number given to the floor take's view: every frame of the floor take shows the board at
// the same place on the floor, so a camera's floor frames are merged into one view.
constexpr int kFloorFrame = -1;

struct BoardView {
  int frame = 0;                                 // calibration-take frame, or kFloorFrame
  std::vector<int> corner_ids;                   // as BoardConfig numbers corners
  std::vector<Eigen::Vector3d> points_in_board;  // metres, z = 0
  std::vector<Eigen::Vector2d> pixels;           // distorted image, pixel-centre convention

  int size() const { return static_cast<int>(pixels.size()); }
};

struct BoardViewOptions {
  // A view needs at least this many corners (cv::calibrateCamera and PnP need 4 on a plane; more
  // keeps the pose well conditioned).
  int min_corners = 8;
  // The corners must not be close to a line: the smaller principal standard deviation of their
  // board positions, relative to the larger, must reach this ratio.
  double min_spread_ratio = 0.15;
  // The corners must span at least this many pixels across (bounding-box diagonal).
  double min_extent_px = 20.0;

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// One view per frame with detections (frames of `corners.frames` that are empty are skipped).
// Throws InputError naming `file` and the frame when a corner id is outside the board, repeated in
// a frame, or a pixel is not finite.
std::vector<BoardView> MakeBoardViews(const CameraCorners& corners, const BoardConfig& board,
                                      const std::string& file);

// The floor take's corners, all frames merged into one view with frame = kFloorFrame (the board
// does not move). Same checks as MakeBoardViews; an empty take gives a view with no corners.
BoardView MakeFloorView(const CameraCorners& corners, const BoardConfig& board,
                        const std::string& file);

// True when the view passes BoardViewOptions (enough corners, spread on the board and in the
// image).
bool IsUsableView(const BoardView& view, const BoardViewOptions& options);

}  // namespace hamilton
