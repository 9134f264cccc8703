#include "synthetic/camera_bumps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include <Eigen/Geometry>

#include "core/error.h"
#include "core/io/intrinsics_toml.h"

namespace hamilton {

namespace {

// The bumps in the order they happen (stable: equal frames keep their given order).
std::vector<CameraBump> InFrameOrder(std::vector<CameraBump> bumps) {
  std::stable_sort(bumps.begin(), bumps.end(), [](const CameraBump& a, const CameraBump& b) {
    return a.from_frame < b.from_frame;
  });
  return bumps;
}

// A number filling all of `text`, or nullopt.
std::optional<double> ParseNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// The fields of CAMERA:TIME:DEGREES[:FOCAL_PERCENT], split at every ':'.
std::vector<std::string> SplitFields(const std::string& text) {
  std::vector<std::string> fields(1);
  for (const char ch : text) {
    if (ch == ':')
      fields.emplace_back();
    else
      fields.back() += ch;
  }
  return fields;
}

int CameraIndex(const std::string& text, const Rig& rig, const std::string& flag) {
  if (const std::optional<int> index = rig.Find(text)) return *index;
  const std::optional<double> number = ParseNumber(text);
  const int n = static_cast<int>(rig.cameras.size());
  if (number && *number == std::floor(*number) && *number >= 1 && *number <= n)
    return static_cast<int>(*number) - 1;
  throw InputError("", "--bump " + flag,
                   "no camera '" + text + "' (a camera name such as " + rig.cameras.front().name +
                       " or a number from 1 to " + std::to_string(n) + ")");
}

}  // namespace

CameraBump ParseCameraBump(const std::string& text, const Rig& rig, double rate_hz,
                           int num_frames) {
  CheckArgument(!rig.cameras.empty() && rate_hz > 0.0, "ParseCameraBump: needs a rig and a rate");
  const std::vector<std::string> fields = SplitFields(text);
  if (fields.size() != 3 && fields.size() != 4)
    throw InputError("", "--bump " + text,
                     "expected CAMERA:TIME:DEGREES[:FOCAL_PERCENT], e.g. cam_03:1.0:0.1 or "
                     "cam_03:1.0:0.5:0.5");
  CameraBump bump;
  bump.camera = CameraIndex(fields[0], rig, text);
  const std::optional<double> time = ParseNumber(fields[1]);
  const std::optional<double> degrees = ParseNumber(fields[2]);
  const std::optional<double> focal = fields.size() == 4 ? ParseNumber(fields[3]) : 0.0;
  if (!time || *time < 0.0)
    throw InputError("", "--bump " + text, "TIME must be a number of seconds, at least 0");
  if (!degrees || !(std::abs(*degrees) <= 10.0))
    throw InputError("", "--bump " + text, "DEGREES must be a number within [-10, 10]");
  // The first frame at or after TIME (frame f is at f / rate_hz seconds).
  bump.from_frame = static_cast<int>(std::ceil(*time * rate_hz - 1e-9));
  if (bump.from_frame >= num_frames) {
    char take[64];
    std::snprintf(take, sizeof(take), "%d frames at %g Hz", num_frames, rate_hz);
    throw InputError("", "--bump " + text,
                     std::string("TIME is past the end of the capture (") + take + ")");
  }
  if (!focal || !(std::abs(*focal) <= 10.0))
    throw InputError("", "--bump " + text, "FOCAL_PERCENT must be a number within [-10, 10]");
  bump.degrees = *degrees;
  bump.focal_percent = *focal;
  return bump;
}

std::string CheckCameraBumps(const std::vector<CameraBump>& bumps, int num_cameras) {
  for (const CameraBump& bump : bumps) {
    if (bump.camera < 0 || (num_cameras >= 0 && bump.camera >= num_cameras))
      return "bump camera index " + std::to_string(bump.camera) + " is not a rig camera";
    if (bump.from_frame < 0) return "bump from_frame must not be negative";
    // Beyond a few degrees the bump is no longer a knock (and leaves most markers' images).
    if (!(std::abs(bump.degrees) <= 10.0)) return "bump degrees must be within [-10, 10]";
    if (!(std::abs(bump.focal_percent) <= 10.0))
      return "bump focal_percent must be within [-10, 10]";
  }
  return "";
}

Rigid3d BumpedPose(const Rigid3d& cam_from_world, double degrees) {
  // The turn acts in the camera frame, whose origin is the centre: the centre stays fixed.
  const Eigen::Quaterniond turn(
      Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::UnitX()));
  return Rigid3d(turn, Eigen::Vector3d::Zero()) * cam_from_world;
}

Rigid3d PoseAtFrame(const Rig& rig, const std::vector<CameraBump>& bumps, int camera, int frame) {
  CheckArgument(camera >= 0 && camera < static_cast<int>(rig.cameras.size()),
                "PoseAtFrame: no such camera");
  Rigid3d pose = rig.cameras[camera].cam_from_world;
  for (const CameraBump& bump : InFrameOrder(bumps))
    if (bump.camera == camera && bump.from_frame <= frame) pose = BumpedPose(pose, bump.degrees);
  return pose;
}

Camera CameraAtFrame(const Rig& rig, const std::vector<CameraBump>& bumps, int camera, int frame) {
  Camera out = rig.cameras.at(camera);
  out.cam_from_world = PoseAtFrame(rig, bumps, camera, frame);
  for (const CameraBump& bump : bumps)
    if (bump.camera == camera && bump.from_frame <= frame) {
      out.intrinsics[kFx] *= 1.0 + bump.focal_percent / 100.0;
      out.intrinsics[kFy] *= 1.0 + bump.focal_percent / 100.0;
    }
  return out;
}

std::vector<RigChange> TrueRigChanges(const Rig& rig, const std::vector<CameraBump>& bumps) {
  const std::string problem = CheckCameraBumps(bumps, static_cast<int>(rig.cameras.size()));
  CheckArgument(problem.empty(), "TrueRigChanges: " + problem);
  std::vector<RigChange> changes;
  for (const CameraBump& bump : InFrameOrder(bumps)) {
    RigChange change;
    change.camera = rig.cameras[bump.camera].name;
    change.from_frame = bump.from_frame;
    const Camera camera = CameraAtFrame(rig, bumps, bump.camera, bump.from_frame);
    change.cam_from_world = camera.cam_from_world;
    if (camera.intrinsics != rig.cameras[bump.camera].intrinsics) change.lens = LensOf(camera);
    changes.push_back(change);
  }
  return changes;
}

}  // namespace hamilton
