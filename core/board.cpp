#include "core/board.h"

#include <iterator>

namespace hamilton {

const char* BoardTypeName(BoardType type) {
  switch (type) {
    case BoardType::kCharuco:
      return "charuco";
    case BoardType::kAprilTagGrid:
      return "apriltag_grid";
    case BoardType::kChessboard:
      return "chessboard";
  }
  return "?";
}

int ArucoDictionaryIndex(const std::string& name) {
  // OpenCV's enum order, 0 .. 20.
  static const char* const kNames[] = {
      "DICT_4X4_50",         "DICT_4X4_100",       "DICT_4X4_250",       "DICT_4X4_1000",
      "DICT_5X5_50",         "DICT_5X5_100",       "DICT_5X5_250",       "DICT_5X5_1000",
      "DICT_6X6_50",         "DICT_6X6_100",       "DICT_6X6_250",       "DICT_6X6_1000",
      "DICT_7X7_50",         "DICT_7X7_100",       "DICT_7X7_250",       "DICT_7X7_1000",
      "DICT_ARUCO_ORIGINAL", "DICT_APRILTAG_16h5", "DICT_APRILTAG_25h9", "DICT_APRILTAG_36h10",
      "DICT_APRILTAG_36h11"};
  for (int i = 0; i < static_cast<int>(std::size(kNames)); ++i)
    if (name == kNames[i]) return i;
  return -1;
}

std::string BoardConfig::Check() const {
  if (cols < 2 || rows < 2) return "cols and rows must be at least 2";
  if (!(square_m > 0.0)) return "square_m must be positive";
  if (type == BoardType::kCharuco && !(marker_m > 0.0 && marker_m < square_m))
    return "marker_m must be positive and smaller than square_m";
  if (type == BoardType::kCharuco && ArucoDictionaryIndex(dictionary) < 0)
    return "unknown ArUco dictionary '" + dictionary + "' (DICT_4X4_50 ... DICT_APRILTAG_36h11)";
  if (type == BoardType::kAprilTagGrid && !(marker_m >= 0.0))
    return "marker_m (the gap between tags) must not be negative";
  return "";
}

bool BoardConfig::IsBlackSquare(int x, int y) const {
  const bool legacy = legacy_pattern && rows % 2 == 0;
  return legacy ? x % 2 != y % 2 : x % 2 == y % 2;
}

std::vector<std::array<Eigen::Vector3d, 4>> BoardConfig::CharucoMarkers() const {
  std::vector<std::array<Eigen::Vector3d, 4>> markers;
  const double inset = 0.5 * (square_m - marker_m);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      if (IsBlackSquare(x, y)) continue;
      const Eigen::Vector3d top_left(x * square_m + inset, y * square_m + inset, 0.0);
      markers.push_back({top_left, top_left + Eigen::Vector3d(marker_m, 0, 0),
                         top_left + Eigen::Vector3d(marker_m, marker_m, 0),
                         top_left + Eigen::Vector3d(0, marker_m, 0)});
    }
  return markers;
}

int BoardConfig::NumCorners() const {
  if (type == BoardType::kAprilTagGrid) return 4 * cols * rows;
  return (cols - 1) * (rows - 1);
}

std::vector<Eigen::Vector3d> BoardConfig::CornersInBoard() const {
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(NumCorners());
  if (type == BoardType::kAprilTagGrid) {
    const double pitch = square_m + marker_m;
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const int row = tag_order == TagOrder::kBottomLeft ? rows - 1 - r : r;
        const double x0 = c * pitch, y0 = row * pitch;
        // Tag corners in the AprilTag library's order as seen in an image with y down:
        // bottom-left, bottom-right, top-right, top-left.
        corners.emplace_back(x0, y0 + square_m, 0.0);
        corners.emplace_back(x0 + square_m, y0 + square_m, 0.0);
        corners.emplace_back(x0 + square_m, y0, 0.0);
        corners.emplace_back(x0, y0, 0.0);
      }
    return corners;
  }
  for (int r = 0; r < rows - 1; ++r)
    for (int c = 0; c < cols - 1; ++c)
      corners.emplace_back((c + 1) * square_m, (r + 1) * square_m, 0.0);
  return corners;
}

}  // namespace hamilton
