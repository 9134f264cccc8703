#pragma once
// The subject model: a tree of rigid segments joined by ball joints, and the markers attached to
// them. A constant model (Pinocchio's habit): nothing here changes during a solve.
//
// Rest pose: every joint rotation is the identity and every segment frame is parallel to the world
// frame (Z up). Segment i's origin (its joint with the parent) sits at `offset_in_parent` in the
// parent's frame; for the root, `offset_in_parent` is the root's rest position in the world.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/rigid3.h"

namespace hamilton {

struct Segment {
  std::string name;
  int parent = -1;  // index into Skeleton::segments, -1 for the root; parents come before children
  Eigen::Vector3d offset_in_parent = Eigen::Vector3d::Zero();  // metres
};

struct MarkerAttachment {
  std::string name;                                             // e.g. "LASI"
  int segment = 0;                                              // index into Skeleton::segments
  Eigen::Vector3d offset_in_segment = Eigen::Vector3d::Zero();  // metres
  double weight = 1.0;                                          // relative weight in the IK cost
};

struct Skeleton {
  std::string name;
  std::vector<Segment> segments;  // segments[0] is the root
  std::vector<MarkerAttachment> markers;

  std::optional<int> FindSegment(const std::string& name) const;
  std::optional<int> FindMarker(const std::string& name) const;
  // Empty when the tree is well formed (one root first, parents before children, unique names,
  // markers on existing segments, finite offsets), else what is wrong.
  std::string Check() const;
};

// A pose of a skeleton: the world position of the root origin and every segment's rotation relative
// to its parent (the root's relative to the world), identity at rest.
struct SkeletonPose {
  Eigen::Vector3d root_translation = Eigen::Vector3d::Zero();  // metres, world frame
  std::vector<Eigen::Quaterniond> rotations;                   // one per segment

  static SkeletonPose Rest(const Skeleton& skeleton);
};

// world_from_segment for every segment.
std::vector<Rigid3d> ForwardKinematics(const Skeleton& skeleton, const SkeletonPose& pose);
// World positions of every marker of the skeleton, in Skeleton::markers order.
std::vector<Eigen::Vector3d> MarkerPositions(const Skeleton& skeleton, const SkeletonPose& pose);

}  // namespace hamilton
