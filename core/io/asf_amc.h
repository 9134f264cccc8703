#pragma once
// Acclaim ASF skeletons and AMC motions, as the CMU Graphics Lab Motion Capture Database uses them,
// and their conversion to a BvhMotion (so that the rest of the program handles one motion type).
// See docs/trc_bvh.md.
//
// Conventions (those of the CMU tools, e.g. the mocapPlayer and amc_parser):
//  - A bone's `direction` is a unit vector in the world axes of the rest pose; the bone runs from
//    its parent's end to its parent's end + length * direction. The root has no length: its
//    children start at the root's position.
//  - `axis a b c XYZ` (the root's `orientation` with its `axis XYZ`) gives the bone's local axes
//    C in the world at rest: the rotations about the fixed x, then y, then z axes (for the order
//    XYZ), i.e. C = Rz(c) Ry(b) Rx(a).
//  - A bone's AMC values are its `dof`s in the listed order. Its motion rotation in its local axes
//    is M = Rz(rz) Ry(ry) Rx(rx) (rotation dofs the bone lacks are 0); the root's uses the order of
//    its `axis`. The bone's world rotation is G = G_parent C M C^-1.
//  - Lengths are in ASF units; `:units length L` means one unit is 1/L inch for CMU files, so
//    AsfSkeleton::MetresPerUnit() = 0.0254 / L (0.05644 m for CMU's 0.45).
//  - Angles in degrees unless `:units angle rad` (or the AMC's `:RADIANS`).
// Translation dofs (tx ty tz) and length dofs (l) of non-root bones are rejected (InputError).

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/io/bvh.h"

namespace hamilton {

enum class AsfDof { kTx, kTy, kTz, kRx, kRy, kRz };

struct AsfBone {
  std::string name;
  int parent = -1;  // index into AsfSkeleton::bones; -1 for the root only
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // unit, world axes at rest
  double length = 0.0;                                  // ASF length units
  // C: the bone's local axes in the world at rest.
  Eigen::Quaterniond axis = Eigen::Quaterniond::Identity();
  // The order of the bone's rotations in M, as axes (0 = x); {0, 1, 2} (M = Rz Ry Rx) for bones.
  std::array<int, 3> rotation_order = {0, 1, 2};
  std::vector<AsfDof> dofs;  // the order of its values on an AMC line
};

struct AsfSkeleton {
  std::string name;
  double length_unit = 1.0;                                 // `:units length`
  bool degrees = true;                                      // `:units angle`
  Eigen::Vector3d root_position = Eigen::Vector3d::Zero();  // rest position, ASF units
  std::vector<AsfBone> bones;  // bones[0] is the root; parents come before children

  // The index of the bone called `name`, or -1.
  int Find(const std::string& name) const;
  double MetresPerUnit() const { return 0.0254 / length_unit; }
};

struct AmcMotion {
  int first_frame = 1;  // the frame number of the first frame in the file
  // root_positions[frame]: the root's translation dofs (its rest position where it has none), ASF
  // units, world axes.
  std::vector<Eigen::Vector3d> root_positions;
  // rotations[frame][bone]: the bone's motion rotation M in its local axes (identity for bones
  // without rotation dofs or absent from a frame), each series kept in one hemisphere.
  std::vector<std::vector<Eigen::Quaterniond>> rotations;

  int num_frames() const { return static_cast<int>(rotations.size()); }
};

// Throw InputError(file, "line N", what) on bad input.
AsfSkeleton ReadAsf(const std::filesystem::path& path);
AmcMotion ReadAmc(const std::filesystem::path& path, const AsfSkeleton& skeleton);
AsfSkeleton ParseAsf(const std::string& text, const std::string& file_name = "<asf>");
AmcMotion ParseAmc(const std::string& text, const AsfSkeleton& skeleton,
                   const std::string& file_name = "<amc>");

// One BVH joint per bone, named as the bone, at the bone's start (the root's joint "root" at the
// root), with the rest pose of the ASF as the BVH rest pose (all rotations identity, OFFSETs in
// world axes: a joint's OFFSET is its parent bone's length * direction); an End Site at the end of
// every bone without children. The root gets `Xposition Yposition Zposition Zrotation Yrotation
// Xrotation`, every other joint `Zrotation Yrotation Xrotation`. Joint rotations are C M C^-1, so
// forward kinematics gives the ASF/AMC positions exactly. Units stay ASF units (ScaleBvh with
// skeleton.MetresPerUnit() for metres); axes stay the file's (CMU: Y up). AMC has no frame rate:
// CMU takes are 120 Hz.
BvhMotion AsfAmcToBvh(const AsfSkeleton& skeleton, const AmcMotion& motion,
                      double frame_time_s = 1.0 / 120.0);

}  // namespace hamilton
