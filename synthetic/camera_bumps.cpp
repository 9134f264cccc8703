#include "synthetic/camera_bumps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include <Eigen/Geometry>

#include "core/error.h"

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
  const size_t first = text.find(':');
  const size_t second = first == std::string::npos ? first : text.find(':', first + 1);
  if (second == std::string::npos || text.find(':', second + 1) != std::string::npos)
    throw InputError("", "--bump " + text, "expected CAMERA:TIME:DEGREES, e.g. cam_03:1.0:0.1");
  CameraBump bump;
  bump.camera = CameraIndex(text.substr(0, first), rig, text);
  const std::optional<double> time = ParseNumber(text.substr(first + 1, second - first - 1));
  const std::optional<double> degrees = ParseNumber(text.substr(second + 1));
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
  bump.degrees = *degrees;
  return bump;
}

std::string CheckCameraBumps(const std::vector<CameraBump>& bumps, int num_cameras) {
  for (const CameraBump& bump : bumps) {
    if (bump.camera < 0 || (num_cameras >= 0 && bump.camera >= num_cameras))
      return "bump camera index " + std::to_string(bump.camera) + " is not a rig camera";
    if (bump.from_frame < 0) return "bump from_frame must not be negative";
    // Beyond a few degrees the bump is no longer a knock (and leaves most markers' images).
    if (!(std::abs(bump.degrees) <= 10.0)) return "bump degrees must be within [-10, 10]";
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

std::vector<RigChange> TrueRigChanges(const Rig& rig, const std::vector<CameraBump>& bumps) {
  const std::string problem = CheckCameraBumps(bumps, static_cast<int>(rig.cameras.size()));
  CheckArgument(problem.empty(), "TrueRigChanges: " + problem);
  std::vector<RigChange> changes;
  for (const CameraBump& bump : InFrameOrder(bumps)) {
    RigChange change;
    change.camera = rig.cameras[bump.camera].name;
    change.from_frame = bump.from_frame;
    change.cam_from_world = PoseAtFrame(rig, bumps, bump.camera, bump.from_frame);
    changes.push_back(change);
  }
  return changes;
}

}  // namespace hamilton
