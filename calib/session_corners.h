#pragma once
// The image front-end of `hamilton calibrate`: board corners detected in the calibration take's
// images, written as the corner files the calibration reads.
//
//   in:  DIR/calibration/<camera>/NNNNNN.png (numbered images, the number is the frame index; any
//        image format) or DIR/calibration/<camera>.mp4 (or .mkv, .avi, ...: any video
//        cv::VideoCapture reads; frame i of every camera's video is one instant), as
//        core/io/frame_source.h finds them, and
//        DIR/calibration/floor/<camera>.png (one image, any format), floor/<camera>/ numbered
//        images or floor/<camera>.mp4, the board lying on the floor
//   out: DIR/calibration/<camera>.corners.csv and DIR/calibration/floor/<camera>.corners.csv
//
// Frames are synchronised by index across cameras: cameras whose takes differ in length simply
// have no corners in the frames they lack. With `stride` N only frames 0, N, 2N, ... are
// detected (long videos of a slowly moving board). Cameras that already have a corners file are
// left alone unless `overwrite` is set, so detection runs once per session.

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calib/detect/board_detector.h"

namespace hamilton {

struct SessionCornerOptions {
  BoardDetectorOptions detector;
  bool overwrite = false;  // detect again even where a corners file exists
  int stride = 1;          // detect every stride-th frame of the take (the floor take: all)
  int num_threads = 0;     // cameras detected in parallel; 0: all hardware threads
  std::string Check() const;
};

struct CameraCornerSummary {
  std::string name;
  std::string source;  // the image folder or the video
  int frames = 0;      // images or video frames read
  int frames_with_board = 0;
  long corners = 0;
  bool floor = false;    // a floor view with corners
  bool skipped = false;  // a corners file was there already
};

struct SessionCornerSummary {
  std::vector<CameraCornerSummary> cameras;
  double seconds = 0.0;
};

// Detects and writes the corner files of every camera of DIR/session.toml that has calibration
// images or a video. Cameras with neither are left out (the calibration then needs their corner
// files). Throws InputError naming the file for an unreadable image or video.
SessionCornerSummary DetectSessionCorners(const std::filesystem::path& dir,
                                          const SessionCornerOptions& options = {},
                                          const std::function<void(double)>& progress = {});

// True when DIR has calibration images or a video for `camera`.
bool HasCalibrationImages(const std::filesystem::path& dir, const std::string& camera);

// The width and height of `camera`'s calibration images or video, or nullopt when it has none.
std::optional<std::array<int, 2>> CalibrationImageSize(const std::filesystem::path& dir,
                                                       const std::string& camera);

}  // namespace hamilton
