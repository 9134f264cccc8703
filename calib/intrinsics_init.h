#pragma once
// First guess of one camera's intrinsics and of the board pose in each of its views:
// cv::calibrateCamera over an evenly spread subset of the camera's usable views, then a planar PnP
// (IPPE, refined by Levenberg-Marquardt) for every usable view with those intrinsics. The bundle
// adjustment refines everything afterwards.

#include <map>
#include <string>
#include <vector>

#include "calib/board_views.h"
#include "core/camera.h"
#include "core/rigid3.h"

namespace hamilton {

struct IntrinsicsInitOptions {
  // Distortion coefficients of the model: 0, 4 (k1, k2, p1, p2), 5 (+ k3) or 8 (rational).
  int num_distortion = 5;
  // k3 (and k4..k6) stay zero in the first guess: with few views cv::calibrateCamera trades k3
  // against the focal length; the bundle adjustment frees them with all views at hand.
  bool fix_higher_order_in_init = true;
  // Views given to cv::calibrateCamera (its cost grows with the cube of the view count).
  int max_views = 25;
  // A camera needs at least this many usable views.
  int min_views = 3;

  std::string Check() const;
};

struct IntrinsicsInit {
  Camera camera;                          // name, size, intrinsics; cam_from_world is the identity
  std::map<int, Rigid3d> cam_from_board;  // per usable view, keyed by frame (kFloorFrame for floor)
  double calibrate_rms_px = 0.0;  // cv::calibrateCamera's RMS per residual component, pixels
  int num_views_calibrated = 0;   // views given to cv::calibrateCamera
};

// cv::calibrateCamera flags for a distortion model of num_distortion coefficients (0, 4, 5, 8):
// the coefficients the model does not have are held at zero.
int OpenCvDistortionFlags(int num_distortion);

// `views` are the camera's usable views (IsUsableView). Throws std::invalid_argument when there are
// fewer than options.min_views, or when `width`/`height` are not positive.
IntrinsicsInit InitializeIntrinsics(const std::string& name, int width, int height,
                                    const std::vector<BoardView>& views,
                                    const IntrinsicsInitOptions& options);

// The pose of the board in one view given the camera's intrinsics (planar PnP, IPPE then LM).
// False when OpenCV finds no pose.
bool EstimateBoardPose(const Camera& camera, const BoardView& view, Rigid3d* cam_from_board);

}  // namespace hamilton
