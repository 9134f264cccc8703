#include "calib/detect/chessboard_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace hamilton {

namespace {

// The grey level around `point`, or -1 when it lies outside the image.
double MeanAround(const cv::Mat& grey, const cv::Point2f& point, int half) {
  const int x = static_cast<int>(std::lround(point.x)), y = static_cast<int>(std::lround(point.y));
  if (x - half < 0 || y - half < 0 || x + half >= grey.cols || y + half >= grey.rows) return -1.0;
  return cv::mean(grey(cv::Rect(x - half, y - half, 2 * half + 1, 2 * half + 1)))[0];
}

double SmallestSpacing(const std::vector<cv::Point2f>& grid, int nc, int nr) {
  double spacing = std::numeric_limits<double>::infinity();
  for (int r = 0; r < nr; ++r)
    for (int c = 0; c < nc; ++c) {
      const cv::Point2f& p = grid[r * nc + c];
      if (c + 1 < nc) spacing = std::min(spacing, cv::norm(grid[r * nc + c + 1] - p));
      if (r + 1 < nr) spacing = std::min(spacing, cv::norm(grid[(r + 1) * nc + c] - p));
    }
  return spacing;
}

// Reorders OpenCV's row-major grid (nc corners a row, nr rows) to the board's order (see the
// header): clockwise axes, then the black outer square at corner 0 when the colouring tells.
std::vector<cv::Point2f> ToBoardOrder(const cv::Mat& grey, const std::vector<cv::Point2f>& grid,
                                      int nc, int nr) {
  auto at = [&](const std::vector<cv::Point2f>& g, int c, int r) { return g[r * nc + c]; };
  std::vector<cv::Point2f> out(grid.size());
  const cv::Point2f ex = at(grid, 1, 0) - at(grid, 0, 0), ey = at(grid, 0, 1) - at(grid, 0, 0);
  const bool mirrored = ex.x * ey.y - ex.y * ey.x < 0.0;
  for (int r = 0; r < nr; ++r)
    for (int c = 0; c < nc; ++c) out[r * nc + c] = at(grid, mirrored ? nc - 1 - c : c, r);
  // Squares (0, 0) and (nc, nr) differ in colour when nc + nr is odd (cols + rows odd).
  if ((nc + nr) % 2 == 0 || nc < 2 || nr < 2) return out;
  const cv::Point2f first = at(out, 0, 0), last = at(out, nc - 1, nr - 1);
  const cv::Point2f outside_first = first + 0.5f * (first - at(out, 1, 1));
  const cv::Point2f outside_last = last + 0.5f * (last - at(out, nc - 2, nr - 2));
  const int half = std::max(1, static_cast<int>(0.15 * SmallestSpacing(out, nc, nr)));
  const double grey_first = MeanAround(grey, outside_first, half);
  const double grey_last = MeanAround(grey, outside_last, half);
  if (grey_first < 0.0 || grey_last < 0.0 || grey_first <= grey_last) return out;
  std::reverse(out.begin(), out.end());  // a half turn
  return out;
}

}  // namespace

std::string ChessboardDetectorOptions::Check() const {
  if (!(window_ratio > 0.0)) return "ChessboardDetectorOptions: window_ratio must be positive";
  if (max_half_window_px < 2) return "ChessboardDetectorOptions: max_half_window_px must be >= 2";
  if (fixed_half_window_px != 0 && fixed_half_window_px < 1)
    return "ChessboardDetectorOptions: fixed_half_window_px must be 0 (adaptive) or >= 1";
  if (max_iterations < 1) return "ChessboardDetectorOptions: max_iterations must be positive";
  if (!(epsilon_px > 0.0)) return "ChessboardDetectorOptions: epsilon_px must be positive";
  return "";
}

ChessboardDetector::ChessboardDetector(const BoardConfig& board,
                                       const ChessboardDetectorOptions& options)
    : board_(board), options_(options) {
  CheckArgument(board.type == BoardType::kChessboard,
                "ChessboardDetector: the board is not a chessboard");
  const std::string problem = board.Check();
  CheckArgument(problem.empty(), "ChessboardDetector: " + problem);
  CheckArgument(board.cols >= 3 && board.rows >= 3,
                "ChessboardDetector: a chessboard needs at least 3 x 3 squares");
  const std::string options_problem = options.Check();
  CheckArgument(options_problem.empty(), options_problem);
}

std::vector<cv::Point2f> ChessboardDetector::FindClassic(const cv::Mat& grey) const {
  const int nc = board_.cols - 1, nr = board_.rows - 1;
  std::vector<cv::Point2f> grid;
  if (!cv::findChessboardCorners(grey, cv::Size(nc, nr), grid,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
    return {};
  const int half =
      options_.fixed_half_window_px > 0
          ? options_.fixed_half_window_px
          : std::clamp(
                static_cast<int>(std::floor(options_.window_ratio * SmallestSpacing(grid, nc, nr))),
                2, options_.max_half_window_px);
  cv::cornerSubPix(grey, grid, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                    options_.max_iterations, options_.epsilon_px));
  return grid;
}

BoardDetection ChessboardDetector::Detect(const cv::Mat& grey) const {
  CheckArgument(grey.type() == CV_8UC1, "ChessboardDetector::Detect: needs an 8-bit grey image");
  const int nc = board_.cols - 1, nr = board_.rows - 1;
  BoardDetection detection;
  // The image whose dark squares are the board's black ones: it decides the grid's order.
  cv::Mat polarity = grey;
  std::vector<cv::Point2f> grid = FindClassic(grey);
  if (grid.empty() && options_.try_inverted) {
    cv::Mat inverted;
    cv::bitwise_not(grey, inverted);
    grid = FindClassic(inverted);
    if (!grid.empty()) {
      detection.inverted = true;
      polarity = inverted;
    }
  }
  if (grid.empty() && options_.fallback_sector_based &&
      !cv::findChessboardCornersSB(grey, cv::Size(nc, nr), grid,
                                   cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_ACCURACY))
    grid.clear();
  if (static_cast<int>(grid.size()) != nc * nr) return BoardDetection();
  for (const cv::Point2f& p : grid)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return BoardDetection();
  grid = ToBoardOrder(polarity, grid, nc, nr);
  for (int id = 0; id < nc * nr; ++id) {
    detection.corner_ids.push_back(id);
    detection.pixels.emplace_back(grid[id].x, grid[id].y);
  }
  return detection;
}

}  // namespace hamilton
