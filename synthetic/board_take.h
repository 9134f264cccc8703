#pragma once
// The synthetic calibration take: a board moved through the capture volume and seen by the rig as
// 2D corner observations (as a detector would report them), and one view of the board lying on the
// floor at the world origin, which sets the world frame (core/board.h, WorldFromFloorBoard).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/board.h"
#include "core/centroids.h"
#include "core/rig.h"

namespace hamilton {

struct BoardTakeOptions {
  int num_frames = 200;    // frames of the calibration take
  int frames_per_key = 5;  // the board moves smoothly between random key poses this far apart
  // Key positions of the board centre: uniform in a disc of this radius (metres) about the volume
  // centre's vertical axis, at heights uniform in [height_min_m, height_max_m].
  Eigen::Vector3d volume_center = Eigen::Vector3d(0.0, 0.0, 1.0);
  double volume_radius_m = 1.5;
  double height_min_m = 0.6;
  double height_max_m = 2.0;
  // Key orientations: the printed face turns towards a camera (cycling through the rig) with a
  // uniform +- yaw_jitter_deg about the vertical, tilts up or down by up to max_tilt_deg, and rolls
  // by up to +- max_roll_deg about its normal.
  double yaw_jitter_deg = 40.0;
  double max_tilt_deg = 50.0;
  double max_roll_deg = 45.0;
  // A corner is detected when it lies in front of the camera, inside the image by margin_px, on the
  // printed face towards the camera, and the view ray meets the face at most max_view_angle_deg off
  // its normal; a camera reports a frame only with at least min_corners corners.
  double max_view_angle_deg = 75.0;
  double margin_px = 2.0;
  int min_corners = 6;
  double noise_px = 0.1;  // standard deviation of the Gaussian corner noise per axis, pixels
  // Frames of the board lying still on the floor (GenerateFloorView), each with its own noise, as
  // a camera records the static board for a moment: the floor sets the world frame, and one
  // frame's noise tilts the whole world (~0.015 deg, 1-1.5 mm at the cameras for 0.1 px).
  int floor_frames = 1;

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

struct BoardTake {
  std::vector<Rigid3d> world_from_board;  // one per frame (truth)
  std::vector<CameraCorners> corners;     // one per camera of the rig, num_frames frames each
};

// The moving board. Throws std::invalid_argument for invalid options or board. Deterministic in
// `seed`.
BoardTake GenerateBoardTake(const Rig& rig, const BoardConfig& board,
                            const BoardTakeOptions& options, uint64_t seed);

// options.floor_frames frames of the board lying still on the floor, world_from_board =
// WorldFromFloorBoard(): corners[camera] has floor_frames frames (independent noise), empty for
// cameras that do not see the board.
BoardTake GenerateFloorView(const Rig& rig, const BoardConfig& board,
                            const BoardTakeOptions& options, uint64_t seed);

// The corners of `board` at world_from_board as `camera` detects them (no noise), applying the
// visibility rules of `options` (except min_corners).
std::vector<CornerObservation> VisibleCorners(const Camera& camera, const BoardConfig& board,
                                              const Rigid3d& world_from_board,
                                              const BoardTakeOptions& options);

}  // namespace hamilton
