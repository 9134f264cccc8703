#pragma once
// One entry point for every board type: BoardDetector picks the detector a BoardConfig asks for
// (ChArUco, AprilTag grid, chessboard) and retries on the inverted image when the first pass finds
// nothing (a board printed white on black).

#include <memory>

#include <opencv2/core.hpp>

#include "calib/detect/apriltag_detector.h"
#include "calib/detect/board_detection.h"
#include "calib/detect/charuco_detector.h"
#include "calib/detect/chessboard_detector.h"
#include "core/board.h"

namespace hamilton {

struct BoardDetectorOptions {
  // When the first pass finds no corner, detect again in the inverted image.
  bool try_inverted = true;
  CharucoDetectorOptions charuco;
  AprilTagDetectorOptions apriltag;
  ChessboardDetectorOptions chessboard;

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// Build once per camera and call Detect per frame: the dictionary, the ArUco board and the AprilTag
// detector are made once. Detect is not safe to call concurrently on one object.
// What keeps the detectors from reading `board` (board.Check(), an unknown AprilTag family or
// ArUco dictionary, one with fewer codes than the board needs, a chessboard under 3 x 3), or ""
// when nothing does: the detectors' own checks, so that a session's or a BOARD.toml's [board] is
// refused as bad input before any frame is read.
std::string BoardDetectorProblem(const BoardConfig& board);

class BoardDetector {
 public:
  // Throws std::invalid_argument when board.Check() or options.Check() fails, or the dictionary or
  // family is unknown.
  explicit BoardDetector(const BoardConfig& board, const BoardDetectorOptions& options = {});
  ~BoardDetector();
  BoardDetector(BoardDetector&&) noexcept;
  BoardDetector& operator=(BoardDetector&&) noexcept;

  // The board's corners in `image` (formats as ToGrey8 of core/io/frame_source.h accepts); empty
  // when not found.
  BoardDetection Detect(const cv::Mat& image) const;

  const BoardConfig& board() const { return board_; }

 private:
  BoardConfig board_;
  BoardDetectorOptions options_;
  std::unique_ptr<CharucoDetector> charuco_;
  std::unique_ptr<AprilTagDetector> apriltag_;
  std::unique_ptr<ChessboardDetector> chessboard_;
};

}  // namespace hamilton
