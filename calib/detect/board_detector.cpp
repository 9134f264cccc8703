#include "calib/detect/board_detector.h"

#include <stdexcept>

#include <opencv2/core.hpp>

#include "core/error.h"
#include "core/io/frame_source.h"

namespace hamilton {

std::string BoardDetectorOptions::Check() const {
  for (const std::string& problem : {charuco.Check(), apriltag.Check(), chessboard.Check()})
    if (!problem.empty()) return problem;
  return "";
}

std::string BoardDetectorProblem(const BoardConfig& board) {
  try {
    const BoardDetector detector(board);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

BoardDetector::BoardDetector(const BoardConfig& board, const BoardDetectorOptions& options)
    : board_(board), options_(options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  switch (board.type) {
    case BoardType::kCharuco:
      charuco_ = std::make_unique<CharucoDetector>(board, options.charuco);
      break;
    case BoardType::kAprilTagGrid:
      apriltag_ = std::make_unique<AprilTagDetector>(board, options.apriltag);
      break;
    case BoardType::kChessboard: {
      ChessboardDetectorOptions chessboard = options.chessboard;
      chessboard.try_inverted = options.try_inverted;
      chessboard_ = std::make_unique<ChessboardDetector>(board, chessboard);
      break;
    }
  }
}

BoardDetector::~BoardDetector() = default;
BoardDetector::BoardDetector(BoardDetector&&) noexcept = default;
BoardDetector& BoardDetector::operator=(BoardDetector&&) noexcept = default;

BoardDetection BoardDetector::Detect(const cv::Mat& image) const {
  const cv::Mat grey = ToGrey8(image);
  auto detect = [&](const cv::Mat& input) {
    if (charuco_) return charuco_->Detect(input);
    if (apriltag_) return apriltag_->Detect(input);
    return chessboard_->Detect(input);
  };
  BoardDetection detection = detect(grey);
  // The chessboard detector tries the inverted image itself, before its slow fallback.
  if (!detection.empty() || !options_.try_inverted || chessboard_) return detection;
  cv::Mat inverted;
  cv::bitwise_not(grey, inverted);
  BoardDetection second = detect(inverted);
  if (second.empty()) return detection;  // keep the first pass's tags for reporting
  second.inverted = true;
  return second;
}

}  // namespace hamilton
