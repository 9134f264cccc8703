#pragma once
// The capture volume of a rig, as the report draws it in 3D and states it in the calibration
// section: the points of a voxel grid over the stage (between the floor, z = 0, and the highest
// camera, within the cameras' footprint) that at least `min_cameras` cameras see (in front of the
// camera, inside its image, where the lens model does not fold over), their bounding box and
// their volume.

#include <string>

#include <Eigen/Core>

#include "core/rig.h"

namespace hamilton::report {

struct CaptureVolumeOptions {
  int min_cameras = 3;       // Motive's rays to start a marker; reconstruction needs 2
  double voxel_m = 0.1;      // grid step; made coarser when the stage would need more than
  int max_voxels = 200000;   // ... this many voxels
  double min_depth_m = 0.1;  // a point nearer a camera than this is not seen by it
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct CaptureVolume {
  int voxels = 0;          // voxels seen by at least min_cameras cameras
  double voxel_m = 0.0;    // the step used
  double volume_m3 = 0.0;  // voxels * voxel_m^3
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  // bounding box
  bool empty() const { return voxels == 0; }
};

// Throws std::invalid_argument for invalid options. A rig of fewer than min_cameras cameras has
// an empty volume.
CaptureVolume FindCaptureVolume(const Rig& rig, const CaptureVolumeOptions& options = {});

// "Capture volume (seen by >= 3 cameras): 21.4 m3; x -2.1..2.0 m, y -1.9..2.0 m, z 0.0..2.3 m
// (0.1 m voxels)."
std::string CaptureVolumeNote(const CaptureVolume& volume, int min_cameras);

}  // namespace hamilton::report
