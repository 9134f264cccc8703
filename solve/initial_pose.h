#pragma once
// The starting pose of a take's first frame (and of any frame after a gap with too few markers):
// rigid fits of the segments' own markers, from the root down.

#include <vector>

#include <Eigen/Core>

#include "core/skeleton.h"

namespace hamilton {

// For each segment, root first, with at least 3 visible, non-collinear markers of its own: the
// world_from_segment rotation from a weighted Kabsch fit (core/rigid_fit.h), turned into the
// rotation relative to the parent's already initialised frame; the root's fit also gives the root
// translation. Segments without such markers keep the rest rotation (identity). When the root has
// too few markers of its own, every visible marker of the skeleton is fitted in the rest pose
// instead (a rigid whole-body fit), and with fewer than 3 visible markers in all the rest pose is
// moved onto the centroid of the visible ones.
// `observed_in_world[m]` is the position of skeleton.markers[m] (metres), non-finite when missing.
SkeletonPose InitialPose(const Skeleton& skeleton,
                         const std::vector<Eigen::Vector3d>& observed_in_world);

}  // namespace hamilton
