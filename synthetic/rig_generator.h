#pragma once
// Synthetic camera rigs: cameras on rings around a capture volume, aimed at its centre, each with
// its own intrinsics and OpenCV distortion (the model of core/camera.h).

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "core/rig.h"

namespace hamilton {

struct SyntheticRigOptions {
  int num_cameras = 8;
  int width = 1280;   // pixels
  int height = 1024;  // pixels
  // Cameras stand evenly spaced in azimuth on a ring of this radius around the volume centre
  // (metres, horizontal distance), alternating between `height_low_m` and `height_high_m` (camera
  // centre above the floor, metres).
  double ring_radius_m = 4.0;
  double height_low_m = 2.0;
  double height_high_m = 3.0;
  double azimuth_offset_deg = 22.5;  // azimuth of the first camera, from world +X towards +Y
  double azimuth_jitter_deg = 4.0;   // uniform +- jitter of each camera's azimuth on the ring
  double radius_jitter_m = 0.2;      // uniform +- jitter of the ring radius per camera
  Eigen::Vector3d target_in_world = Eigen::Vector3d(0.0, 0.0, 1.0);  // the volume centre, metres
  double aim_jitter_deg = 2.0;   // uniform +- yaw and pitch off the exact aim
  double roll_jitter_deg = 1.0;  // uniform +- roll about the optical axis
  // Intrinsics: focal length uniform in [focal_min_px, focal_max_px], fy = fx (square pixels);
  // principal point at the image centre + uniform +- principal_jitter_px.
  double focal_min_px = 1100.0;
  double focal_max_px = 1250.0;
  double principal_jitter_px = 12.0;
  // Distortion (k1, k2, p1, p2, k3): k1 uniform in [k1_min, k1_max], k2 uniform in [0, k2_max]
  // (non-negative, so the projection stays monotonic far beyond the image), p1, p2 uniform +-
  // tangential_max, k3 = 0.
  double k1_min = -0.10;
  double k1_max = -0.05;
  double k2_max = 0.02;
  double tangential_max = 2e-4;
  std::string name_prefix = "cam_";  // cameras are called cam_01, cam_02, ...

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// A rig of options.num_cameras cameras (error_px 0, adjusted false). Throws std::invalid_argument
// when the options are invalid. Deterministic in `seed`.
Rig GenerateSyntheticRig(const SyntheticRigOptions& options, uint64_t seed);

// cam_from_world of a camera at `center_in_world` looking at `target_in_world`, image x to the
// right and image y towards world -Z (down). Metres.
Rigid3d LookAt(const Eigen::Vector3d& center_in_world, const Eigen::Vector3d& target_in_world);

// True when `pixel` of `camera` lies inside its image and the undistorted normalised radius of the
// point is within the lens' sensible field of view (guards against points far outside the field of
// view that the distortion polynomial folds back into the image).
bool ProjectsSafely(const Camera& camera, const Eigen::Vector3d& point_in_cam,
                    Eigen::Vector2d* pixel, double margin_px = 0.0);

}  // namespace hamilton
