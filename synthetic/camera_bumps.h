#pragma once
// Bumped cameras in a synthetic capture: from a given frame on, a camera's true pose is turned by
// a few hundredths or tenths of a degree, as when someone knocks a tripod or a mount creeps. The
// turn is about the camera's own x axis through its centre (a nod: the image moves up or down,
// the centre stays where it was), right-handed: cam'_from_world = Rx(angle) * cam_from_world.
// A bump may also change the focal length (a lens knocked: fx and fy scaled by
// 1 + focal_percent / 100, the principal point and the distortion kept). Later bumps of the same
// camera compose with the earlier ones. The capture's centroids are
// projected through the bumped pose; the calibration takes (recorded before the capture) and
// rig.toml never see it; truth/bumps.toml records it (core/io/rig_changes_toml.h layout).

#include <string>
#include <vector>

#include "core/camera.h"
#include "core/io/rig_changes_toml.h"
#include "core/rig.h"

namespace hamilton {

struct CameraBump {
  int camera = 0;              // index into the rig's cameras
  int from_frame = 0;          // first capture frame with the new pose
  double degrees = 0.0;        // turn about the camera's x axis, degrees (right-handed)
  double focal_percent = 0.0;  // change of fx and fy, percent of the focal length before it
};

// Empty when the bumps are usable for a rig of `num_cameras` cameras (num_cameras < 0: the camera
// index is not checked), else what is wrong.
std::string CheckCameraBumps(const std::vector<CameraBump>& bumps, int num_cameras = -1);

// cam_from_world turned by `degrees` about the camera's x axis through its centre.
Rigid3d BumpedPose(const Rigid3d& cam_from_world, double degrees);

// The true pose of rig camera `camera` in `frame`: its rig pose with every bump of that camera
// whose from_frame <= frame applied, in the order of their frames.
Rigid3d PoseAtFrame(const Rig& rig, const std::vector<CameraBump>& bumps, int camera, int frame);

// The true camera `camera` in `frame`: PoseAtFrame's pose, and fx, fy scaled by every bump of
// that camera whose from_frame <= frame.
Camera CameraAtFrame(const Rig& rig, const std::vector<CameraBump>& bumps, int camera, int frame);

// Parses `hamilton synth --bump CAMERA:TIME:DEGREES[:FOCAL_PERCENT]`: CAMERA a camera name of the
// rig (cam_03) or its number counted from 1, TIME seconds from the capture's start (the bump takes
// effect from the first frame at or after it; it must fall inside the take of `num_frames` frames),
// DEGREES the turn, FOCAL_PERCENT (optional, default 0) the focal length's change. Throws
// InputError(place "--bump") naming what is wrong.
CameraBump ParseCameraBump(const std::string& text, const Rig& rig, double rate_hz, int num_frames);

// truth/bumps.toml: one change per bump, in frame order, with the camera's pose after it and,
// when its intrinsics then differ from the rig's, its intrinsics (RigChange::lens).
std::vector<RigChange> TrueRigChanges(const Rig& rig, const std::vector<CameraBump>& bumps);

}  // namespace hamilton
