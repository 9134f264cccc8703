#pragma once
// AprilTags and AprilTag grids with the AprilTag 3 library (AprilRobotics/apriltag), families
// tag36h11, tag25h9, tag16h5, tag36h10, tagStandard41h12, tagStandard52h13, tagCircle21h7,
// tagCircle49h12 and tagCustom48h12.
//
// Corners: the library's four corners of each tag, in its order: in the tag's own upright image
// (as apriltag_to_image draws it, y down) bottom-left, bottom-right, top-right, top-left, which is
// counter-clockwise as seen on the page. They are the corners of the quad the library fits: the
// outer edge of the black border for the classic families (8 of tag36h11's 10 modules), the border
// square of width_at_border modules for the tagStandard and tagCircle families.
//
// Pixel convention: the library puts pixel (u, v)'s centre at (u + 0.5, v + 0.5) (its decimation
// code says so, and rendered tags with exact truth show a mean error of (+0.49, +0.49) px against
// the pixel-centre convention: tests/calib/detect_apriltag_test.cpp). Detect subtracts
// kAprilTagPixelOffset from every coordinate, so its corners follow ours (pixel (u, v)'s centre at
// (u, v)). Add it back to compare with the library's own output.
//
// Grid boards (core/board.h): tag id t sits at column t % cols, row t / cols; its corner k in the
// order above is board corner 4 t + k. Tags of other ids, and board tags seen more than once (a
// reflection, a second board), are reported in tag_ids only.

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "calib/detect/board_detection.h"
#include "core/board.h"

namespace hamilton {

// Library pixel = ours + kAprilTagPixelOffset, in x and in y.
constexpr double kAprilTagPixelOffset = 0.5;

struct AprilTagDetectorOptions {
  // The library's quad_decimate: 1 fits quads at full resolution (slower, most precise); 2 halves.
  double quad_decimate = 1.0;
  double quad_sigma = 0.0;  // Gaussian blur before quad fitting, pixels
  // Snap the quad's edges to the strongest gradients (the library's refine_edges).
  bool refine_edges = true;
  double decode_sharpening = 0.25;
  int num_threads = 1;
  // Bit errors corrected when decoding (the library's bits_corrected; its tables grow fast with it
  // for the large families).
  int max_hamming = 1;
  // Detections with a smaller decision margin are dropped (0 keeps all the library accepts).
  double min_decision_margin = 0.0;

  std::string Check() const;
};

// True for the family names listed above.
bool IsAprilTagFamily(const std::string& family);

class AprilTagDetector {
 public:
  // Loose tags of one family: Detect fills tag_ids and tag_corners only. Throws
  // std::invalid_argument for an unknown family or invalid options.
  AprilTagDetector(const std::string& family, const AprilTagDetectorOptions& options = {});
  // A grid board (board.type == kAprilTagGrid, family board.family): corner_ids as well.
  AprilTagDetector(const BoardConfig& board, const AprilTagDetectorOptions& options = {});
  ~AprilTagDetector();

  BoardDetection Detect(const cv::Mat& grey) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hamilton
