#include "solve/bvh_export.h"

#include <cmath>

#include "core/error.h"

namespace hamilton {

std::string BvhExportOptions::Check() const {
  if (!(units_per_metre > 0.0) || !std::isfinite(units_per_metre))
    return "BvhExportOptions::units_per_metre must be positive";
  return "";
}

Eigen::Quaterniond BvhFromWorld() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2.0, Eigen::Vector3d::UnitX()));
}

namespace {

std::vector<std::vector<int>> Children(const Skeleton& skeleton) {
  std::vector<std::vector<int>> children(skeleton.segments.size());
  for (size_t s = 1; s < skeleton.segments.size(); ++s)
    children[skeleton.segments[s].parent].push_back(static_cast<int>(s));
  return children;
}

// Depth-first order of the segments, -1 standing for "the end site of the segment before".
void DepthFirst(const std::vector<std::vector<int>>& children, int segment,
                std::vector<int>& order) {
  order.push_back(segment);
  for (const int child : children[segment]) DepthFirst(children, child, order);
  if (children[segment].empty()) order.push_back(-1);
}

std::vector<int> BvhOrder(const Skeleton& skeleton) {
  std::vector<int> order;
  if (!skeleton.segments.empty()) DepthFirst(Children(skeleton), 0, order);
  return order;
}

// The end site offset of leaf `segment`, metres, in its own frame.
Eigen::Vector3d EndSiteOffset(const Skeleton& skeleton, int segment) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (const MarkerAttachment& m : skeleton.markers) {
    if (m.segment != segment) continue;
    sum += m.offset_in_segment;
    ++count;
  }
  if (count > 0) return sum / count;
  return segment == 0 ? Eigen::Vector3d::Zero() : skeleton.segments[segment].offset_in_parent;
}

}  // namespace

std::vector<int> BvhJointOfSegment(const Skeleton& skeleton) {
  std::vector<int> joint_of(skeleton.segments.size(), -1);
  const std::vector<int> order = BvhOrder(skeleton);
  for (size_t j = 0; j < order.size(); ++j)
    if (order[j] >= 0) joint_of[order[j]] = static_cast<int>(j);
  return joint_of;
}

BvhMotion MakeBvhMotion(const Skeleton& skeleton, const std::vector<SkeletonPose>& poses,
                        double rate_hz, const BvhExportOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckArgument(rate_hz > 0.0 && std::isfinite(rate_hz), "MakeBvhMotion: rate_hz must be > 0");
  CheckArgument(skeleton.Check().empty(), "MakeBvhMotion: " + skeleton.Check());
  const Eigen::Quaterniond r = BvhFromWorld();
  const double scale = options.units_per_metre;

  BvhMotion motion;
  motion.frame_time_s = 1.0 / rate_hz;
  const std::vector<int> order = BvhOrder(skeleton);
  const std::vector<int> joint_of = BvhJointOfSegment(skeleton);
  for (size_t j = 0; j < order.size(); ++j) {
    BvhJoint joint;
    const int s = order[j];
    if (s < 0) {  // end site of the previous joint, a leaf segment
      const int leaf = order[j - 1];
      joint.name = skeleton.segments[leaf].name + "_End";
      joint.parent = joint_of[leaf];
      joint.offset = scale * (r * EndSiteOffset(skeleton, leaf));
      joint.end_site = true;
    } else {
      const Segment& segment = skeleton.segments[s];
      joint.name = segment.name;
      joint.parent = segment.parent < 0 ? -1 : joint_of[segment.parent];
      if (segment.parent >= 0) joint.offset = scale * (r * segment.offset_in_parent);
      if (segment.parent < 0)
        joint.channels = {BvhChannel::kXposition, BvhChannel::kYposition, BvhChannel::kZposition};
      joint.channels.insert(joint.channels.end(), {BvhChannel::kZrotation, BvhChannel::kYrotation,
                                                   BvhChannel::kXrotation});
    }
    motion.joints.push_back(joint);
  }

  motion.rotations.reserve(poses.size());
  motion.translations.reserve(poses.size());
  for (const SkeletonPose& pose : poses) {
    CheckArgument(pose.rotations.size() == skeleton.segments.size(),
                  "MakeBvhMotion: a pose does not fit the skeleton");
    std::vector<Eigen::Quaterniond> rotations(order.size(), Eigen::Quaterniond::Identity());
    std::vector<Eigen::Vector3d> translations(order.size());
    for (size_t j = 0; j < order.size(); ++j) {
      translations[j] = motion.joints[j].offset;
      const int s = order[j];
      if (s < 0) continue;
      rotations[j] = (r * pose.rotations[s].normalized() * r.conjugate()).normalized();
      if (s == 0) translations[j] = scale * (r * pose.root_translation);
    }
    motion.rotations.push_back(std::move(rotations));
    motion.translations.push_back(std::move(translations));
  }
  return motion;
}

}  // namespace hamilton
