#include "calib/board_views.h"

#include <cmath>
#include <set>

#include <Eigen/Eigenvalues>

#include "core/error.h"

namespace hamilton {

namespace {

std::string FramePlace(int frame) { return "frame " + std::to_string(frame); }

// Appends the corners of one frame to `view`, checking ids and pixels.
void AppendCorners(const std::vector<CornerObservation>& observations, int frame,
                   const std::vector<Eigen::Vector3d>& corners_in_board, const std::string& file,
                   BoardView* view) {
  std::set<int> seen;
  for (const CornerObservation& observation : observations) {
    const int id = observation.corner_id;
    CheckInput(id >= 0 && id < static_cast<int>(corners_in_board.size()), file, FramePlace(frame),
               "corner id " + std::to_string(id) + " is outside the board (which has " +
                   std::to_string(corners_in_board.size()) + " corners)");
    CheckInput(seen.insert(id).second, file, FramePlace(frame),
               "corner id " + std::to_string(id) + " appears twice in the frame");
    CheckInput(observation.pixel.allFinite(), file, FramePlace(frame),
               "corner id " + std::to_string(id) + " has a pixel that is not a finite number");
    view->corner_ids.push_back(id);
    view->points_in_board.push_back(corners_in_board[id]);
    view->pixels.push_back(observation.pixel);
  }
}

}  // namespace

std::string BoardViewOptions::Check() const {
  if (min_corners < 4) return "BoardViewOptions: min_corners must be at least 4";
  if (!(min_spread_ratio >= 0.0 && min_spread_ratio <= 1.0))
    return "BoardViewOptions: min_spread_ratio must be in [0, 1]";
  if (!(min_extent_px >= 0.0)) return "BoardViewOptions: min_extent_px must not be negative";
  return "";
}

std::vector<BoardView> MakeBoardViews(const CameraCorners& corners, const BoardConfig& board,
                                      const std::string& file) {
  const std::vector<Eigen::Vector3d> corners_in_board = board.CornersInBoard();
  std::vector<BoardView> views;
  for (size_t frame = 0; frame < corners.frames.size(); ++frame) {
    if (corners.frames[frame].empty()) continue;
    BoardView view;
    view.frame = static_cast<int>(frame);
    AppendCorners(corners.frames[frame], view.frame, corners_in_board, file, &view);
    views.push_back(std::move(view));
  }
  return views;
}

BoardView MakeFloorView(const CameraCorners& corners, const BoardConfig& board,
                        const std::string& file) {
  const std::vector<Eigen::Vector3d> corners_in_board = board.CornersInBoard();
  BoardView view;
  view.frame = kFloorFrame;
  for (size_t frame = 0; frame < corners.frames.size(); ++frame)
    AppendCorners(corners.frames[frame], static_cast<int>(frame), corners_in_board, file, &view);
  return view;
}

bool IsUsableView(const BoardView& view, const BoardViewOptions& options) {
  // Distinct corners: a merged floor view repeats ids, which add no spread.
  const std::set<int> ids(view.corner_ids.begin(), view.corner_ids.end());
  if (static_cast<int>(ids.size()) < options.min_corners) return false;

  Eigen::Vector2d mean_board = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& p : view.points_in_board) mean_board += p.head<2>();
  mean_board /= view.size();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector3d& p : view.points_in_board) {
    const Eigen::Vector2d d = p.head<2>() - mean_board;
    covariance += d * d.transpose();
  }
  const Eigen::Vector2d eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(covariance).eigenvalues();  // ascending
  if (!(eigenvalues[1] > 0.0)) return false;
  if (std::sqrt(std::max(eigenvalues[0], 0.0) / eigenvalues[1]) < options.min_spread_ratio)
    return false;

  Eigen::Vector2d low = view.pixels.front(), high = view.pixels.front();
  for (const Eigen::Vector2d& pixel : view.pixels) {
    low = low.cwiseMin(pixel);
    high = high.cwiseMax(pixel);
  }
  return (high - low).norm() >= options.min_extent_px;
}

}  // namespace hamilton
