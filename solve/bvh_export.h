#pragma once
// Retargeting solved poses to a BVH motion (core/io/bvh.h) in BVH's customary axes and units.
//
// Axes: Hamilton's world is Z up, BVH files are Y up. The mapping, fixed and explicit:
//
//   BVH X = world X,   BVH Y = world Z,   BVH Z = -world Y,
//
// i.e. v_bvh = r v_world with r the rotation by -90 degrees about X (BvhFromWorld()). Offsets and
// the root translation are rotated by r; every joint rotation is conjugated, q_bvh = r q r^*, so
// that forward kinematics in the BVH gives r times Hamilton's forward kinematics.
//
// Units: BvhExportOptions::units_per_metre (100: centimetres, as DESIGN.md asks of the BVH files
// Hamilton writes from its own results).
//
// Hierarchy: one BVH joint per segment, same names, depth first (children in skeleton order). The
// root has channels Xposition Yposition Zposition Zrotation Yrotation Xrotation and OFFSET 0 0 0
// (its position channels hold its world position, which readers that add OFFSET and readers that do
// not both read the same way); the others Zrotation Yrotation Xrotation (R = Rz Ry Rx) and their
// rest offset. Each leaf segment gets an end site: at the centroid of its markers when it has any,
// else continuing the segment's own offset from its parent (a bone of the same length and
// direction).

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/io/bvh.h"
#include "core/skeleton.h"

namespace hamilton {

struct BvhExportOptions {
  double units_per_metre = 100.0;  // 100: centimetres
  std::string Check() const;
};

// r: the rotation taking Hamilton world coordinates (Z up) to BVH coordinates (Y up).
Eigen::Quaterniond BvhFromWorld();

// Throws std::invalid_argument when rate_hz <= 0, the options are invalid, or a pose does not fit
// the skeleton.
BvhMotion MakeBvhMotion(const Skeleton& skeleton, const std::vector<SkeletonPose>& poses,
                        double rate_hz, const BvhExportOptions& options = {});

// For each segment, the index of its joint in MakeBvhMotion's joints.
std::vector<int> BvhJointOfSegment(const Skeleton& skeleton);

}  // namespace hamilton
