#pragma once
// Single-camera calibration from images or a video of a moving board: the board is detected in
// every frame (calib/detect/board_detector.h), the usable views (calib/board_views.h) go to
// cv::calibrateCamera, and the result is one core Camera (intrinsics; cam_from_world is the
// identity). `hamilton calibrate-camera` is a thin shell over these functions.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "calib/board_views.h"
#include "calib/detect/board_detector.h"
#include "core/board.h"
#include "core/camera.h"

namespace hamilton {

struct CameraIntrinsicsOptions {
  BoardDetectorOptions detector;
  BoardViewOptions views;  // which detections are worth a view (corner count, spread, extent)
  std::string camera_name = "cam_01";
  // Distortion coefficients of the model: 0, 4 (k1, k2, p1, p2), 5 (+ k3) or 8 (rational).
  int num_distortion = 5;
  bool fix_aspect_ratio = false;     // fx = fy (CALIB_FIX_ASPECT_RATIO)
  bool fix_principal_point = false;  // cx, cy at the image centre
  bool zero_tangential = false;      // p1 = p2 = 0
  // Views given to cv::calibrateCamera, evenly spread over the take (its cost grows with the cube
  // of the count); the others are still detected and reported.
  int max_views = 60;
  int min_views = 3;
  // Videos: detect in every video_stride-th frame.
  int video_stride = 1;
  // Optional progress: frames read so far and in all (0 when a video does not say).
  std::function<void(int done, int total)> progress;

  std::string Check() const;
};

// One image, or one frame of a video.
struct CalibrationViewSummary {
  std::string source;     // the image's path, or the video's
  int frame = 0;          // 0 for images; the frame index in a video
  int num_corners = 0;    // corners detected (0: the board was not found)
  bool inverted = false;  // found in the inverted image
  bool used = false;      // went into cv::calibrateCamera
  double rms_px = -1.0;   // reprojection RMS per component over this view, pixels; -1 if unused
};

struct CameraIntrinsicsSummary {
  std::vector<CalibrationViewSummary> views;  // every image or frame read, in order
  int num_frames = 0;                         // images or frames read
  int num_detected = 0;                       // with at least one corner
  int num_usable = 0;                         // passing options.views
  int num_used = 0;                           // given to cv::calibrateCamera
  int num_corners = 0;                        // corners of the used views
  // RMS reprojection error per residual component, sqrt(sum (dx^2 + dy^2) / 2N), pixels: the
  // project's convention (calib/calibrate_rig.h). OpenCV's calibrateCamera reports
  // sqrt(sum (dx^2 + dy^2) / N), sqrt(2) times larger: opencv_rms_px.
  double rms_px = 0.0;
  double opencv_rms_px = 0.0;
  double time_s = 0.0;
};

// A view per detection: the corners with their board positions. Throws InputError naming `source`
// and `place` (e.g. "frame 12", or empty) when a pixel is not finite or an id is outside the board.
BoardView MakeDetectionView(const BoardDetection& detection, const BoardConfig& board, int frame,
                            const std::string& source, const std::string& place = "");

// Calibrates from views already made. `sources[i]` names views[i] in error messages. Throws
// InputError (naming `input`) when fewer than options.min_views views are usable or the solution is
// not finite; std::invalid_argument on bad options or sizes.
Camera CalibrateCameraFromViews(const std::vector<BoardView>& views, int width, int height,
                                const std::string& input, const CameraIntrinsicsOptions& options,
                                CameraIntrinsicsSummary* summary);

// Reads and detects every image (all of one size). Throws InputError naming the file when an image
// cannot be read or differs in size, naming the images when the board is in none of them or too
// few views are usable.
Camera CalibrateCameraFromImages(const BoardConfig& board,
                                 const std::vector<std::filesystem::path>& images,
                                 const CameraIntrinsicsOptions& options,
                                 CameraIntrinsicsSummary* summary);

// The same over the frames of a video (cv::VideoCapture). Throws InputError naming the video when
// it cannot be opened or holds no frame, or as CalibrateCameraFromImages.
Camera CalibrateCameraFromVideo(const BoardConfig& board, const std::filesystem::path& video,
                                const CameraIntrinsicsOptions& options,
                                CameraIntrinsicsSummary* summary);

}  // namespace hamilton
