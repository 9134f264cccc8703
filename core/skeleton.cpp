#include "core/skeleton.h"

#include <set>

namespace hamilton {

std::optional<int> Skeleton::FindSegment(const std::string& segment_name) const {
  for (size_t i = 0; i < segments.size(); ++i)
    if (segments[i].name == segment_name) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> Skeleton::FindMarker(const std::string& marker_name) const {
  for (size_t i = 0; i < markers.size(); ++i)
    if (markers[i].name == marker_name) return static_cast<int>(i);
  return std::nullopt;
}

std::string Skeleton::Check() const {
  if (segments.empty()) return "the skeleton has no segments";
  std::set<std::string> names;
  for (size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    if (s.name.empty()) return "segment " + std::to_string(i) + " has no name";
    if (!names.insert(s.name).second) return "segment name '" + s.name + "' is used twice";
    if (i == 0 && s.parent != -1) return "the first segment must be the root (no parent)";
    if (i > 0 && (s.parent < 0 || s.parent >= static_cast<int>(i)))
      return "segment '" + s.name + "' must come after its parent";
    if (!s.offset_in_parent.allFinite()) return "segment '" + s.name + "' has a non-finite offset";
  }
  std::set<std::string> marker_names;
  for (const MarkerAttachment& m : markers) {
    if (!marker_names.insert(m.name).second) return "marker name '" + m.name + "' is used twice";
    if (m.segment < 0 || m.segment >= static_cast<int>(segments.size()))
      return "marker '" + m.name + "' is on a segment that does not exist";
    if (!m.offset_in_segment.allFinite()) return "marker '" + m.name + "' has a non-finite offset";
    if (!(m.weight >= 0.0)) return "marker '" + m.name + "' has a negative weight";
  }
  return "";
}

SkeletonPose SkeletonPose::Rest(const Skeleton& skeleton) {
  SkeletonPose pose;
  pose.root_translation =
      skeleton.segments.empty() ? Eigen::Vector3d::Zero() : skeleton.segments[0].offset_in_parent;
  pose.rotations.assign(skeleton.segments.size(), Eigen::Quaterniond::Identity());
  return pose;
}

std::vector<Rigid3d> ForwardKinematics(const Skeleton& skeleton, const SkeletonPose& pose) {
  std::vector<Rigid3d> world_from_segment(skeleton.segments.size());
  for (size_t i = 0; i < skeleton.segments.size(); ++i) {
    const Segment& s = skeleton.segments[i];
    if (s.parent < 0) {
      world_from_segment[i] = Rigid3d(pose.rotations[i], pose.root_translation);
    } else {
      world_from_segment[i] =
          world_from_segment[s.parent] * Rigid3d(pose.rotations[i], s.offset_in_parent);
    }
  }
  return world_from_segment;
}

std::vector<Eigen::Vector3d> MarkerPositions(const Skeleton& skeleton, const SkeletonPose& pose) {
  const std::vector<Rigid3d> world_from_segment = ForwardKinematics(skeleton, pose);
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(skeleton.markers.size());
  for (const MarkerAttachment& m : skeleton.markers)
    positions.push_back(world_from_segment[m.segment] * m.offset_in_segment);
  return positions;
}

}  // namespace hamilton
