#pragma once
// BVH motion files: hierarchy (any channel order per joint, end sites) and motion, with every
// joint's rotation held as a unit quaternion inside. A BVH channel order `Zrotation Yrotation
// Xrotation` means R = Rz * Ry * Rx (intrinsic, in the order listed). Units are whatever the file
// uses (BVH declares none); axes are the file's (usually Y up): conversions happen in the caller,
// explicitly.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hamilton {

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

// The channel's name as BVH files spell it ("Xposition", ..., "Zrotation").
const char* BvhChannelName(BvhChannel channel);

struct BvhJoint {
  std::string name;  // end sites are named "<parent>_End" (the file gives them no name)
  int parent = -1;   // index into BvhMotion::joints; parents come before children
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // OFFSET, in the file's units
  std::vector<BvhChannel> channels;                  // empty for end sites
  bool end_site = false;
};

struct BvhMotion {
  std::vector<BvhJoint> joints;  // depth-first, as in the file, end sites included
  double frame_time_s = 0.0;
  // rotations[frame][joint]: the joint's local rotation (identity for end sites and joints without
  // rotation channels). translations[frame][joint]: the joint's position channels, or its OFFSET
  // when it has none (so that forward kinematics is uniform).
  std::vector<std::vector<Eigen::Quaterniond>> rotations;
  std::vector<std::vector<Eigen::Vector3d>> translations;

  int num_frames() const { return static_cast<int>(rotations.size()); }
};

// Throws InputError naming the file and the line on bad input.
BvhMotion ReadBvh(const std::filesystem::path& path);
// Writes each joint's own channel order, with Euler angles kept continuous across frames (no ±180°
// jumps) and gimbal lock handled. `precision` is the number of decimals written.
void WriteBvh(const std::filesystem::path& path, const BvhMotion& motion, int precision = 6);

// World positions of every joint (end sites included) at `frame`, in the file's units and axes.
std::vector<Eigen::Vector3d> BvhJointPositions(const BvhMotion& motion, int frame);

// The same as ReadBvh, from the file's contents; `file_name` is used in error messages only.
BvhMotion ParseBvh(const std::string& text, const std::string& file_name = "<bvh>");
// The text WriteBvh writes. Throws std::invalid_argument for a motion that cannot be written
// (parents after children, frame arrays of the wrong size, names with line breaks, ...).
std::string FormatBvh(const BvhMotion& motion, int precision = 6);

// Changes units: multiplies every OFFSET and every translation by `factor` (> 0), e.g. 0.01 for a
// file in centimetres to metres. Rotations are unchanged.
void ScaleBvh(BvhMotion* motion, double factor);

// Changes the world basis of a Y-up file to Hamilton's Z-up by the rotation r of +90 degrees about
// X: file X -> world X, file Y -> world Z, file Z -> world -Y (right-handed, a proper rotation).
// Every joint's OFFSET and translation become r * v and every local rotation becomes r q r*, so the
// skeleton keeps its shape and every world position p becomes r * p. Channel names are renamed with
// the axes (Y <-> Z; the sign of the angle lives in the quaternion), so that each joint's rotations
// stay exactly representable by its channels: `Zrotation Yrotation Xrotation` becomes `Yrotation
// Zrotation Xrotation`.
void BvhYUpToZUp(BvhMotion* motion);

}  // namespace hamilton
