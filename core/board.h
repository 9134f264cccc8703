#pragma once
// Calibration boards ([board] in session.toml) and the geometry of their corners.
//
// Board frame (as OpenCV's aruco and calib3d define it): origin at the outer corner of the first
// square, x along the columns, y along the rows, z = x cross y, into the printed face. Corner ids:
//  - charuco / chessboard: the (cols-1) x (rows-1) inner chessboard corners, id = r * (cols-1) + c,
//    at ((c+1) * square_m, (r+1) * square_m, 0). This is OpenCV's CharucoBoard::chessboardCorners
//    order.
//  - apriltag_grid: tag t = r * cols + c has four corners, id = 4 * t + k, k in the AprilTag
//    library's order: bottom-left, bottom-right, top-right, top-left of the printed tag (y down;
//    checked on rendered tags in tests/calib/detect_apriltag_test.cpp); its top-left corner is at
//    (c * (square_m + marker_m), r' * (square_m + marker_m)) with r' = r when tag 0 is at the
//    top-left of the print (tag_order top_left: OpenCV's aruco GridBoard, rows of ids run down the
//    page) and r' = rows - 1 - r when it is at the bottom-left (bottom_left: Kalibr's aprilgrid,
//    rows run up); square_m is the side of the library's quad (the black border's outer edge for
//    tag36h11). See calib/detect/apriltag_detector.h.
//
// Floor convention: the board lying face up on the floor sets the world frame. world_from_board is
// a half turn about the board's x axis: the world origin is the board origin, world X = board x,
// world Y = -board y, world Z = -board z (up, out of the printed face).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/rigid3.h"

namespace hamilton {

enum class BoardType { kCharuco, kAprilTagGrid, kChessboard };

// apriltag_grid: where tag 0 is on the print, and which way the rows of ids run (see above).
enum class TagOrder { kTopLeft, kBottomLeft };

struct BoardConfig {
  BoardType type = BoardType::kCharuco;
  int cols = 7;            // squares (charuco, chessboard) or tags (apriltag_grid) along x
  int rows = 5;            // likewise along y
  double square_m = 0.04;  // square side, or tag side for apriltag_grid, metres
  double marker_m = 0.02;  // charuco marker side; apriltag_grid: gap between tags, metres
  std::string dictionary = "DICT_6X6_250";  // charuco
  std::string family = "tag36h11";          // apriltag_grid
  TagOrder tag_order = TagOrder::kTopLeft;  // apriltag_grid
  // charuco: the layout of OpenCV before 4.6 (and of boards sold for it, e.g. calib.io's). It
  // differs only on boards with an even number of rows: there square (0, 0) is white and holds
  // marker 0 (OpenCV 4.6+: black, marker 0 in square (1, 0)). Corner ids and the frame are the
  // same.
  bool legacy_pattern = false;

  // Empty when valid, else what is wrong.
  std::string Check() const;
  int NumCorners() const;
  // Corner positions in the board frame (metres, z = 0), indexed by corner id.
  std::vector<Eigen::Vector3d> CornersInBoard() const;
  // charuco: whether square (x, y) (column, row) is black; the markers sit in the white ones.
  bool IsBlackSquare(int x, int y) const;
  // charuco: marker i's four corners in the board frame (clockwise from its top-left, as OpenCV's
  // Board::objPoints), markers numbered row by row through the white squares.
  std::vector<std::array<Eigen::Vector3d, 4>> CharucoMarkers() const;
};

// world_from_board for a board lying on the floor (see the floor convention above).
inline Rigid3d WorldFromFloorBoard() {
  return Rigid3d(Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0), Eigen::Vector3d::Zero());
}

const char* BoardTypeName(BoardType type);

// The index of an ArUco dictionary name ("DICT_6X6_250", ...) in OpenCV's
// cv::aruco::PREDEFINED_DICTIONARY_NAME, or -1 for an unknown name. Kept here, without the aruco
// header, so that the board detector (calib/) and the board renderer (synthetic/) share one table
// and a session's [board] is checked when it is read; tests/calib checks it against OpenCV's enum.
int ArucoDictionaryIndex(const std::string& name);

}  // namespace hamilton
