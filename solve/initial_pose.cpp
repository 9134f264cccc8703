#include "solve/initial_pose.h"

#include <optional>

#include "core/error.h"
#include "core/rigid_fit.h"

namespace hamilton {

namespace {

struct Matches {
  std::vector<Eigen::Vector3d> in_frame;
  std::vector<Eigen::Vector3d> in_world;
  std::vector<double> weights;
};

bool Usable(const Skeleton& skeleton, const std::vector<Eigen::Vector3d>& observed, int m) {
  return skeleton.markers[m].weight > 0.0 && observed[m].allFinite();
}

// The visible markers of `segment`, in the segment's frame and in the world.
Matches SegmentMatches(const Skeleton& skeleton, const std::vector<Eigen::Vector3d>& observed,
                       int segment) {
  Matches matches;
  for (size_t m = 0; m < skeleton.markers.size(); ++m) {
    if (skeleton.markers[m].segment != segment || !Usable(skeleton, observed, m)) continue;
    matches.in_frame.push_back(skeleton.markers[m].offset_in_segment);
    matches.in_world.push_back(observed[m]);
    matches.weights.push_back(skeleton.markers[m].weight);
  }
  return matches;
}

// Every visible marker, at its rest-pose position in the root's frame.
Matches WholeBodyMatches(const Skeleton& skeleton, const std::vector<Eigen::Vector3d>& observed) {
  SkeletonPose rest = SkeletonPose::Rest(skeleton);
  rest.root_translation.setZero();
  const std::vector<Eigen::Vector3d> in_root = MarkerPositions(skeleton, rest);
  Matches matches;
  for (size_t m = 0; m < skeleton.markers.size(); ++m) {
    if (!Usable(skeleton, observed, m)) continue;
    matches.in_frame.push_back(in_root[m]);
    matches.in_world.push_back(observed[m]);
    matches.weights.push_back(skeleton.markers[m].weight);
  }
  return matches;
}

std::optional<Rigid3d> Fit(const Matches& matches) {
  if (matches.in_frame.size() < 3) return std::nullopt;
  return FitRigid(matches.in_frame, matches.in_world,
                  {.weights = matches.weights, .min_spread_ratio = 1e-3});
}

}  // namespace

SkeletonPose InitialPose(const Skeleton& skeleton,
                         const std::vector<Eigen::Vector3d>& observed_in_world) {
  CheckArgument(observed_in_world.size() == skeleton.markers.size(),
                "InitialPose: one observation per skeleton marker expected");
  SkeletonPose pose = SkeletonPose::Rest(skeleton);
  std::vector<Rigid3d> world_from_segment(skeleton.segments.size());

  std::optional<Rigid3d> root = Fit(SegmentMatches(skeleton, observed_in_world, 0));
  if (!root) root = Fit(WholeBodyMatches(skeleton, observed_in_world));
  if (root) {
    pose.rotations[0] = root->rotation;
    pose.root_translation = root->translation;
  } else {
    const Matches all = WholeBodyMatches(skeleton, observed_in_world);
    if (!all.in_world.empty()) {
      Eigen::Vector3d mean_world = Eigen::Vector3d::Zero(), mean_frame = Eigen::Vector3d::Zero();
      for (size_t i = 0; i < all.in_world.size(); ++i) {
        mean_world += all.in_world[i];
        mean_frame += all.in_frame[i];
      }
      pose.root_translation = (mean_world - mean_frame) / static_cast<double>(all.in_world.size());
    }
  }
  world_from_segment[0] = Rigid3d(pose.rotations[0], pose.root_translation);

  for (size_t s = 1; s < skeleton.segments.size(); ++s) {
    const Segment& segment = skeleton.segments[s];
    const Rigid3d& world_from_parent = world_from_segment[segment.parent];
    const std::optional<Rigid3d> fit =
        Fit(SegmentMatches(skeleton, observed_in_world, static_cast<int>(s)));
    if (fit)
      pose.rotations[s] = (world_from_parent.rotation.conjugate() * fit->rotation).normalized();
    world_from_segment[s] =
        world_from_parent * Rigid3d(pose.rotations[s], segment.offset_in_parent);
  }
  return pose;
}

}  // namespace hamilton
